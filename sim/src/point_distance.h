// Distance from the robot's centre to an obstacle, by Box2D's GJK
// (b2Distance), in the obstacle's body frame.
#pragma once

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include "obstacle_shape.h"

namespace stplan::sim::internal {

/// One obstacle's outline as a GJK proxy, with a warm-start cache.
class PointDistance {
 public:
  explicit PointDistance(const ObstacleShape& shape);

  /// Signed distance from `q` (body frame, m) to the obstacle without its
  /// skin: positive outside, minus the depth inside. GJK reports 0 for an
  /// overlap, so inside (and within 1 µm of the boundary) the depth comes
  /// from the outline's edge lines, which is exact there for a convex body.
  double operator()(double qx, double qy);

  long queries() const { return queries_; }

 private:
  const ObstacleShape* shape_;
  b2DistanceProxy proxy_;
  b2SimplexCache cache_{};
  long queries_ = 0;
};

}  // namespace stplan::sim::internal
