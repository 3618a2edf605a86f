// The files of a listed scenario under failures/: everything needed to look
// at it without rerunning, and the commands that rerun it.
#pragma once

#include <string>

#include "stplan/stress/options.h"
#include "stplan/stress/pipeline.h"

namespace stplan::stress::internal {

/// Writes `out_dir`/failures/seed-<seed>/: scenario.json, plan.json,
/// check.json and replay.json (when those checks ran) and command.sh.
void writeFailureFiles(const std::string& out_dir, const StressOptions& options, const ScenarioOutcome& outcome);

/// The text of command.sh for `result`.
std::string commandScript(const StressOptions& options, const ScenarioResult& result);

}  // namespace stplan::stress::internal
