#include "search/sequence_lp.h"

#include <algorithm>

#include "lp/lp.h"

namespace stplan::planner::internal {

namespace {

constexpr int kMaxLazyRounds = 200;

std::uint64_t keyOf(const FaceRow& r) {
  return (static_cast<std::uint64_t>(r.point) << 40) | (static_cast<std::uint64_t>(r.piece) << 16) | r.face;
}

}  // namespace

SequenceLp solveSequenceLp(const Problem& p, const VecX& from, const std::vector<const Cell*>& cells,
                           const std::vector<FaceRow>& hints, bool goal_in_last) {
  const int d = p.dim;
  const int z = d + 1;
  const int k = static_cast<int>(cells.size()) - 1;  // waypoints z_1..z_k
  const bool by_length = p.objective != ObjectiveType::kMinTime;
  const double inf = LinearProgram::kInf;
  LinearProgram lp;

  // Columns: z_1..z_k, then T, then one length per segment (distance objectives).
  for (int i = 1; i <= k; ++i) {
    for (int c = 0; c < d; ++c) lp.addColumn(p.ws_min[c], p.ws_max[c], 0.0);
    lp.addColumn(p.t_start, p.horizon, 0.0);
  }
  const int col_T = k * z;
  double t_lo = std::max(p.t_start, p.t_goal_min), t_hi = p.horizon;
  if (p.objective == ObjectiveType::kFixedTime) t_lo = t_hi = p.final_time;
  // Min distance: the arrival time breaks ties among shortest paths, earliest first.
  lp.addColumn(t_lo, t_hi, by_length ? (p.objective == ObjectiveType::kMinDistance ? 1e-6 : 0.0) : 1.0);
  int col_len = -1;
  if (by_length) {
    col_len = lp.addColumn(0.0, inf, 1.0);
    for (int i = 1; i <= k; ++i) lp.addColumn(0.0, inf, 1.0);
  }

  // Point i as columns (or constants for the start and the goal position).
  auto x_col = [&](int i, int c) { return (i - 1) * z + c; };
  auto t_col = [&](int i) { return i == k + 1 ? col_T : (i - 1) * z + d; };

  // Row buffers, reused (thousands of these LPs per plan).
  std::vector<int> cols;
  std::vector<double> vals;

  // Speed rows for segment i -> i+1 (i = 0..k; point k+1 is (goal, T)):
  //   dir . (x_{i+1} - x_i) - cap (t_{i+1} - t_i) <= 0
  for (int i = 0; i <= k; ++i) {
    for (const VecX& dir : p.speed.dirs) {
      cols.clear();
      vals.clear();
      double rhs = 0.0;
      for (int c = 0; c < d; ++c) {
        if (dir[c] == 0.0) continue;
        if (i + 1 <= k) {
          cols.push_back(x_col(i + 1, c));
          vals.push_back(dir[c]);
        } else {
          rhs -= dir[c] * p.goal[c];
        }
        if (i >= 1) {
          cols.push_back(x_col(i, c));
          vals.push_back(-dir[c]);
        } else {
          rhs += dir[c] * from[c];
        }
      }
      cols.push_back(t_col(i + 1));
      vals.push_back(-p.speed.cap);
      if (i >= 1) {
        cols.push_back(t_col(i));
        vals.push_back(p.speed.cap);
      } else {
        rhs -= p.speed.cap * from[d];
      }
      lp.addRow(cols, vals, -inf, rhs);
    }
    // Time never runs backwards (implied by the per-axis rows, not by all).
    if (i >= 1) {
      cols.assign({t_col(i + 1), t_col(i)});
      vals.assign({1.0, -1.0});
      lp.addRow(cols, vals, 0.0, inf);
    }
  }
  // Length rows: len_i >= dir . (x_{i+1} - x_i).
  if (by_length) {
    for (int i = 0; i <= k; ++i) {
      for (const VecX& dir : p.length_dirs) {
        cols.assign({col_len + i});
        vals.assign({1.0});
        double rhs = 0.0;
        for (int c = 0; c < d; ++c) {
          if (i + 1 <= k) {
            cols.push_back(x_col(i + 1, c));
            vals.push_back(-dir[c]);
          } else {
            rhs += dir[c] * p.goal[c];
          }
          if (i >= 1) {
            cols.push_back(x_col(i, c));
            vals.push_back(dir[c]);
          } else {
            rhs -= dir[c] * from[c];
          }
        }
        lp.addRow(cols, vals, rhs, inf);
      }
    }
  }

  // Face rows: a . z_i + b >= 0. The keys of those in the LP, sorted: the
  // hints run to hundreds among many obstacles.
  SequenceLp out;
  std::vector<std::uint64_t> present;
  present.reserve(hints.size() + 8);
  auto inLp = [&](const FaceRow& r) { return std::binary_search(present.begin(), present.end(), keyOf(r)); };
  auto addFaceRow = [&](const FaceRow& r) {
    const SpaceTimeFace& f = p.pieces[r.piece].faces[r.face];
    cols.clear();
    vals.clear();
    double rhs = -f.b;
    for (int c = 0; c < d; ++c) {
      if (f.a[c] == 0.0) continue;
      if (r.point <= k) {
        cols.push_back(x_col(r.point, c));
        vals.push_back(f.a[c]);
      } else {
        rhs -= f.a[c] * p.goal[c];
      }
    }
    if (f.a[d] != 0.0) {
      cols.push_back(t_col(r.point));
      vals.push_back(f.a[d]);
    }
    if (cols.empty()) {
      if (rhs > kRowTolerance) out.feasible = false;  // a constant row that fails
      return;
    }
    lp.addRow(cols, vals, rhs, inf);
    out.rows.push_back(r);
    present.insert(std::upper_bound(present.begin(), present.end(), keyOf(r)), keyOf(r));
  };
  out.feasible = true;
  for (const FaceRow& r : hints) {
    if (r.point <= k + (goal_in_last ? 1 : 0) && !inLp(r)) addFaceRow(r);
  }
  if (!out.feasible) return out;

  auto pointAt = [&](const std::vector<double>& x, int i) {
    VecX zz(z);
    if (i <= k) {
      for (int c = 0; c < z; ++c) zz[c] = x[(i - 1) * z + c];
    } else {
      zz.head(d) = p.goal;
      zz[d] = x[col_T];
    }
    return zz;
  };
  const int n_pieces = static_cast<int>(p.pieces.size());
  for (int round = 0; round < kMaxLazyRounds; ++round) {
    ++out.solves;
    if (lp.solve() != LinearProgram::Status::kOptimal) {
      out.feasible = false;
      return out;
    }
    const std::vector<double>& x = lp.solution();
    // Every point must be outside every piece by its cells' faces.
    std::vector<FaceRow> violated;
    const int last = goal_in_last ? k + 1 : k;
    for (int i = 1; i <= last; ++i) {
      const VecX zi = pointAt(x, i);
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
    if (violated.empty()) {
      out.value = lp.objective();
      for (int i = 1; i <= k + 1; ++i) out.points.push_back(pointAt(x, i));
      return out;
    }
    for (const FaceRow& r : violated) {
      if (inLp(r)) {
        // Already a row yet violated beyond tolerance: solver inaccuracy.
        out.feasible = false;
        return out;
      }
      addFaceRow(r);
    }
  }
  out.feasible = false;
  return out;
}

}  // namespace stplan::planner::internal
