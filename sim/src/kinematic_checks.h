// The replay's own checks of the trajectory's timing, speed, workspace and
// end points (independent of planner::checkTrajectory, same tolerances).
#pragma once

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"
#include "stplan/sim/replay.h"

namespace stplan::sim::internal {

inline constexpr double kSpeedTolerance = 1e-7;     ///< relative slack on vmax
inline constexpr double kEndpointTolerance = 1e-6;  ///< m, start/goal/workspace

/// Fills time_ok, speed_ok, workspace_ok, starts_at_start, reaches_goal,
/// objective_ok and their problem lines. Returns false when time runs backwards (the
/// trajectory cannot be replayed then).
bool checkKinematics(const planner::Scenario& scenario, const planner::Trajectory& trajectory,
                     ReplayReport& report);

}  // namespace stplan::sim::internal
