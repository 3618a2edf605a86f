// Signed distance between a convex body and a point moving linearly.
#pragma once

#include "stplan/planner/polytope.h"

namespace stplan::planner::internal {

/// The point q(s) = q0 + s * w for s in [0, s_end] against `body`.
struct LinearSweep {
  double min_distance = 0.0;  ///< min over s of signedDistance(q(s))
  double s_min = 0.0;         ///< where it happens
  bool overlaps = false;      ///< min_distance < threshold
  double s_enter = 0.0;       ///< if overlaps: first s with distance < touch
  double s_exit = 0.0;        ///< and the last such s
};

/// The signed distance is convex in s (the signed distance of a convex set
/// is a convex function), so a golden-section search finds its minimum to
/// rounding, and bisection on either side finds where it crosses
/// `touch` (the robot radius) when the minimum is below `threshold` (the
/// radius minus the tolerance).
LinearSweep sweepLinear(const ConvexPolytope& body, const VecX& q0, const VecX& w, double s_end,
                        double threshold, double touch);

}  // namespace stplan::planner::internal
