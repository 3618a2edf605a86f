// Why the replay may report a contact that the exact checker does not:
// Box2D's polygons carry a 1 cm skin. One line for the user saying so.
#pragma once

#include <string>

#include "stplan/planner/checker.h"
#include "stplan/sim/replay.h"

namespace stplan::sim {

/// When `replay` has a contact but `exact` (checkTrajectory of the same
/// plan) finds no collision, a line saying that the contact lies within the
/// skin and which safety_margin avoids it; "" otherwise.
std::string skinNote(const ReplayReport& replay, const planner::CheckReport& exact);

}  // namespace stplan::sim
