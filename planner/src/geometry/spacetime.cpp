#include "stplan/planner/spacetime.h"

#include <algorithm>

#include "geometry/geometry_internal.h"

namespace stplan::planner {

namespace {

struct Halfspace {
  VecX normal;  // unit
  double offset;
};

// The body grown by `inflation`, as half-spaces n.x + d <= 0: every face
// pushed out, and in 2D one more face per corner, along the bisector of its
// two edge normals, tangent to the rounded corner of the exact grown body
// (body + disc). Every face touches the exact grown body, so the result
// holds it (conservative), and corners overshoot it by a factor
// 1/cos(a/4) - 1 of the inflation for a corner turning by a (at most 8.2 %
// for a right angle) instead of 1/cos(a/2) - 1 (41 %) without the cuts.
std::vector<Halfspace> grownBody(const ConvexPolytope& body, double inflation) {
  std::vector<Halfspace> out;
  for (const Face& f : body.faces()) out.push_back({f.normal, f.offset - inflation});
  if (inflation <= 0.0 || body.dim() != 2) return out;
  const auto& faces = body.faces();
  const std::size_t n = faces.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Face& a = faces[i];
    const Face& b = faces[(i + 1) % n];  // shares vertex a.loop[1] == b.loop[0]
    VecX m = a.normal + b.normal;
    if (m.norm() < 1e-9) continue;
    m.normalize();
    const VecX& v = body.vertices()[a.loop[1]];
    out.push_back({m, -m.dot(v) - inflation});
  }
  return out;
}

}  // namespace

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
      for (const Halfspace& f : grownBody(obstacle.body, inflation)) {
        const double nv = f.normal.dot(span.velocity);
        SpaceTimeFace face;
        face.a = VecX::Zero(d + 1);
        face.a.head(d) = f.normal;
        face.a[d] = -nv;
        face.b = f.offset - f.normal.dot(span.offset_t0) + nv * span.t0;
        st.faces.push_back(face);
      }
      st.spatial_faces = st.faces.size();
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
    const std::size_t spatial = st.spatial_faces;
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
