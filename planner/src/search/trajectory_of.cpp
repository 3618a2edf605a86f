#include "search/trajectory_of.h"

#include <cmath>

namespace stplan::planner::internal {

namespace {

constexpr double kSamePoint = 1e-12;  // s and m

}  // namespace

Trajectory trajectoryOf(const std::vector<VecX>& points, int dim) {
  Trajectory t;
  for (const VecX& z : points) {
    Waypoint w{z[dim], z.head(dim)};
    if (!t.empty() && std::abs(w.t - t.back().t) <= kSamePoint && (w.x - t.back().x).norm() <= kSamePoint) continue;
    if (t.size() >= 2) {
      const Waypoint& a = t[t.size() - 2];
      const Waypoint& b = t.back();
      const double span = w.t - a.t;
      if (span > 0.0 && b.t > a.t && b.t < w.t) {
        const VecX on_line = a.x + (w.x - a.x) * ((b.t - a.t) / span);
        if ((on_line - b.x).norm() <= kSamePoint) t.pop_back();
      }
    }
    t.push_back(w);
  }
  return t;
}

}  // namespace stplan::planner::internal
