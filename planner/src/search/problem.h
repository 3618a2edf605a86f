// The planning problem in space-time, built once per plan() call: inflated
// obstacle pieces, the speed-limit rows, start, goal and time window.
#pragma once

#include <string>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/spacetime.h"

namespace stplan::planner::internal {

/// The speed limit as linear rows: dir . dx <= cap * dt for every direction.
struct SpeedLimit {
  std::vector<VecX> dirs;
  double cap = 0.0;
};

/// Inner polyhedral approximation of the limit (never exceeded): the exact
/// box for the per-axis norm; for the Euclidean norm a polygon of 32 sides
/// (2D) or a polytope of 98 faces (3D) with its vertices on the sphere.
SpeedLimit speedLimit(int dim, SpeedNorm norm, double vmax);

/// Outer polyhedral approximation of the Euclidean length of dx, as
/// max over dirs of dir . dx: 32 directions in 2D (within 0.49 %), 98 in 3D.
std::vector<VecX> lengthDirections(int dim);

struct Problem {
  int dim = 2;                            ///< spatial dimension
  std::vector<SpaceTimeObstacle> pieces;  ///< inflated, only those that can matter
  VecX start;                             ///< space-time start (x, t)
  VecX goal;                              ///< goal position (space)
  double t_start = 0.0;
  double t_goal_min = 0.0;   ///< earliest arrival that is never hit at the goal afterwards
  double horizon = 0.0;      ///< latest time of any waypoint
  VecX ws_min, ws_max;
  SpeedLimit speed;
  ObjectiveType objective = ObjectiveType::kMinTime;
  double final_time = 0.0;   ///< kFixedTime only
  std::vector<VecX> length_dirs;  ///< for the distance objectives
  double inflation = 0.0;
};

/// Builds the problem, or returns a reason why no plan can exist (start in
/// collision, goal covered for ever, ...) in `why_not`.
Problem buildProblem(const Scenario& scenario, double inflation, std::string& why_not);

}  // namespace stplan::planner::internal
