// Helpers shared by the geometry sources; not part of the public API.
#pragma once

#include <limits>
#include <vector>

#include "stplan/planner/polytope.h"

namespace stplan::planner::internal {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

double pointSegmentDistance(const VecX& q, const VecX& a, const VecX& b);
/// Distance from q to a planar face of a 3D polytope; `s` is q's (positive)
/// height above the face plane.
double pointFaceDistance(const VecX& q, const Face& face, const std::vector<VecX>& vertices,
                         double s);

struct HullResult {
  std::vector<VecX> vertices;
  std::vector<Face> faces;
};
/// Convex hull of 3D points (throws GeometryError when flat or too few).
HullResult convexHull3d(const std::vector<VecX>& points);

}  // namespace stplan::planner::internal

namespace stplan::planner {
using internal::kInfinity;
}
