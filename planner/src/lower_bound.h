// A lower bound on the arrival time of every valid min-time plan:
// stats.lower_bound and stats.optimality_gap.
#pragma once

#include "stplan/planner/scenario.h"

namespace stplan::planner::internal {

/// The free-space bound: no plan that keeps the speed limit (in its true
/// norm, not the planner's inner polygon) and that checkTrajectory accepts
/// can arrive earlier than
///   max(start_time + |goal - start| / vmax,  the latest time at which resting
///       at the goal for ever still collides in the exact checker).
/// The second term is found by bisection with the exact checker itself, so
/// it inherits the checker's tolerance band and never exceeds a feasible
/// arrival (unlike the planner's t_goal_min, which uses the corner-cut,
/// slightly larger inflation). `scenario` has the options' overrides applied.
double freeSpaceLowerBound(const Scenario& scenario);

/// The larger of the free-space bound and the static shortest-path bound
/// (search/static_bound.h): what stats.lower_bound reports for min_time.
double arrivalLowerBound(const Scenario& scenario);

}  // namespace stplan::planner::internal
