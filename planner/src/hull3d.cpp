// Convex hull of a small 3D point set and point-to-face distances.
// Brute force over point triples: O(n^4), meant for obstacle bodies of at
// most a few dozen vertices (the reader caps them).
#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Geometry>

#include "geometry_internal.h"

namespace stplan::planner::internal {

namespace {

using Vec3 = Eigen::Vector3d;

Vec3 v3(const VecX& p) { return Vec3(p[0], p[1], p[2]); }

}  // namespace

double pointSegmentDistance(const VecX& q, const VecX& a, const VecX& b) {
  const VecX ab = b - a;
  const double len2 = ab.squaredNorm();
  double s = len2 > 0.0 ? (q - a).dot(ab) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return (q - (a + s * ab)).norm();
}

double pointFaceDistance(const VecX& q, const Face& face, const std::vector<VecX>& vertices,
                         double s) {
  // The foot of q on the plane is inside the face when it is on the inner
  // side of every edge; then the plane distance is the answer.
  const Vec3 n = v3(face.normal);
  const Vec3 foot = v3(q) - s * n;
  bool inside = true;
  const std::size_t m = face.loop.size();
  for (std::size_t i = 0; i < m && inside; ++i) {
    const Vec3 a = v3(vertices[face.loop[i]]);
    const Vec3 b = v3(vertices[face.loop[(i + 1) % m]]);
    if ((b - a).cross(foot - a).dot(n) < 0.0) inside = false;
  }
  if (inside) return s;
  double best = kInfinity;
  for (std::size_t i = 0; i < m; ++i) {
    best = std::min(best, pointSegmentDistance(q, vertices[face.loop[i]],
                                               vertices[face.loop[(i + 1) % m]]));
  }
  return best;
}

HullResult convexHull3d(const std::vector<VecX>& input) {
  for (const VecX& p : input) {
    if (p.size() != 3) throw GeometryError("polytope: vertices must have 3 coordinates");
  }
  double scale = 1.0;
  for (const VecX& p : input) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double eps = 1e-9 * scale;
  // Drop repeated points.
  std::vector<Vec3> pts;
  for (const VecX& p : input) {
    const Vec3 q = v3(p);
    bool seen = false;
    for (const Vec3& o : pts) seen = seen || (o - q).norm() <= eps;
    if (!seen) pts.push_back(q);
  }
  const std::size_t n = pts.size();
  if (n < 4) throw GeometryError("polytope: needs at least 4 distinct vertices");

  struct Plane {
    Vec3 normal;
    double offset;
  };
  std::vector<Plane> planes;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 normal = (pts[j] - pts[i]).cross(pts[k] - pts[i]);
        const double len = normal.norm();
        if (len <= eps * scale) continue;
        normal /= len;
        double offset = -normal.dot(pts[i]);
        bool below = true, above = true;
        for (const Vec3& p : pts) {
          const double s = normal.dot(p) + offset;
          below = below && s <= eps;
          above = above && s >= -eps;
        }
        if (!below && !above) continue;
        if (!below) {
          normal = -normal;
          offset = -offset;
        }
        bool dup = false;
        for (const Plane& pl : planes) {
          dup = dup || ((pl.normal - normal).norm() <= 1e-9 && std::abs(pl.offset - offset) <= eps);
        }
        if (!dup) planes.push_back({normal, offset});
      }
    }
  }
  if (planes.size() < 4) throw GeometryError("polytope: vertices are flat (zero volume)");

  HullResult out;
  std::vector<int> index_of(n, -1);
  for (const Plane& pl : planes) {
    std::vector<std::size_t> on;
    for (std::size_t i = 0; i < n; ++i) {
      if (std::abs(pl.normal.dot(pts[i]) + pl.offset) <= eps) on.push_back(i);
    }
    // Order the face's points counter-clockwise about the outward normal,
    // keeping only the corners of the face (2D hull by angle, then pruning).
    Vec3 c = Vec3::Zero();
    for (std::size_t i : on) c += pts[i];
    c /= static_cast<double>(on.size());
    const Vec3 u = (pts[on[0]] - c).normalized();
    const Vec3 w = pl.normal.cross(u);
    auto angle = [&](std::size_t i) {
      const Vec3 d = pts[i] - c;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(on.begin(), on.end(), [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
    bool pruned = true;
    while (pruned && on.size() > 3) {
      pruned = false;
      for (std::size_t i = 0; i < on.size(); ++i) {
        const Vec3& a = pts[on[(i + on.size() - 1) % on.size()]];
        const Vec3& b = pts[on[i]];
        const Vec3& d = pts[on[(i + 1) % on.size()]];
        if ((b - a).cross(d - b).dot(pl.normal) <= eps * scale) {
          on.erase(on.begin() + static_cast<long>(i));
          pruned = true;
          break;
        }
      }
    }
    Face face;
    face.normal = VecX(3);
    face.normal << pl.normal[0], pl.normal[1], pl.normal[2];
    face.offset = pl.offset;
    for (std::size_t i : on) {
      if (index_of[i] < 0) {
        index_of[i] = static_cast<int>(out.vertices.size());
        VecX v(3);
        v << pts[i][0], pts[i][1], pts[i][2];
        out.vertices.push_back(v);
      }
      face.loop.push_back(index_of[i]);
    }
    out.faces.push_back(face);
  }
  return out;
}

}  // namespace stplan::planner::internal
