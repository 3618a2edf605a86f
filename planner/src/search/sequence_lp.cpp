#include "search/sequence_lp.h"

#include <algorithm>

#include "lp/lp.h"
#include "search/speed_rows.h"

namespace stplan::planner::internal {

namespace {

constexpr int kMaxLazyRounds = 200;

std::uint64_t keyOf(const FaceRow& r) {
  return (static_cast<std::uint64_t>(r.point) << 40) | (static_cast<std::uint64_t>(r.piece) << 16) | r.face;
}

// Where the LP keeps the points: columns z_1..z_k (x then t), then T, then
// one length per segment (distance objectives). Point 0 is `from`, point
// k + 1 is (goal, T).
struct Layout {
  int d = 0, z = 0, k = 0;
  int col_T = 0, col_len = -1;
  int xCol(int i, int c) const { return (i - 1) * z + c; }
  int tCol(int i) const { return i == k + 1 ? col_T : (i - 1) * z + d; }
};

// The columns, with their bounds and costs.
Layout addColumns(const Problem& p, int k, LinearProgram& lp) {
  Layout at;
  at.d = p.dim;
  at.z = p.dim + 1;
  at.k = k;
  const bool by_length = p.objective != ObjectiveType::kMinTime;
  for (int i = 1; i <= k; ++i) {
    for (int c = 0; c < at.d; ++c) lp.addColumn(p.ws_min[c], p.ws_max[c], 0.0);
    lp.addColumn(p.t_start, p.horizon, 0.0);
  }
  at.col_T = k * at.z;
  double t_lo = std::max(p.t_start, p.t_goal_min), t_hi = p.horizon;
  if (p.objective == ObjectiveType::kFixedTime) t_lo = t_hi = p.final_time;
  // Min distance: the arrival time breaks ties among shortest paths, earliest first.
  lp.addColumn(t_lo, t_hi, by_length ? (p.objective == ObjectiveType::kMinDistance ? 1e-6 : 0.0) : 1.0);
  if (by_length) {
    at.col_len = lp.addColumn(0.0, LinearProgram::kInf, 1.0);
    for (int i = 1; i <= k; ++i) lp.addColumn(0.0, LinearProgram::kInf, 1.0);
  }
  return at;
}

// The buffers of one face row, reused (thousands of these LPs per plan).
struct RowBuffer {
  std::vector<int> cols;
  std::vector<double> vals;
};

// Speed rows for segment i -> i+1 (i = 0..k; point 0 is `from`, point k+1
// is (goal, T)), each followed by its time row where it has one.
void addMotionRows(const Problem& p, const Layout& at, const VecX& from, RowMatrix& rows) {
  for (int i = 0; i <= at.k; ++i) {
    const SegmentEnd a = i == 0 ? SegmentEnd::fixed(from) : SegmentEnd::columns(at.xCol(i, 0), at.tCol(i));
    const SegmentEnd b =
        i == at.k ? SegmentEnd::at(p.goal, at.col_T) : SegmentEnd::columns(at.xCol(i + 1, 0), at.tCol(i + 1));
    addSegmentRows(p.speed, a, b, rows);
  }
}

// Length rows of the distance objectives: len_i >= dir . (x_{i+1} - x_i).
void addLengthRows(const Problem& p, const Layout& at, const VecX& from, RowMatrix& rows) {
  const int d = at.d, k = at.k;
  for (int i = 0; i <= k; ++i) {
    for (const VecX& dir : p.length_dirs) {
      rows.add(at.col_len + i, 1.0);
      double rhs = 0.0;
      for (int c = 0; c < d; ++c) {
        if (i + 1 <= k) {
          rows.add(at.xCol(i + 1, c), -dir[c]);
        } else {
          rhs += dir[c] * p.goal[c];
        }
        if (i >= 1) {
          rows.add(at.xCol(i, c), dir[c]);
        } else {
          rhs -= dir[c] * from[c];
        }
      }
      rows.closeRow(rhs, RowMatrix::kInf);
    }
  }
}

// The face rows a . z_i + b >= 0 in the LP, found by their keys, sorted:
// the hints run to hundreds among many obstacles.
class FaceRows {
 public:
  FaceRows(const Problem& p, const Layout& at, LinearProgram& lp, RowBuffer& row, std::size_t expected)
      : p_(p), at_(at), lp_(lp), row_(row) {
    present_.reserve(expected);
  }

  bool contains(const FaceRow& r) const { return std::binary_search(present_.begin(), present_.end(), keyOf(r)); }

