#include "search/lattice_search.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "search/piece_boxes.h"
#include "geometry/segment_clip.h"

namespace stplan::planner::internal {

namespace {

// Steps keep this far (m, in face value) off every piece: rounding of the
// lattice coordinates cannot then put a step inside one.
constexpr double kClearance = 1e-9;
// A bucket of the piece index spans this many lattice steps per axis and in time.
constexpr int kBucketSteps = 16;
// Weighted A*, greedy: a first plan fast rather than the lattice's best (the
// LP polishes it); with w = 2 the 3D scenario space3d.json, where the robot
// waits 9 s at a wall, took over 2 million states, with 10 it takes 0.43 million.
constexpr double kGreedyWeight = 10.0;
// From this many time steps of travel away, the straight segment to the goal is tried.
constexpr int kConnectSteps = 8;
// Lattice coordinates are packed into 16 bits each.
constexpr int kMaxIndex = 32000;

struct State {
  std::int32_t parent;
  std::int32_t step;
  std::array<std::int16_t, 3> at;  // lattice offsets from the start per axis
};

struct Open {
  double prio;
  double tie;  // straight-line distance to the goal
  std::int32_t step;
  std::int32_t id;
  // Among equal keys (the per-axis limit makes many paths equally fast), the
  // nearest to the goal as the crow flies, then the most advanced.
  bool operator<(const Open& o) const {
    if (prio != o.prio) return prio > o.prio;
    if (tie != o.tie) return tie > o.tie;
    return step < o.step;
  }
};

class Lattice {
 public:
  Lattice(const Problem& p, double h, const LatticeLimits& limits) : p_(p), h_(h), limits_(limits) {
    d_ = p.dim;
    // All offsets in {-1, 0, 1}^d; the time step lets the longest of them
    // (a diagonal) keep the speed limit.
    const int n = d_ == 2 ? 9 : 27;
    for (int m = 0; m < n; ++m) {
      std::array<int, 3> off{0, 0, 0};
      int rest = m;
      for (int c = 0; c < d_; ++c) {
        off[c] = rest % 3 - 1;
        rest /= 3;
      }
      moves_.push_back(off);
      for (const VecX& dir : p.speed.dirs) {
        double s = 0.0;
        for (int c = 0; c < d_; ++c) s += dir[c] * off[c] * h;
        dt_ = std::max(dt_, s / p.speed.cap);
      }
    }
    t_lo_ = std::max(p.t_start, p.t_goal_min);
    boxes_ = pieceBoxes(p);
  }

  LatticePath run() {
    LatticePath out;
    if (!(dt_ > 0.0)) return out;
    const long max_step = std::min<long>(kMaxIndex, static_cast<long>((p_.horizon - p_.t_start) / dt_));
    states_.push_back({-1, 0, {0, 0, 0}});
    seen_.insert(pack(states_[0].at, 0));
    const VecX z0 = point(states_[0]);
    push(0, z0, std::max(z0[d_] + travel(z0), t_lo_));
    long pops = 0;
    while (!open_.empty()) {
      if ((++pops & 1023) == 0 && stop()) break;
      const Open e = open_.top();
      open_.pop();
      const State s = states_[e.id];
      const VecX z = point(s);
      if (travel(z) <= kConnectSteps * dt_ + 1e-12) {
        const double T = arrival(z);
        VecX goal(d_ + 1);
        goal.head(d_) = p_.goal;
        goal[d_] = T;
        if (T <= p_.horizon && clear(z, goal)) {
          out.points = path(e.id);
          out.points.push_back(goal);
          break;
        }
      }
      if (s.step >= max_step) continue;
      for (const auto& m : moves_) {
        std::array<std::int16_t, 3> at = s.at;
        bool inside = true;
        for (int c = 0; c < d_; ++c) {
          const int i = at[c] + m[c];
          const double x = p_.start[c] + i * h_;
          if (std::abs(i) > kMaxIndex || x < p_.ws_min[c] || x > p_.ws_max[c]) inside = false;
          at[c] = static_cast<std::int16_t>(i);
        }
        if (!inside) continue;
        const std::uint64_t key = pack(at, s.step + 1);
        if (seen_.count(key)) continue;
        const State next{e.id, s.step + 1, at};
        const VecX zn = point(next);
        const double free_arrival = zn[d_] + travel(zn);  // at full speed, obstacles aside
        const double f = std::max(free_arrival, t_lo_);
        if (f > p_.horizon || (p_.objective == ObjectiveType::kFixedTime && free_arrival > p_.final_time)) continue;
        if (!stepClear(z, zn, s.step)) continue;
        seen_.insert(key);
        states_.push_back(next);
        push(static_cast<int>(states_.size()) - 1, zn, f);
      }
      if (static_cast<long>(states_.size()) >= limits_.max_states) break;
    }
    out.states = static_cast<long>(states_.size());
    return out;
  }

 private:
  bool stop() const { return limits_.budget.timeUp() || limits_.budget.interrupted(); }

  VecX point(const State& s) const {
    VecX z(d_ + 1);
    for (int c = 0; c < d_; ++c) z[c] = p_.start[c] + s.at[c] * h_;
    z[d_] = p_.t_start + s.step * dt_;
    return z;
  }

  static std::uint64_t pack(const std::array<std::int16_t, 3>& at, std::int32_t step) {
    std::uint64_t k = static_cast<std::uint16_t>(step);
    for (std::int16_t a : at) k = (k << 16) | static_cast<std::uint16_t>(a);
    return k;
  }

