// Piecewise-linear space-time trajectories and the plan produced for them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/vec.h"

namespace stplan::planner {

struct Waypoint {
  double t = 0.0;  ///< s
  VecX x;          ///< m
};

/// Rows in time order (t non-decreasing), linear between rows; the robot
/// rests at the last row for ever.
using Trajectory = std::vector<Waypoint>;

/// Position on the trajectory at time t (clamped to its first/last row).
VecX positionAt(const Trajectory& trajectory, double t);
/// Path length in space, m.
double pathLength(const Trajectory& trajectory);

enum class PlanStatus { kSolved, kInfeasible, kFailed };

const char* toString(PlanStatus status);

/// The result of planning (stplan-plan/1).
struct Plan {
  std::string scenario;             ///< scenario name
  PlanStatus status = PlanStatus::kFailed;
  Objective objective;
  Trajectory trajectory;            ///< empty unless solved
  std::string reason;               ///< why infeasible/failed (empty if solved)
  /// Free-form figures; keys ending in "_seconds" hold wall-clock times,
  /// the only values that differ between identical runs.
  std::map<std::string, double> stats;

  double arrivalTime() const { return trajectory.empty() ? 0.0 : trajectory.back().t; }
  double length() const { return pathLength(trajectory); }
};

}  // namespace stplan::planner
