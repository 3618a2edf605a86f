#include "stplan/stress/pipeline.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"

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

std::string contactLine(const sim::ContactEvent& c) {
  std::ostringstream s;
  s << "replay: contact with obstacle " << c.id << " at t = " << c.t << " s, robot at (" << c.position[0] << ", "
    << c.position[1] << ")";
  return s.str();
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
  r.status = planner::toString(plan.status);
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
  t0 = Clock::now();
  const planner::CheckReport exact = planner::checkTrajectory(out.scenario, plan.trajectory);
  r.check_seconds = secondsSince(t0);
  r.exact = verdictOf(exact);
  if (std::isfinite(exact.min_clearance)) r.exact_min_clearance = exact.min_clearance;
  out.check_json = io::checkReportToJson(out.scenario, exact);
  if (!exact.problems.empty()) r.problem = "exact: " + exact.problems.front();

  t0 = Clock::now();
  try {
    sim::ReplayOptions ropt;
    ropt.dt = options.dt;
    const sim::ReplayReport replay = sim::replayTrajectory(out.scenario, plan.trajectory, ropt);
    r.replay = verdictOf(replay);
    r.replay_steps = replay.steps;
    if (std::isfinite(replay.min_clearance)) r.replay_min_clearance = replay.min_clearance;
    if (r.exact_min_clearance) {
      r.in_band = *r.exact_min_clearance >= replay.band.lower && *r.exact_min_clearance <= replay.band.upper;
    }
    out.replay_json = sim::replayReportToJson(out.scenario, replay);
    if (r.problem.empty()) {
      if (!replay.contacts.empty()) r.problem = contactLine(replay.contacts.front());
      else if (!replay.problems.empty()) r.problem = "replay: " + replay.problems.front();
    }
  } catch (const std::exception& e) {  // e.g. more steps than max_steps at this dt
    r.replay = Verdict::kError;
    if (r.problem.empty()) r.problem = std::string("replay: ") + e.what();
  }
  r.replay_seconds = secondsSince(t0);
  return out;
}

}  // namespace stplan::stress