  // Least time from z to the goal under the speed rows.
  double travel(const VecX& z) const {
    double t = 0.0;
    for (const VecX& dir : p_.speed.dirs) {
      double s = 0.0;
      for (int c = 0; c < d_; ++c) s += dir[c] * (p_.goal[c] - z[c]);
      t = std::max(t, s / p_.speed.cap);
    }
    return t;
  }

  double arrival(const VecX& z) const {
    if (p_.objective == ObjectiveType::kFixedTime) return p_.final_time;
    return std::max(z[d_] + travel(z), t_lo_);
  }

  // State `id` at z, whose arrival bound is f.
  void push(int id, const VecX& z, double f) {
    double dist = 0.0;
    for (int c = 0; c < d_; ++c) dist += (p_.goal[c] - z[c]) * (p_.goal[c] - z[c]);
    open_.push({z[d_] + kGreedyWeight * (f - z[d_]), dist, states_[id].step, id});
  }

  // Straight runs merged: the path's corners, from the start.
  std::vector<VecX> path(int id) const {
    std::vector<int> chain;
    for (int at = id; at >= 0; at = states_[at].parent) chain.push_back(at);
    std::reverse(chain.begin(), chain.end());
    std::vector<VecX> pts{point(states_[chain[0]])};
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const bool last = i + 1 == chain.size();
      if (!last) {
        const State &a = states_[chain[i - 1]], &b = states_[chain[i]], &c = states_[chain[i + 1]];
        bool straight = true;
        for (int k = 0; k < d_; ++k) straight = straight && b.at[k] - a.at[k] == c.at[k] - b.at[k];
        if (straight) continue;
      }
      pts.push_back(point(states_[chain[i]]));
    }
    return pts;
  }

  // Pieces that may meet bucket (slab, cells): built on first use.
  const std::vector<int>& bucket(int slab, const std::array<int, 3>& cell) {
    std::uint64_t key = static_cast<std::uint16_t>(slab);
    for (int c = 0; c < 3; ++c) key = (key << 16) | static_cast<std::uint16_t>(cell[c]);
    auto [it, fresh] = buckets_.try_emplace(key);
    if (!fresh) return it->second;
    const double span_t = kBucketSteps * dt_, span_x = kBucketSteps * h_;
    const double ta = p_.t_start + slab * span_t, tb = ta + span_t;
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      const SpaceTimeObstacle& piece = p_.pieces[j];
      const double a = std::max(ta, piece.t0), b = std::min(tb, piece.t1);
      if (a > b) continue;
      const PieceBox swept = sweptBox(piece, boxes_[j], a, b);
      bool meets = true;
      for (int c = 0; c < d_ && meets; ++c) {
        const double cell_lo = p_.ws_min[c] + cell[c] * span_x;
        meets = swept.hi[c] >= cell_lo - 1e-9 && swept.lo[c] <= cell_lo + span_x + 1e-9;
      }
      if (meets) it->second.push_back(j);
    }
    return it->second;
  }

  // One lattice step a -> b starting at time step `step`.
  bool stepClear(const VecX& a, const VecX& b, int step) {
    const int slab = step / kBucketSteps;
    const double span_x = kBucketSteps * h_;
    std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int c = 0; c < d_; ++c) {
      lo[c] = static_cast<int>(std::floor((std::min(a[c], b[c]) - p_.ws_min[c]) / span_x));
      hi[c] = static_cast<int>(std::floor((std::max(a[c], b[c]) - p_.ws_min[c]) / span_x));
    }
    ++stamp_;
    if (mark_.size() != p_.pieces.size()) mark_.assign(p_.pieces.size(), 0);
    std::array<int, 3> cell{0, 0, 0};
    for (cell[0] = lo[0]; cell[0] <= hi[0]; ++cell[0]) {
      for (cell[1] = lo[1]; cell[1] <= hi[1]; ++cell[1]) {
        for (cell[2] = lo[2]; cell[2] <= hi[2]; ++cell[2]) {
          for (int j : bucket(slab, cell)) {
            if (mark_[j] == stamp_) continue;
            mark_[j] = stamp_;
            if (segmentEntry(p_.pieces[j], a, b, kClearance) != kForever) return false;
          }
        }
      }
    }
    return true;
  }

  // Any segment: every piece whose time span it overlaps.
  bool clear(const VecX& a, const VecX& b) const {
    for (const SpaceTimeObstacle& piece : p_.pieces) {
      if (piece.t1 < a[d_] || piece.t0 > b[d_]) continue;
      if (segmentEntry(piece, a, b, kClearance) != kForever) return false;
    }
    return true;
  }

  const Problem& p_;
  const double h_;
  const LatticeLimits& limits_;
  int d_ = 2;
  double dt_ = 0.0;
  double t_lo_ = 0.0;
  std::vector<std::array<int, 3>> moves_;
  std::vector<PieceBox> boxes_;
  std::unordered_map<std::uint64_t, std::vector<int>> buckets_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  std::vector<State> states_;
  std::unordered_set<std::uint64_t> seen_;
  std::priority_queue<Open> open_;
};

}  // namespace

LatticePath latticePath(const Problem& problem, double spacing, const LatticeLimits& limits) {
  return Lattice(problem, spacing, limits).run();
}

}  // namespace stplan::planner::internal
