#include "search/reachable_set.h"

#include <algorithm>
#include <array>
#include <cmath>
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

// The grid: cell i of axis c covers start[c] + (i + first[c] - 1/2 .. + 1/2) h,
// for the cells meeting the workspace; unused axes have one cell.
struct Grid {
  std::array<int, 3> first{0, 0, 0}, count{1, 1, 1};
  long total = 1;
  long index(const std::array<int, 3>& i) const {
    return (static_cast<long>(i[2]) * count[1] + i[1]) * count[0] + i[0];
  }
};

// A box of grid indices, both ends included (empty on an axis where lo > hi).
struct IndexBox {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
};

// Calls f(i) for every index i of the box, axis 0 fastest.
template <typename F>
void forEachIndex(const IndexBox& box, F&& f) {
  std::array<int, 3> i{0, 0, 0};
  for (i[2] = box.lo[2]; i[2] <= box.hi[2]; ++i[2]) {
    for (i[1] = box.lo[1]; i[1] <= box.hi[1]; ++i[1]) {
      for (i[0] = box.lo[0]; i[0] <= box.hi[0]; ++i[0]) f(i);
    }
  }
}

// The set of reachable cells, stepped in time.
class ReachableSet {
 public:
  ReachableSet(const Problem& p, double h) : p_(p), d_(p.dim), h_(h) {}

  // The grid over the workspace; false when it is too large (or empty).
  bool makeGrid() {
    for (int c = 0; c < d_; ++c) {
      grid_.first[c] = static_cast<int>(std::ceil((p_.ws_min[c] - p_.start[c]) / h_ - 0.5));
      const int last = static_cast<int>(std::floor((p_.ws_max[c] - p_.start[c]) / h_ + 0.5));
      grid_.count[c] = last - grid_.first[c] + 1;
      grid_.total *= grid_.count[c];
      if (grid_.count[c] <= 0 || grid_.total > kMaxGridCells) return false;
    }
    cur_.assign(grid_.total, 0);
    next_.assign(grid_.total, 0);
    for (int c = 0; c < d_; ++c) set_.lo[c] = set_.hi[c] = -grid_.first[c];
    cur_[grid_.index(set_.lo)] = 1;
    boxes_ = pieceBoxes(p_);
    return true;
  }

  // The set's bounding box grown by one cell per axis (within the grid).
  IndexBox grownBox() const {
    IndexBox g = set_;
    for (int c = 0; c < d_; ++c) {
      g.lo[c] = std::max(0, set_.lo[c] - 1);
      g.hi[c] = std::min(grid_.count[c] - 1, set_.hi[c] + 1);
    }
    return g;
  }

  // One time step to t over the grown box g: grow the set by one cell per
  // axis, drop the cells held at t. True when the set is then empty.
  bool step(const IndexBox& g, double t) {
    grow(g);
    drop(g, t);
    return commit(g);
  }

 private:
  // Grow by one cell per axis: next = the cells next to (or in) the set.
  void grow(const IndexBox& g) {
    forEachIndex(g, [&](const std::array<int, 3>& i) {
      std::uint8_t any = 0;
      std::array<int, 3> q{0, 0, 0};
      for (q[2] = std::max(set_.lo[2], i[2] - 1); q[2] <= std::min(set_.hi[2], i[2] + 1) && !any; ++q[2]) {
        for (q[1] = std::max(set_.lo[1], i[1] - 1); q[1] <= std::min(set_.hi[1], i[1] + 1) && !any; ++q[1]) {
          for (q[0] = std::max(set_.lo[0], i[0] - 1); q[0] <= std::min(set_.hi[0], i[0] + 1) && !any; ++q[0]) {
            any = cur_[grid_.index(q)];
          }
        }
      }
      next_[grid_.index(i)] = any;
    });
  }

  // Drop the cells that the pieces (each whole, or together in parts, as
  // two obstacles that close a gap inside one cell) and the outside of the
  // workspace hold at t.
  void drop(const IndexBox& g, double t) {
    touched_.clear();
    for (std::size_t j = 0; j < p_.pieces.size(); ++j) {
      const SpaceTimeObstacle& piece = p_.pieces[j];
      if (t <= piece.t0 || t >= piece.t1) continue;
      const PieceBox box = sweptBox(piece, boxes_[j], t, t);
      IndexBox meet;
      bool meets = true;
      for (int c = 0; c < d_ && meets; ++c) {
        // Cells meeting the box: start + (i -+ 1/2) h overlaps [lo, hi].
        meet.lo[c] = std::max(g.lo[c], static_cast<int>(std::ceil((box.lo[c] - p_.start[c]) / h_ - 0.5)) -
                                            grid_.first[c]);
        meet.hi[c] = std::min(g.hi[c], static_cast<int>(std::floor((box.hi[c] - p_.start[c]) / h_ + 0.5)) -
                                            grid_.first[c]);
        meets = meet.lo[c] <= meet.hi[c];
      }
      if (!meets) continue;
      forEachIndex(meet, [&](const std::array<int, 3>& i) {
        if (next_[grid_.index(i)]) touched_.push_back({grid_.index(i), i, static_cast<int>(j)});
      });
    }
    std::stable_sort(touched_.begin(), touched_.end(),
                     [](const Touch& x, const Touch& y) { return x.cell < y.cell; });
    VecX lo_x(d_), hi_x(d_);
    for (std::size_t q = 0; q < touched_.size();) {
      std::size_t e = q;
      pieces_.clear();
      for (; e < touched_.size() && touched_[e].cell == touched_[q].cell; ++e) pieces_.push_back(touched_[e].piece);
      cellBox(touched_[q].at, lo_x, hi_x);
      if (covered(lo_x, hi_x, pieces_, t, 0)) next_[touched_[q].cell] = 0;
      q = e;
    }
  }