  // Adds the row of `r` to the LP and to `out.rows`; a row without columns
  // (the goal position against a static face) is checked instead, and
  // clears out.feasible when it fails.
  void add(const FaceRow& r, SequenceLp& out) {
    const int d = at_.d;
    const SpaceTimeFace& f = p_.pieces[r.piece].faces[r.face];
    std::vector<int>& cols = row_.cols;
    std::vector<double>& vals = row_.vals;
    cols.clear();
    vals.clear();
    double rhs = -f.b;
    for (int c = 0; c < d; ++c) {
      if (f.a[c] == 0.0) continue;
      if (r.point <= at_.k) {
        cols.push_back(at_.xCol(r.point, c));
        vals.push_back(f.a[c]);
      } else {
        rhs -= f.a[c] * p_.goal[c];
      }
    }
    if (f.a[d] != 0.0) {
      cols.push_back(at_.tCol(r.point));
      vals.push_back(f.a[d]);
    }
    if (cols.empty()) {
      if (rhs > kRowTolerance) out.feasible = false;  // a constant row that fails
      return;
    }
    lp_.addRow(cols, vals, rhs, LinearProgram::kInf);
    out.rows.push_back(r);
    present_.insert(std::upper_bound(present_.begin(), present_.end(), keyOf(r)), keyOf(r));
  }

 private:
  const Problem& p_;
  const Layout& at_;
  LinearProgram& lp_;
  RowBuffer& row_;
  std::vector<std::uint64_t> present_;
};

// Point i of the LP's solution x.
VecX pointAt(const Problem& p, const Layout& at, const std::vector<double>& x, int i) {
  VecX zz(at.z);
  if (i <= at.k) {
    for (int c = 0; c < at.z; ++c) zz[c] = x[(i - 1) * at.z + c];
  } else {
    zz.head(at.d) = p.goal;
    zz[at.d] = x[at.col_T];
  }
  return zz;
}

// The face rows the solution x violates: every point must be outside every
// piece by its cells' faces (the goal point by the last cell's only with
// `goal_in_last`).
std::vector<FaceRow> violatedRows(const Problem& p, const Layout& at, const std::vector<const Cell*>& cells,
                                  const std::vector<double>& x, bool goal_in_last) {
  const int k = at.k;
  const int n_pieces = static_cast<int>(p.pieces.size());
  std::vector<FaceRow> violated;
  const int last = goal_in_last ? k + 1 : k;
  for (int i = 1; i <= last; ++i) {
    const VecX zi = pointAt(p, at, x, i);
    const Cell& here = *cells[std::min(i, k)];
    const Cell& before = *cells[i - 1];
    for (int j = 0; j < n_pieces; ++j) {
      if (faceValue(p, j, here[j], zi) < -kRowTolerance) violated.push_back({i, j, here[j]});
      // Neighbouring cells share most faces: each once.
      if (before[j] != here[j] && faceValue(p, j, before[j], zi) < -kRowTolerance) {
        violated.push_back({i, j, before[j]});
      }
    }
  }
  return violated;
}

}  // namespace

SequenceLp solveSequenceLp(const Problem& p, const VecX& from, const std::vector<const Cell*>& cells,
                           const std::vector<FaceRow>& hints, bool goal_in_last) {
  const int k = static_cast<int>(cells.size()) - 1;  // waypoints z_1..z_k
  LinearProgram lp;
  const Layout at = addColumns(p, k, lp);
  RowMatrix rows;
  addMotionRows(p, at, from, rows);
  if (at.col_len >= 0) addLengthRows(p, at, from, rows);
  lp.addRows(rows);
  RowBuffer row;

  SequenceLp out;
  FaceRows face_rows(p, at, lp, row, hints.size() + 8);
  out.feasible = true;
  for (const FaceRow& r : hints) {
    if (r.point <= k + (goal_in_last ? 1 : 0) && !face_rows.contains(r)) face_rows.add(r, out);
  }
  if (!out.feasible) return out;

  // Lazy rows: solve, add every violated face row, re-solve.
  for (int round = 0; round < kMaxLazyRounds; ++round) {
    ++out.solves;
    if (lp.solve() != LinearProgram::Status::kOptimal) {
      out.feasible = false;
      return out;
    }
    const std::vector<double>& x = lp.solution();
    const std::vector<FaceRow> violated = violatedRows(p, at, cells, x, goal_in_last);
    if (violated.empty()) {
      out.value = lp.objective();
      for (int i = 1; i <= k + 1; ++i) out.points.push_back(pointAt(p, at, x, i));
      return out;
    }
    for (const FaceRow& r : violated) {
      if (face_rows.contains(r)) {
        // Already a row yet violated beyond tolerance: solver inaccuracy.
        out.feasible = false;
        return out;
      }
      face_rows.add(r, out);
    }
  }
  out.feasible = false;
  return out;
}

}  // namespace stplan::planner::internal
