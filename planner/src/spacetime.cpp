#include "stplan/planner/spacetime.h"

#include <algorithm>

#include "geometry_internal.h"

namespace stplan::planner {

std::vector<SpaceTimeObstacle> buildSpaceTimeObstacles(const Scenario& scenario,
                                                       double inflation, double t_begin) {
  const int d = scenario.dim();
  std::vector<SpaceTimeObstacle> out;
  for (std::size_t j = 0; j < scenario.obstacles.size(); ++j) {
    const Obstacle& obstacle = scenario.obstacles[j];
    for (const MotionSpan& span : obstacle.spans()) {
      if (span.t1 < t_begin) continue;
      SpaceTimeObstacle st;
      st.obstacle = static_cast<int>(j);
      st.piece = span.piece;
      st.t0 = span.t0;
      st.t1 = span.t1;
      st.velocity = span.velocity;
      st.offset_t0 = span.offset_t0;
      // x in the body at t  <=>  n.(x - o0 - v (t - t0)) + d <= 0
      //                      <=>  n.x - (n.v) t + (d - n.o0 + (n.v) t0) <= 0
      for (const Face& f : obstacle.body.faces()) {
        const double nv = f.normal.dot(span.velocity);
        SpaceTimeFace face;
        face.a = VecX::Zero(d + 1);
        face.a.head(d) = f.normal;
        face.a[d] = -nv;
        face.b = f.offset - f.normal.dot(span.offset_t0) + nv * span.t0 - inflation;
        st.faces.push_back(face);
      }
      if (span.t0 > t_begin) {
        SpaceTimeFace face{VecX::Zero(d + 1), span.t0};
        face.a[d] = -1.0;
        st.faces.push_back(face);
      }
      if (span.t1 < kForever) {
        SpaceTimeFace face{VecX::Zero(d + 1), -span.t1};
        face.a[d] = 1.0;
        st.faces.push_back(face);
      }
      out.push_back(std::move(st));
    }
  }
  return out;
}

std::vector<std::pair<double, double>> coverIntervals(const Scenario& scenario, const VecX& x,
                                                      double inflation, double tol) {
  const int d = scenario.dim();
  std::vector<std::pair<double, double>> intervals;
  for (const SpaceTimeObstacle& st : buildSpaceTimeObstacles(scenario, inflation, -kInfinity)) {
    // Along the line (x, t) every face is linear in t: a_x.x + a_t t + b < -tol.
    double lo = st.t0, hi = st.t1;
    const std::size_t spatial = scenario.obstacles[st.obstacle].body.faces().size();
    for (std::size_t f = 0; f < spatial && lo < hi; ++f) {
      const SpaceTimeFace& face = st.faces[f];
      const double c = face.a.head(d).dot(x) + face.b + tol;  // c + a_t t < 0
      const double at = face.a[d];
      if (at == 0.0) {
        if (c >= 0.0) hi = lo;
      } else if (at > 0.0) {
        hi = std::min(hi, -c / at);
      } else {
        lo = std::max(lo, -c / at);
      }
    }
    if (lo < hi) intervals.emplace_back(lo, hi);
  }
  std::sort(intervals.begin(), intervals.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& iv : intervals) {
    if (!merged.empty() && iv.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, iv.second);
    } else {
      merged.push_back(iv);
    }
  }
  return merged;
}

}  // namespace stplan::planner
