#include "search/reachable_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "search/piece_boxes.h"

namespace stplan::planner::internal {

namespace {

// A cell is dropped only when its corners are this far (face value, m)
// inside one piece: the closed cell then lies in the open interior.
constexpr double kInsideMargin = 1e-9;
// A cell that no single piece holds is halved per axis this many times to
// see whether the pieces together (and the outside of the workspace) do.
constexpr int kMaxSplitDepth = 3;
// Dense grids beyond this many cells are not attempted.
constexpr long kMaxGridCells = 1L << 24;

}  // namespace

ReachResult reachableSetEmpties(const Problem& p, double h, double vmax, long max_work,
                                std::chrono::steady_clock::time_point deadline) {
  ReachResult out;
  const int d = p.dim;
  if (!(h > 0.0) || !(vmax > 0.0)) return out;
  // Cell i of axis c covers start[c] + (i - 1/2 .. i + 1/2) h; those meeting the workspace.
  std::array<int, 3> first{0, 0, 0}, count{1, 1, 1};
  long total = 1;
  for (int c = 0; c < d; ++c) {
    first[c] = static_cast<int>(std::ceil((p.ws_min[c] - p.start[c]) / h - 0.5));
    const int last = static_cast<int>(std::floor((p.ws_max[c] - p.start[c]) / h + 0.5));
    count[c] = last - first[c] + 1;
    total *= count[c];
    if (count[c] <= 0 || total > kMaxGridCells) return out;
  }
  auto index = [&](const std::array<int, 3>& i) {
    return (static_cast<long>(i[2]) * count[1] + i[1]) * count[0] + i[0];
  };
  std::vector<std::uint8_t> cur(total, 0), next(total, 0);
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};  // bounding box of the set, grid indices
  for (int c = 0; c < d; ++c) lo[c] = hi[c] = -first[c];
  cur[index(lo)] = 1;

