// One scenario through the whole pipeline: generate the field, plan,
// check the plan exactly (planner::checkTrajectory), replay it in Box2D
// (sim::replayTrajectory) and compare the two verdicts.
#pragma once

#include <functional>
#include <string>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"
#include "stplan/stress/options.h"
#include "stplan/stress/result.h"

namespace stplan::stress {

struct ScenarioOutcome {
  ScenarioResult result;
  planner::Scenario scenario;
  planner::Plan plan;
  std::string check_json;   ///< stplan-validation/1 of the exact checker (empty: not run)
  std::string replay_json;  ///< stplan-validation/1 of the replay (empty: not run)
  /// `stop` ended the planning early: the outcome is not a finding and is
  /// neither written nor counted.
  bool interrupted = false;
};

/// Runs scenario `index` of `options`. `stop`, when set, is polled by the
/// planner; once it returns true the search ends and the outcome is
/// marked interrupted. Never throws for what a scenario does (a replay that
/// cannot run is Verdict::kError).
ScenarioOutcome runScenario(const StressOptions& options, long index, const std::function<bool()>& stop = {});

}  // namespace stplan::stress
