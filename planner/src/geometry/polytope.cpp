#include "stplan/planner/polytope.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/geometry_internal.h"

namespace stplan::planner {

namespace {

double cross2(const VecX& a, const VecX& b) { return a[0] * b[1] - a[1] * b[0]; }

double scaleOf(const std::vector<VecX>& points) {
  double s = 1.0;
  for (const VecX& p : points) s = std::max(s, p.cwiseAbs().maxCoeff());
  return s;
}

}  // namespace

ConvexPolytope ConvexPolytope::box(const VecX& center, const VecX& half_extents) {
  const int d = static_cast<int>(center.size());
  if (d != half_extents.size() || (d != 2 && d != 3)) {
    throw GeometryError("box: center and half_extents must both have 2 or 3 entries");
  }
  for (int i = 0; i < d; ++i) {
    if (!(half_extents[i] > 0.0)) throw GeometryError("box: half_extents must be > 0");
  }
  std::vector<VecX> corners;
  for (int mask = 0; mask < (1 << d); ++mask) {
    VecX c = center;
    for (int i = 0; i < d; ++i) c[i] += ((mask >> i) & 1) ? half_extents[i] : -half_extents[i];
    corners.push_back(c);
  }
  if (d == 2) {
    std::swap(corners[2], corners[3]);  // (-,-) (+,-) (+,+) (-,+): counter-clockwise
    return polygon(corners);
  }
  return hull(corners);
}

ConvexPolytope ConvexPolytope::polygon(const std::vector<VecX>& input) {
  const std::size_t n = input.size();
  if (n < 3) throw GeometryError("polygon: needs at least 3 vertices");
  for (const VecX& v : input) {
    if (v.size() != 2) throw GeometryError("polygon: vertices must have 2 coordinates");
  }
  std::vector<VecX> v = input;
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross2(v[i], v[(i + 1) % n]);
  const double eps = 1e-12 * scaleOf(v) * scaleOf(v);
  if (std::abs(area2) <= eps) throw GeometryError("polygon: zero area (degenerate)");
  if (area2 < 0.0) std::reverse(v.begin(), v.end());
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const VecX e0 = v[(i + 1) % n] - v[i];
    const VecX e1 = v[(i + 2) % n] - v[(i + 1) % n];
    if (e0.norm() <= 1e-12 * scaleOf(v)) throw GeometryError("polygon: repeated vertex");
    const double c = cross2(e0, e1);
    if (c <= eps) {
      throw GeometryError(c < -eps ? "polygon: not convex"
                                   : "polygon: collinear consecutive vertices (degenerate)");
    }
    turning += std::atan2(c, e0.dot(e1));
  }
  // Same-sign turns can still wind twice (a pentagram): the total must be one turn.
  if (std::abs(turning - 2.0 * std::numbers::pi) > 1e-6) {
    throw GeometryError("polygon: not convex (self-intersecting)");
  }
  ConvexPolytope p;
  p.dim_ = 2;
  p.vertices_ = v;
  for (std::size_t i = 0; i < n; ++i) {
    const VecX e = v[(i + 1) % n] - v[i];
    VecX normal(2);
    normal << e[1], -e[0];
    normal.normalize();
    p.faces_.push_back(Face{normal, -normal.dot(v[i]),
                            {static_cast<int>(i), static_cast<int>((i + 1) % n)}});
  }
  return p;
}

ConvexPolytope ConvexPolytope::hull(const std::vector<VecX>& points) {
  internal::HullResult h = internal::convexHull3d(points);
  ConvexPolytope p;
  p.dim_ = 3;
  p.vertices_ = std::move(h.vertices);
  p.faces_ = std::move(h.faces);
  return p;
}

double ConvexPolytope::signedDistance(const VecX& q) const {
  double s_max = -kInfinity;
  for (const Face& f : faces_) s_max = std::max(s_max, f.normal.dot(q) + f.offset);
  if (s_max <= 0.0) return s_max;  // inside: depth is the nearest face plane
  double best = kInfinity;
  for (const Face& f : faces_) {
    const double s = f.normal.dot(q) + f.offset;
    if (s <= 0.0) continue;  // the nearest point lies on a face that sees q
    if (dim_ == 2) {
      best = std::min(best, internal::pointSegmentDistance(q, vertices_[f.loop[0]],
                                                           vertices_[f.loop[1]]));
    } else {
      best = std::min(best, internal::pointFaceDistance(q, f, vertices_, s));
    }
  }
  return best;
}

ConvexPolytope ConvexPolytope::translated(const VecX& shift) const {
  ConvexPolytope p = *this;
  for (VecX& v : p.vertices_) v += shift;
  for (Face& f : p.faces_) f.offset -= f.normal.dot(shift);
  return p;
}

VecX ConvexPolytope::lower() const {
  VecX lo = vertices_.front();
  for (const VecX& v : vertices_) lo = lo.cwiseMin(v);
  return lo;
}

VecX ConvexPolytope::upper() const {
  VecX hi = vertices_.front();
  for (const VecX& v : vertices_) hi = hi.cwiseMax(v);
  return hi;
}

VecX ConvexPolytope::centroid() const {
  VecX c = VecX::Zero(dim_);
  for (const VecX& v : vertices_) c += v;
  return c / static_cast<double>(vertices_.size());
}

double ConvexPolytope::boundingRadius() const {
  const VecX c = centroid();
  double r = 0.0;
  for (const VecX& v : vertices_) r = std::max(r, (v - c).norm());
  return r;
}

}  // namespace stplan::planner
