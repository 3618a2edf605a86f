// The LP over a sequence of S-cells C_0..C_k (docs/planner.md):
// waypoints z_1..z_k with z_i in C_(i-1) and C_i, speed rows on every
// segment, and a last point (goal, T) reached from z_k. Cell rows are
// generated lazily: solve with a few, add every violated one, re-solve.
#pragma once

#include <vector>

#include "search/cell.h"

namespace stplan::planner::internal {

struct SequenceLp {
  bool feasible = false;
  double value = 0.0;          ///< objective: arrival T (min time) or length (m)
  std::vector<VecX> points;    ///< z_1..z_k, then (goal, T)
  std::vector<FaceRow> rows;   ///< the face rows the solution needed
  int solves = 0;              ///< LP solves, including lazy re-solves
};

/// Solves the LP for `cells` from the fixed space-time point `from` in C_0
/// (the start, or a waypoint the search keeps). With `goal_in_last`, the
/// final point (goal, T) must lie in C_k too (a complete plan); without, the
/// last segment ignores obstacles and its value is a lower bound on every
/// plan through this cell sequence from `from` (the A* key). For the
/// distance objectives the value counts the length from `from` only.
SequenceLp solveSequenceLp(const Problem& problem, const VecX& from, const std::vector<const Cell*>& cells,
                           const std::vector<FaceRow>& hints, bool goal_in_last);

}  // namespace stplan::planner::internal
