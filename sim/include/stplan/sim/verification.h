// Both checkers on one plan: the exact continuous-time check, then (in 2D)
// the Box2D replay. The one place that runs them in turn, for `run`,
// `figure4`, the stress runner and the Python package.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "stplan/planner/checker.h"
#include "stplan/sim/replay.h"

namespace stplan::sim {

struct Verification {
  planner::CheckReport exact;
  double exact_seconds = 0.0;
  /// The replay's report: 2D plans, when the replay could run.
  std::optional<ReplayReport> replay;
  /// Why the replay could not run (e.g. more steps than max_steps at this dt).
  std::string replay_error;
  double replay_seconds = 0.0;

  /// The exact check passed and so did the replay, where one ran (a 3D plan
  /// is proved by the exact checker alone).
  bool valid() const { return exact.valid && replay_error.empty() && (!replay || replay->valid); }
  /// The first problem found, "exact: ..." or "replay: ...", or "".
  std::string firstProblem() const;
};

struct VerifyOptions {
  ReplayOptions replay;
  /// Replay a plan that the exact checker refused too (stress runs compare
  /// both verdicts); otherwise the replay runs only after a pass.
  bool replay_invalid = true;
  /// Called with the exact report before the replay starts (to write it
  /// while the replay runs).
  std::function<void(const planner::CheckReport&)> after_exact;
};

/// Checks `trajectory` exactly for `scenario` (with the planner's overrides
/// applied), then replays it in Box2D when the scenario is 2D.
Verification verifyTrajectory(const planner::Scenario& scenario, const planner::Trajectory& trajectory,
                              const VerifyOptions& options = {});

/// One line for a contact: "contact with obstacle ID at t = T s, robot at
/// (X, Y) [sensor]".
std::string describe(const ContactEvent& contact);

}  // namespace stplan::sim
