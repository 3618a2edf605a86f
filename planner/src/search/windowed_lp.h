// The cell search's sequence LPs over a window of the last waypoints: the
// earlier ones stay where the parent's solution put them, so an LP keeps a
// bounded size however long the sequence grows.
#pragma once

#include <vector>

#include "search/sequence_lp.h"

namespace stplan::planner::internal {

class WindowedLp {
 public:
  /// Waypoints each LP optimises; earlier ones stay where the parent put them.
  static constexpr int kWindow = 8;

  explicit WindowedLp(const Problem& p) : p_(p) {}

  /// The LP of `cells` from the start; beyond kWindow waypoints the first
  /// ones are fixed at `prefix` (the parent's waypoints). A frozen LP is a
  /// restriction of the full one: its plans are valid and its value bounds
  /// the full one from above, but its infeasibility proves nothing
  /// (frozenFailures() counts those).
  SequenceLp solve(const std::vector<const Cell*>& cells, const std::vector<VecX>& prefix,
                   const std::vector<FaceRow>& hints, bool goal_in_last);
  /// The LP over the whole sequence, never frozen.
  SequenceLp solveWhole(const std::vector<const Cell*>& cells, const std::vector<FaceRow>& hints, bool goal_in_last);

  /// From now on no waypoint is frozen.
  void unfreeze() { full_ = true; }
  bool freezes() const { return !full_; }
  long frozenFailures() const { return frozen_failures_; }
  /// LP solves so far, including lazy re-solves.
  long solves() const { return solves_; }

 private:
  // Length of start, z_1, ..., z_n in the LP's polygonal norm.
  double pathLength(const std::vector<VecX>& points, int n) const;

  const Problem& p_;
  bool full_ = false;
  long frozen_failures_ = 0;
  long solves_ = 0;
};

}  // namespace stplan::planner::internal
