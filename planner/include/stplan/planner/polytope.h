// Convex polygons (2D) and convex polytopes (3D) in half-space and vertex form.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "stplan/planner/vec.h"

namespace stplan::planner {

/// Thrown by the factories when the geometry is degenerate or not convex.
class GeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// One face of a convex body: the points x with `normal . x + offset <= 0`
/// are on the inner side. `normal` has unit length.
struct Face {
  VecX normal;
  double offset = 0.0;
  /// Indices into ConvexPolytope::vertices: the two ends of an edge in 2D,
  /// the boundary loop (counter-clockwise seen from outside) in 3D.
  std::vector<int> loop;
};

/// A bounded convex body with non-empty interior. Copyable value type.
class ConvexPolytope {
 public:
  /// Axis-aligned box; every half extent must be > 0.
  static ConvexPolytope box(const VecX& center, const VecX& half_extents);
  /// Convex polygon from its vertices in either winding. Refuses fewer than 3
  /// vertices, repeated or collinear vertices, zero area and non-convexity.
  static ConvexPolytope polygon(const std::vector<VecX>& vertices);
  /// Convex hull of 3D points; refuses fewer than 4 points and flat sets.
  /// Points inside the hull are allowed and dropped.
  static ConvexPolytope hull(const std::vector<VecX>& points);

  int dim() const { return dim_; }
  const std::vector<VecX>& vertices() const { return vertices_; }
  const std::vector<Face>& faces() const { return faces_; }

  /// Signed Euclidean distance from `p` to the boundary: negative inside
  /// (minus the depth), zero on the boundary, positive outside. Exact.
  double signedDistance(const VecX& p) const;
  /// The same body moved by `shift`.
  ConvexPolytope translated(const VecX& shift) const;
  /// Smallest axis-aligned box holding the body.
  VecX lower() const;
  VecX upper() const;
  /// Centroid of the vertices and the largest vertex distance from it.
  VecX centroid() const;
  double boundingRadius() const;

 private:
  ConvexPolytope() = default;
  int dim_ = 0;
  std::vector<VecX> vertices_;
  std::vector<Face> faces_;
};

}  // namespace stplan::planner
