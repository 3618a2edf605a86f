// The speed limit's rows (SpeedLimit in problem.h) on a segment a -> b of a
// plan, for an LP whose columns hold some coordinates of the two points
// while the others are constants (the start, the goal position). One
// builder for the sequence LP, the exact MILP and the transition test:
// their LPs' pivots, and so the plans, depend on the rows' order and on the
// rounding of their right-hand sides, which it fixes for all of them.
#pragma once

#include "lp/row_matrix.h"
#include "search/problem.h"

namespace stplan::planner::internal {

/// One end of a segment: each coordinate a column or a constant.
struct SegmentEnd {
  int x_col = -1;             ///< x_c is column x_col + c; -1: x_c is x[c]
  int t_col = -1;             ///< t is column t_col; -1: t is the constant t
  const double* x = nullptr;  ///< the constant position (x_col < 0)
  double t = 0.0;             ///< the constant time (t_col < 0)

  /// Position and time in columns x_col .. x_col + dim - 1 and t_col.
  static SegmentEnd columns(int x_col, int t_col) { return {x_col, t_col, nullptr, 0.0}; }
  /// The fixed space-time point z = (x, t), which must outlive the end.
  static SegmentEnd fixed(const VecX& z) { return {-1, -1, z.data(), z[z.size() - 1]}; }
  /// A fixed position (the goal) reached at the time in column t_col.
  static SegmentEnd at(const VecX& x, int t_col) { return {-1, t_col, x.data(), 0.0}; }
  // The end keeps a pointer: no temporaries.
  static SegmentEnd fixed(VecX&&) = delete;
  static SegmentEnd at(VecX&&, int) = delete;
};

/// Appends the row dir . (x_b - x_a) - cap (t_b - t_a) <= 0 of one direction
/// of `speed`, its constants moved to the right-hand side: entries x_b and
/// x_a per coordinate (none where dir is 0), then t_b and t_a. At least one
/// end must have a column.
void addSpeedRow(const SpeedLimit& speed, const VecX& dir, const SegmentEnd& a, const SegmentEnd& b,
                 RowMatrix& rows);

/// The rows of the segment a -> b in a plan's LP: addSpeedRow() for every
/// direction in order, then, where both times are columns, t_b - t_a >= 0
/// (time never runs backwards; implied by the per-axis rows, not by all).
void addSegmentRows(const SpeedLimit& speed, const SegmentEnd& a, const SegmentEnd& b, RowMatrix& rows);

}  // namespace stplan::planner::internal
