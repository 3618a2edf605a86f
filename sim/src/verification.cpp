#include "stplan/sim/verification.h"

#include <chrono>
#include <stdexcept>

namespace stplan::sim {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

std::string describe(const ContactEvent& c) {
  using planner::formatNumber;
  return "contact with obstacle " + c.id + " at t = " + formatNumber(c.t) + " s, robot at (" +
         formatNumber(c.position[0]) + ", " + formatNumber(c.position[1]) + ") [" + toString(c.source) + "]";
}

std::string Verification::firstProblem() const {
  if (!exact.problems.empty()) return "exact: " + exact.problems.front();
  if (!replay_error.empty()) return "replay: " + replay_error;
  if (replay && !replay->contacts.empty()) return "replay: " + describe(replay->contacts.front());
  if (replay && !replay->problems.empty()) return "replay: " + replay->problems.front();
  return "";
}

Verification verifyTrajectory(const planner::Scenario& scenario, const planner::Trajectory& trajectory,
                              const VerifyOptions& options) {
  Verification v;
  auto t0 = Clock::now();
  v.exact = planner::checkTrajectory(scenario, trajectory);
  v.exact_seconds = secondsSince(t0);
  if (options.after_exact) options.after_exact(v.exact);
  if (scenario.dim() != 2 || (!v.exact.valid && !options.replay_invalid)) return v;
  t0 = Clock::now();
  try {
    v.replay = replayTrajectory(scenario, trajectory, options.replay);
  } catch (const std::exception& e) {
    v.replay_error = e.what();
  }
  v.replay_seconds = secondsSince(t0);
  return v;
}

}  // namespace stplan::sim
