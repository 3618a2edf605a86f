#include "reachable_set.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "piece_boxes.h"

namespace stplan::planner::internal {

namespace {

// A cell is dropped only when its corners are this far (face value, m)
// inside one piece: the closed cell then lies in the open interior.
constexpr double kInsideMargin = 1e-9;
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
  VecX corner(d + 1);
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
    // Drop the cells some piece holds entirely at t.
    corner[d] = t;
    for (std::size_t j = 0; j < p.pieces.size(); ++j) {
      const SpaceTimeObstacle& piece = p.pieces[j];
      if (t <= piece.t0 || t >= piece.t1) continue;
      std::array<int, 3> a{0, 0, 0}, b{0, 0, 0};
      bool meets = true;
      for (int c = 0; c < d && meets; ++c) {
        const double shift = piece.velocity[c] * (t - piece.t0);
        // Cells wholly inside the box: start + (i -+ 1/2) h within [lo, hi].
        a[c] = std::max(nlo[c], static_cast<int>(std::ceil((boxes[j].lo[c] + shift - p.start[c]) / h + 0.5)) - first[c]);
        b[c] = std::min(nhi[c], static_cast<int>(std::floor((boxes[j].hi[c] + shift - p.start[c]) / h - 0.5)) - first[c]);
        meets = a[c] <= b[c];
      }
      if (!meets) continue;
      for (i[2] = a[2]; i[2] <= b[2]; ++i[2]) {
        for (i[1] = a[1]; i[1] <= b[1]; ++i[1]) {
          for (i[0] = a[0]; i[0] <= b[0]; ++i[0]) {
            std::uint8_t& cell = next[index(i)];
            if (!cell) continue;
            bool inside = true;
            for (int m = 0; m < (1 << d) && inside; ++m) {
              for (int c = 0; c < d; ++c) {
                corner[c] = p.start[c] + (i[c] + first[c] + ((m >> c) & 1 ? 0.5 : -0.5)) * h;
              }
              for (const SpaceTimeFace& f : piece.faces) {
                if (f.eval(corner) > -kInsideMargin) {
                  inside = false;
                  break;
                }
              }
            }
            if (inside) cell = 0;
          }
        }
      }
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
