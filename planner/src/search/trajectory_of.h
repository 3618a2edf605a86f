// Space-time points (the LPs' waypoints) as a Trajectory.
#pragma once

#include <vector>

#include "stplan/planner/trajectory.h"

namespace stplan::planner::internal {

/// Points (x, t) as waypoints, without repeated points (within 1e-12 in t
/// and x: the LP's rounding may put a zero-length segment a hair back in
/// time) and without points in the middle of a straight space-time run.
Trajectory trajectoryOf(const std::vector<VecX>& points, int dim);

}  // namespace stplan::planner::internal
