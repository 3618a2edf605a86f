// The swept test: between two steps the robot's centre moves linearly
// relative to an obstacle, and its distance to the convex obstacle is a
// convex function of time, so its minimum over the step is found by
// golden-section search, with a Lipschitz bound (the relative speed) to stop
// early. This finds the contacts that begin and end between two steps,
// which a Box2D sensor (no continuous collision) cannot see.
#pragma once

#include "point_distance.h"

namespace stplan::sim::internal {

struct SweepInput {
  double t_a = 0.0, t_b = 0.0;   ///< the step interval, s (t_b > t_a)
  double qa[2] = {0.0, 0.0};     ///< robot centre in the body frame at t_a, m
  double qb[2] = {0.0, 0.0};     ///< ... at t_b, m
  double d_a = 0.0, d_b = 0.0;   ///< distances at t_a and t_b (already known), m
  double threshold = 0.0;        ///< contact when the distance is below this, m
  double slack = 0.0;            ///< float noise allowance: a hit must go below threshold - slack, m
};

struct SweepResult {
  bool hit = false;
  double t_enter = 0.0;  ///< s, where the distance first falls to the threshold
  double t_exit = 0.0;   ///< s, where it is back (t_b if not within the step)
  double min_distance = 0.0;  ///< smallest distance seen, m
  double t_min = 0.0;         ///< s, where it was seen
};

SweepResult sweepInterval(PointDistance& distance, const SweepInput& in);

}  // namespace stplan::sim::internal
