// The certified optimum (`stplan plan --exact K`, docs/planner.md): the
// globally optimal minimum-time trajectory with exactly K
// space-time segments, as a mixed-integer program over all face choices,
// solved with COIN-OR Cbc. This file and exact_milp.cpp are the only Cbc users.
#pragma once

#include <chrono>

#include "search/problem.h"
#include "stplan/planner/planner.h"

namespace stplan::planner::internal {

/// The options of the normal planner's run whose plan is the warm start of
/// `plan --exact K`: no MILP, a quarter of the time limit.
PlannerOptions warmStartOptions(const PlannerOptions& options);

/// Solves `plan --exact K` (K = options.exact_segments > 0) on the problem
/// plan() built for `scenario` (overrides applied). `out` holds what plan()
/// has filled in so far (name, objective, horizon, obstacle_pieces); `t0`
/// is when plan() started (the time limit covers the whole call). `warm` is
/// plan()'s own plan under warmStartOptions() (min_time only): the MILP's
/// first incumbent if it fits into K segments.
///
/// The model: waypoints z_1..z_(K-1) and the arrival T (z_0 = start,
/// z_K = (goal, T)); for every segment and every obstacle piece that can
/// meet it, one binary per face with sum 1, and both endpoints of the
/// segment outside the chosen face (a.z + b >= 0, relaxed by a big-M that is
/// the exact minimum of a.z + b over the region every waypoint must lie in);
/// the speed rows of internal::speedLimit on every segment; t non-decreasing;
/// the workspace box; t_goal_min <= T <= horizon; minimise T. A segment
/// whose endpoints are outside the same face lies in that half-space, so it
/// misses the piece: every solution is collision-free (the S-cell argument
/// of the paper, section 3); the optimum is over all face choices, not one
/// cell sequence.
///
/// Stats beyond plan()'s: exact_segments, exact_proved (1/0), mip_gap,
/// exact_lower_bound (Cbc's bound, valid for K-segment face-separated plans
/// only), lower_bound and optimality_gap (the bound valid for every plan),
/// exact_binaries, exact_rows, exact_pieces_used, exact_pieces_pruned,
/// exact_nodes, exact_warm_start (1/0), exact_warm_arrival, exact_milp_seconds.
/// A solved plan passed checkTrajectory().
Plan planExact(const Scenario& scenario, const Problem& problem, const PlannerOptions& options,
               std::chrono::steady_clock::time_point t0, Plan out, const Plan& warm);

}  // namespace stplan::planner::internal
