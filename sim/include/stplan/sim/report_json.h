// The replay's report as stplan-validation/1 (docs/formats.md), with
// "method": "box2d" and the replay's own fields added.
#pragma once

#include <string>

#include "stplan/planner/scenario.h"
#include "stplan/sim/replay.h"

namespace stplan::sim {

std::string replayReportToJson(const planner::Scenario& scenario, const ReplayReport& report);

}  // namespace stplan::sim
