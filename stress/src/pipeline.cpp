#include "stplan/stress/pipeline.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"
#include "stplan/sim/verification.h"

namespace stplan::stress {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::optional<double> stat(const planner::Plan& p, const char* key) {
  const auto it = p.stats.find(key);
  if (it == p.stats.end()) return std::nullopt;
  return it->second;
}

template <typename Report>
Verdict verdictOf(const Report& r) {
  if (r.valid) return Verdict::kValid;
  return r.collision_free ? Verdict::kInvalid : Verdict::kCollision;
}

}  // namespace

ScenarioOutcome runScenario(const StressOptions& options, long index, const std::function<bool()>& stop) {
  ScenarioOutcome out;
  ScenarioResult& r = out.result;
  const fields::FieldOptions field = fieldFor(options, index);
  r.index = index;
  r.seed = field.seed;
  r.obstacles = field.obstacles;
  out.scenario = fields::generateField(field);

  planner::PlannerOptions popt;
  popt.time_limit_s = options.time_limit_s;
  popt.node_limit = options.node_limit;
  popt.should_stop = stop;
  auto t0 = Clock::now();
  out.plan = planner::plan(out.scenario, popt);
  r.plan_seconds = secondsSince(t0);
  const planner::Plan& plan = out.plan;
  r.status = plan.status;
  r.reason = plan.reason;
  r.nodes_expanded = stat(plan, "nodes_expanded").value_or(0.0);
  r.lps_solved = stat(plan, "lps_solved").value_or(0.0);
  if (plan.status == planner::PlanStatus::kFailed && stop && stop()) {
    out.interrupted = true;
    return out;
  }
  if (plan.status != planner::PlanStatus::kSolved) return out;
  r.arrival_time = plan.arrivalTime();
  r.lower_bound = stat(plan, "lower_bound");
  r.gap = stat(plan, "optimality_gap");

  // The planner already accepted its plan with the same checker; checking
  // again here is the point: a stress run trusts no stage's own claim.
  sim::VerifyOptions vopt;
  vopt.replay.dt = options.dt;
  const sim::Verification v = sim::verifyTrajectory(out.scenario, plan.trajectory, vopt);
  r.check_seconds = v.exact_seconds;
  r.exact = verdictOf(v.exact);
  if (std::isfinite(v.exact.min_clearance)) r.exact_min_clearance = v.exact.min_clearance;
  out.check_json = io::checkReportToJson(out.scenario, v.exact);
  r.problem = v.firstProblem();
  if (v.replay) {
    const sim::ReplayReport& replay = *v.replay;
    r.replay = verdictOf(replay);
    r.replay_steps = replay.steps;
    if (std::isfinite(replay.min_clearance)) r.replay_min_clearance = replay.min_clearance;
    if (r.exact_min_clearance) {
      r.in_band = *r.exact_min_clearance >= replay.band.lower && *r.exact_min_clearance <= replay.band.upper;
    }
    out.replay_json = sim::replayReportToJson(out.scenario, replay);
  } else {  // e.g. more steps than max_steps at this dt
    r.replay = Verdict::kError;
  }
  r.replay_seconds = v.replay_seconds;
  return out;
}

}  // namespace stplan::stress
