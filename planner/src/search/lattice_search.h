// A* over a space-time lattice: the robot steps between the points of a
// grid of spacing h anchored at the start, one step (or a wait) per time
// step, each step checked exactly against the obstacle pieces. Complete
// only at the lattice's resolution, but its cost per state is tiny and it
// does not care how many faces the obstacles have: the planner's fallback
// for a first plan where the cell search stalls (a robot squeezed between
// obstacles at the start leaves the cell search thousands of cells at one
// space-time point).
#pragma once

#include <vector>

#include "search/budget.h"
#include "search/problem.h"

namespace stplan::planner::internal {

struct LatticeLimits {
  Budget budget;  ///< its deadline and should_stop (expansions are not counted)
  long max_states = 2'000'000;  ///< lattice states stored before giving up
};

struct LatticePath {
  /// Space-time points from the start to (goal, T), straight runs merged;
  /// empty when no path was found.
  std::vector<VecX> points;
  long states = 0;  ///< lattice states stored
};

/// A collision-free path with steps of `spacing` (m) per axis.
LatticePath latticePath(const Problem& problem, double spacing, const LatticeLimits& limits);

}  // namespace stplan::planner::internal