  const std::vector<PieceBox> boxes = pieceBoxes(p);
  const double dt = h / vmax;
  long work = 0;
  struct Touch {
    long cell;
    std::array<int, 3> at;
    int piece;  // whose box meets the cell
  };
  std::vector<Touch> touched;
  std::vector<int> pieces;
  VecX lo_x(d), hi_x(d);
  auto cellBox = [&](const std::array<int, 3>& i, VecX& a, VecX& b) {
    for (int c = 0; c < d; ++c) {
      a[c] = p.start[c] + (i[c] + first[c] - 0.5) * h;
      b[c] = a[c] + h;
    }
  };
  // Does piece j hold the box [a, b] at time t (every corner inside by the margin)?
  VecX corner(d + 1);
  auto holds = [&](const SpaceTimeObstacle& piece, const VecX& a, const VecX& b, double t) {
    corner[d] = t;
    for (int m = 0; m < (1 << d); ++m) {
      for (int c = 0; c < d; ++c) corner[c] = (m >> c) & 1 ? b[c] : a[c];
      for (const SpaceTimeFace& f : piece.faces) {
        if (f.eval(corner) > -kInsideMargin) return false;
      }
    }
    return true;
  };
  // Is every point of [a, b] outside the workspace or inside one of `pieces`?
  std::function<bool(const VecX&, const VecX&, const std::vector<int>&, double, int)> covered =
      [&](const VecX& a, const VecX& b, const std::vector<int>& js, double t, int depth) {
        for (int c = 0; c < d; ++c) {
          if (b[c] < p.ws_min[c] || a[c] > p.ws_max[c]) return true;
        }
        for (int j : js) {
          if (holds(p.pieces[j], a, b, t)) return true;
        }
        if (depth == kMaxSplitDepth) return false;
        VecX ca(d), cb(d);
        for (int m = 0; m < (1 << d); ++m) {
          for (int c = 0; c < d; ++c) {
            const double mid = 0.5 * (a[c] + b[c]);
            ca[c] = (m >> c) & 1 ? mid : a[c];
            cb[c] = (m >> c) & 1 ? b[c] : mid;
          }
          if (!covered(ca, cb, js, t, depth + 1)) return false;
        }
        return true;
      };
  for (long step = 1;; ++step) {
    const double t = p.t_start + step * dt;
    if (t > p.horizon) return out;
    std::array<int, 3> nlo = lo, nhi = hi;
    long volume = 1;
    for (int c = 0; c < d; ++c) {
      nlo[c] = std::max(0, lo[c] - 1);
      nhi[c] = std::min(count[c] - 1, hi[c] + 1);
      volume *= nhi[c] - nlo[c] + 1;
    }
    work += volume + static_cast<long>(p.pieces.size());
    if (work > max_work || std::chrono::steady_clock::now() > deadline) return out;
    // Grow by one cell per axis.
    std::array<int, 3> i{0, 0, 0};
    for (i[2] = nlo[2]; i[2] <= nhi[2]; ++i[2]) {
      for (i[1] = nlo[1]; i[1] <= nhi[1]; ++i[1]) {
        for (i[0] = nlo[0]; i[0] <= nhi[0]; ++i[0]) {
          std::uint8_t any = 0;
          std::array<int, 3> q{0, 0, 0};
          for (q[2] = std::max(lo[2], i[2] - 1); q[2] <= std::min(hi[2], i[2] + 1) && !any; ++q[2]) {
            for (q[1] = std::max(lo[1], i[1] - 1); q[1] <= std::min(hi[1], i[1] + 1) && !any; ++q[1]) {
              for (q[0] = std::max(lo[0], i[0] - 1); q[0] <= std::min(hi[0], i[0] + 1) && !any; ++q[0]) {
                any = cur[index(q)];
              }
            }
          }
          next[index(i)] = any;
        }
      }
    }
    // Drop the cells that the pieces (each whole, or together in parts, as
    // two obstacles that close a gap inside one cell) and the outside of the
    // workspace hold at t.
    touched.clear();
    for (std::size_t j = 0; j < p.pieces.size(); ++j) {
      const SpaceTimeObstacle& piece = p.pieces[j];
      if (t <= piece.t0 || t >= piece.t1) continue;
      const PieceBox box = sweptBox(piece, boxes[j], t, t);
      std::array<int, 3> a{0, 0, 0}, b{0, 0, 0};
      bool meets = true;
      for (int c = 0; c < d && meets; ++c) {
        // Cells meeting the box: start + (i -+ 1/2) h overlaps [lo, hi].
        a[c] = std::max(nlo[c], static_cast<int>(std::ceil((box.lo[c] - p.start[c]) / h - 0.5)) - first[c]);
        b[c] = std::min(nhi[c], static_cast<int>(std::floor((box.hi[c] - p.start[c]) / h + 0.5)) - first[c]);
        meets = a[c] <= b[c];
      }
      if (!meets) continue;
      for (i[2] = a[2]; i[2] <= b[2]; ++i[2]) {
        for (i[1] = a[1]; i[1] <= b[1]; ++i[1]) {
          for (i[0] = a[0]; i[0] <= b[0]; ++i[0]) {
            if (next[index(i)]) touched.push_back({index(i), i, static_cast<int>(j)});
          }
        }
      }
    }
    std::stable_sort(touched.begin(), touched.end(), [](const Touch& x, const Touch& y) { return x.cell < y.cell; });
    for (std::size_t q = 0; q < touched.size();) {
      std::size_t e = q;
      pieces.clear();
      for (; e < touched.size() && touched[e].cell == touched[q].cell; ++e) pieces.push_back(touched[e].piece);
      cellBox(touched[q].at, lo_x, hi_x);
      if (covered(lo_x, hi_x, pieces, t, 0)) next[touched[q].cell] = 0;
      q = e;
    }
    // The new set and its bounding box.
    bool empty = true;
    std::array<int, 3> blo = nhi, bhi = nlo;
    for (i[2] = nlo[2]; i[2] <= nhi[2]; ++i[2]) {
      for (i[1] = nlo[1]; i[1] <= nhi[1]; ++i[1]) {
        for (i[0] = nlo[0]; i[0] <= nhi[0]; ++i[0]) {
          const long k = index(i);
          cur[k] = next[k];
          next[k] = 0;
          if (!cur[k]) continue;
          empty = false;
          for (int c = 0; c < 3; ++c) {
            blo[c] = std::min(blo[c], i[c]);
            bhi[c] = std::max(bhi[c], i[c]);
          }
        }
      }
    }
    if (empty) {
      out.empties = true;
      out.time = t;
      return out;
    }
    lo = blo;
    hi = bhi;
  }
}

}  // namespace stplan::planner::internal
