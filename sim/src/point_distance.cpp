#include "point_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stplan::sim::internal {

PointDistance::PointDistance(const ObstacleShape& shape) : shape_(&shape) {
  // The outline may have more than b2_maxPolygonVertices vertices: a
  // distance proxy takes any vertex cloud (GJK only asks for support points).
  proxy_.Set(shape.outline.data(), static_cast<int32>(shape.outline.size()), 0.0f);
  cache_.count = 0;
}

double PointDistance::operator()(double qx, double qy) {
  ++queries_;
  const b2Vec2 q(static_cast<float>(qx), static_cast<float>(qy));
  b2DistanceProxy point;
  point.Set(&q, 1, 0.0f);
  b2DistanceInput in;
  in.proxyA = proxy_;
  in.proxyB = point;
  in.transformA.SetIdentity();
  in.transformB.SetIdentity();
  in.useRadii = false;
  b2DistanceOutput out;
  b2Distance(&out, &cache_, &in);
  if (out.distance > 1e-6f) return out.distance;
  // Inside or on the boundary: the largest signed distance to an edge line.
  const std::vector<b2Vec2>& v = shape_->outline;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const b2Vec2& a = v[i];
    const b2Vec2& b = v[(i + 1) % v.size()];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double len = std::hypot(ex, ey);
    best = std::max(best, (ey * (qx - a.x) - ex * (qy - a.y)) / len);
  }
  return std::min(best, static_cast<double>(out.distance));
}

}  // namespace stplan::sim::internal
