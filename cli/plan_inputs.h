// The SCENARIO PLAN pair of check and validate.
#pragma once

#include <ostream>
#include <string>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::cli {

/// Reads the plan at `plan_path` for `scenario` (read from
/// `scenario_path`). Refuses "-" for both (one stdin). When the plan names
/// another scenario than this one, says so on `notes` first: the problems
/// that follow are then most likely those of a mix-up.
planner::Plan readPlanFor(const planner::Scenario& scenario, const std::string& scenario_path,
                          const std::string& plan_path, std::ostream& notes);

/// The stream for the one-line summary: stderr when the report goes to
/// stdout (-o -), so that stdout stays a JSON file; stdout otherwise.
std::ostream& summaryStream(const std::string& output);

}  // namespace stplan::cli
