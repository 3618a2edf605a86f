#include "search/speed_rows.h"

namespace stplan::planner::internal {

void addSpeedRow(const SpeedLimit& speed, const VecX& dir, const SegmentEnd& a, const SegmentEnd& b,
                 RowMatrix& rows) {
  double rhs = 0.0;
  for (int c = 0; c < dir.size(); ++c) {
    if (dir[c] == 0.0) continue;
    if (b.x_col >= 0) {
      rows.add(b.x_col + c, dir[c]);
    } else {
      rhs -= dir[c] * b.x[c];
    }
    if (a.x_col >= 0) {
      rows.add(a.x_col + c, -dir[c]);
    } else {
      rhs += dir[c] * a.x[c];
    }
  }
  if (b.t_col >= 0) {
    rows.add(b.t_col, -speed.cap);
  } else {
    rhs += speed.cap * b.t;
  }
  if (a.t_col >= 0) {
    rows.add(a.t_col, speed.cap);
  } else {
    rhs -= speed.cap * a.t;
  }
  rows.closeRow(-RowMatrix::kInf, rhs);
}

void addSegmentRows(const SpeedLimit& speed, const SegmentEnd& a, const SegmentEnd& b, RowMatrix& rows) {
  for (const VecX& dir : speed.dirs) addSpeedRow(speed, dir, a, b, rows);
  if (a.t_col >= 0 && b.t_col >= 0) {
    rows.add(b.t_col, 1.0);
    rows.add(a.t_col, -1.0);
    rows.closeRow(0.0, RowMatrix::kInf);
  }
}

}  // namespace stplan::planner::internal
