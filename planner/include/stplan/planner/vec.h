// Small fixed-capacity vectors for space and space-time points.
#pragma once

#include <Eigen/Core>

namespace stplan::planner {

/// Largest space-time dimension: 3 spatial coordinates plus time.
inline constexpr int kMaxDim = 4;

/// A point or direction in space (dimension 2 or 3) or space-time (3 or 4).
/// Dynamic size with a fixed capacity, so it never allocates.
using VecX = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDim, 1>;

/// The 2D point (x, y).
inline VecX vec2(double x, double y) {
  VecX v(2);
  v << x, y;
  return v;
}

}  // namespace stplan::planner