  // The new set and its bounding box; true when it is empty.
  bool commit(const IndexBox& g) {
    bool empty = true;
    IndexBox b{g.hi, g.lo};
    forEachIndex(g, [&](const std::array<int, 3>& i) {
      const long k = grid_.index(i);
      cur_[k] = next_[k];
      next_[k] = 0;
      if (!cur_[k]) return;
      empty = false;
      for (int c = 0; c < 3; ++c) {
        b.lo[c] = std::min(b.lo[c], i[c]);
        b.hi[c] = std::max(b.hi[c], i[c]);
      }
    });
    if (!empty) set_ = b;
    return empty;
  }

  void cellBox(const std::array<int, 3>& i, VecX& a, VecX& b) const {
    for (int c = 0; c < d_; ++c) {
      a[c] = p_.start[c] + (i[c] + grid_.first[c] - 0.5) * h_;
      b[c] = a[c] + h_;
    }
  }

  // Does the piece hold the box [a, b] at time t (every corner inside by the margin)?
  bool holds(const SpaceTimeObstacle& piece, const VecX& a, const VecX& b, double t) {
    corner_.resize(d_ + 1);
    corner_[d_] = t;
    for (int m = 0; m < (1 << d_); ++m) {
      for (int c = 0; c < d_; ++c) corner_[c] = (m >> c) & 1 ? b[c] : a[c];
      for (const SpaceTimeFace& f : piece.faces) {
        if (f.eval(corner_) > -kInsideMargin) return false;
      }
    }
    return true;
  }

  // Is every point of [a, b] outside the workspace or inside one of `js`?
  bool covered(const VecX& a, const VecX& b, const std::vector<int>& js, double t, int depth) {
    for (int c = 0; c < d_; ++c) {
      if (b[c] < p_.ws_min[c] || a[c] > p_.ws_max[c]) return true;
    }
    for (int j : js) {
      if (holds(p_.pieces[j], a, b, t)) return true;
    }
    if (depth == kMaxSplitDepth) return false;
    VecX ca(d_), cb(d_);
    for (int m = 0; m < (1 << d_); ++m) {
      for (int c = 0; c < d_; ++c) {
        const double mid = 0.5 * (a[c] + b[c]);
        ca[c] = (m >> c) & 1 ? mid : a[c];
        cb[c] = (m >> c) & 1 ? b[c] : mid;
      }
      if (!covered(ca, cb, js, t, depth + 1)) return false;
    }
    return true;
  }

  struct Touch {
    long cell;
    std::array<int, 3> at;
    int piece;  // whose box meets the cell
  };

  const Problem& p_;
  const int d_;
  const double h_;
  Grid grid_;
  std::vector<std::uint8_t> cur_, next_;
  IndexBox set_;  // bounding box of the set
  std::vector<PieceBox> boxes_;
  std::vector<Touch> touched_;
  std::vector<int> pieces_;
  VecX corner_;
};

}  // namespace

ReachResult reachableSetEmpties(const Problem& p, double h, double vmax, long max_work, const Budget& budget) {
  ReachResult out;
  if (!(h > 0.0) || !(vmax > 0.0)) return out;
  ReachableSet set(p, h);
  if (!set.makeGrid()) return out;
  const double dt = h / vmax;
  long work = 0;
  for (long step = 1;; ++step) {
    const double t = p.t_start + step * dt;
    if (t > p.horizon) return out;
    const IndexBox g = set.grownBox();
    long volume = 1;
    for (int c = 0; c < p.dim; ++c) volume *= g.hi[c] - g.lo[c] + 1;
    work += volume + static_cast<long>(p.pieces.size());
    if (work > max_work || budget.timeUp() || budget.interrupted()) return out;
    if (set.step(g, t)) {
      out.empties = true;
      out.time = t;
      return out;
    }
  }
}

}  // namespace stplan::planner::internal
