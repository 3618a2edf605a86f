// The planner: Shih, Lee & Gruver (1990), "Motion Planning with Time-varying
// Polyhedral Obstacles Based on Graph Search and Mathematical Programming".
// Space-time obstacle polytopes, S-cells (one face per obstacle piece),
// A* over cells with the one-face-difference neighbourhood, and one LP over
// the whole cell sequence for the waypoints.
#pragma once

#include <functional>
#include <optional>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::planner {

struct PlannerOptions {
  std::optional<double> vmax;              ///< overrides robot.vmax, m/s
  std::optional<SpeedNorm> speed_norm;     ///< overrides robot.speed_norm
  std::optional<ObjectiveType> objective;  ///< overrides objective.type
  std::optional<double> final_time;        ///< overrides objective.final_time, s
  double time_limit_s = 10.0;              ///< wall-clock budget; then status kFailed
  long node_limit = 200000;                ///< cell expansions; then status kFailed
  int exact_segments = 0;  ///< > 0: solve the K-segment MILP (--exact K)
  /// Polled during the search; returning true stops it (status kFailed).
  std::function<bool()> should_stop;
};

/// The scenario with the options' overrides applied (what `plan` solves).
Scenario applyOverrides(const Scenario& scenario, const PlannerOptions& options);

/// Plans a trajectory. Never throws for an unsolvable scenario: "no plan" is
/// Plan::status (kInfeasible when the search space within the horizon is
/// exhausted, kFailed when a limit stopped it) with Plan::reason. Every
/// kSolved plan passes checkTrajectory() on applyOverrides(scenario, options).
/// Stats: plan_seconds, nodes_expanded, lps_solved, cells_in_sequence,
/// horizon, lower_bound (s; min_time: no valid plan arrives earlier),
/// optimality_gap. With exact_segments = K > 0 (min_time only) the plan is
/// the optimum over all K-segment plans by a MILP (Cbc), within time_limit_s;
/// stats exact_proved, mip_gap, exact_lower_bound (for K segments only).
Plan plan(const Scenario& scenario, const PlannerOptions& options = {});

}  // namespace stplan::planner
