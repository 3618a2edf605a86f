// The speed-row builder that the sequence LP, the transition test and the
// exact MILP share: which entries a row gets, where the constants go, and
// that a row holds exactly where the segment keeps the speed limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "search/problem.h"
#include "search/speed_rows.h"

namespace stplan::planner {
namespace {

using internal::RowMatrix;
using internal::SegmentEnd;

VecX vec(std::initializer_list<double> v) {
  VecX x(static_cast<int>(v.size()));
  int i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

// Row r's activity at the column values x.
double activity(const RowMatrix& m, int r, const std::vector<double>& x) {
  double a = 0.0;
  for (int q = m.start[r]; q < m.start[r + 1]; ++q) a += m.vals[q] * x[m.cols[q]];
  return a;
}

TEST(SpeedRows, TwoColumnEndsGetEntriesPerCoordinateThenTimesAndATimeRow) {
  const internal::SpeedLimit speed = internal::speedLimit(2, SpeedNorm::kInf, 2.0);  // +-x, +-y
  RowMatrix m;
  // a = columns 0, 1 (x) and 2 (t); b = columns 3, 4 and 5.
  internal::addSegmentRows(speed, SegmentEnd::columns(0, 2), SegmentEnd::columns(3, 5), m);
  ASSERT_EQ(m.rows(), static_cast<int>(speed.dirs.size()) + 1);
  // The first direction, +x: x_b - x_a - cap (t_b - t_a) <= 0, no y entries.
  EXPECT_EQ(std::vector<int>(m.cols.begin() + m.start[0], m.cols.begin() + m.start[1]),
            (std::vector<int>{3, 0, 5, 2}));
  EXPECT_EQ(std::vector<double>(m.vals.begin() + m.start[0], m.vals.begin() + m.start[1]),
            (std::vector<double>{1.0, -1.0, -2.0, 2.0}));
  EXPECT_EQ(m.hi[0], 0.0);
  EXPECT_LE(m.lo[0], -RowMatrix::kInf);
  // Last: t_b - t_a >= 0.
  const int last = m.rows() - 1;
  EXPECT_EQ(std::vector<int>(m.cols.begin() + m.start[last], m.cols.end()), (std::vector<int>{5, 2}));
  EXPECT_EQ(m.lo[last], 0.0);
  EXPECT_GE(m.hi[last], RowMatrix::kInf);
}

TEST(SpeedRows, ConstantEndsMoveToTheRightHandSideAndTheRowsHoldWhereTheSpeedIsKept) {
  const internal::SpeedLimit speed = internal::speedLimit(2, SpeedNorm::kTwo, 1.0);
  const VecX start = vec({1.0, 2.0, 0.5});  // (x, t)
  const VecX goal = vec({4.0, 6.0});        // reached at T, column 0
  RowMatrix m;
  internal::addSegmentRows(speed, SegmentEnd::fixed(start), SegmentEnd::at(goal, 0), m);
  // One row per direction, only T as a column; no time row (one time is fixed).
  ASSERT_EQ(m.rows(), static_cast<int>(speed.dirs.size()));
  for (int r = 0; r < m.rows(); ++r) ASSERT_EQ(m.start[r + 1] - m.start[r], 1);
  // |goal - start| = 5: the inner polygon allows at least cap = cos(pi/32)
  // in every direction and never more than vmax = 1.
  auto holds = [&](double T) {
    for (int r = 0; r < m.rows(); ++r) {
      if (activity(m, r, {T}) > m.hi[r] + 1e-12) return false;
    }
    return true;
  };
  EXPECT_TRUE(holds(0.5 + 1.0001 * 5.0 / std::cos(std::numbers::pi / 32)));
  EXPECT_FALSE(holds(0.5 + 4.9));
}

}  // namespace
}  // namespace stplan::planner
