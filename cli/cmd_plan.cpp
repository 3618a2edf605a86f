// stplan plan SCENARIO [-o PLAN] [--vmax V] [--time-limit S] ...: the planner.
// The plan goes to PLAN, or to stdout (no -o, or -o -) with the one-line
// summary on stderr so that stdout stays a plan file.
#include <iostream>
#include <map>
#include <memory>

#include "commands.h"
#include "option_checks.h"
#include "stplan/io/io.h"
#include "stplan/planner/planner.h"

namespace stplan::cli {

namespace {

const char* objectiveName(planner::ObjectiveType t) {
  switch (t) {
    case planner::ObjectiveType::kMinTime: return "min_time";
    case planner::ObjectiveType::kFixedTime: return "fixed_time";
    case planner::ObjectiveType::kMinDistance: return "min_distance";
  }
  return "min_time";
}

}  // namespace

Action addPlanCommand(CLI::App& app) {
  struct Args {
    std::string scenario, output, objective, speed_norm;
    std::optional<double> vmax, final_time;
    double time_limit = 10.0;
    long node_limit = 200000;
    int exact = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "plan", "Plan a collision-free trajectory (exit 0 solved, 2 infeasible or failed)");
  sub->add_option("SCENARIO", args->scenario, "stplan-scenario/1 file (- reads stdin)")->required();
  sub->add_option("-o,--output", args->output, "write the stplan-plan/1 file here (default, or -: stdout)");
  sub->add_option("--vmax", args->vmax, "robot speed limit, m/s (overrides robot.vmax)")->check(positiveNumber());
  sub->add_option("--objective", args->objective, "min_time, fixed_time or min_distance")
      ->check(oneOf({"min_time", "fixed_time", "min_distance"}));
  sub->add_option("--final-time", args->final_time, "arrival time for fixed_time, s")->check(positiveNumber());
  sub->add_option("--speed-norm", args->speed_norm, "inf (per axis) or 2 (Euclidean)")->check(oneOf({"inf", "2"}));
  sub->add_option("--time-limit", args->time_limit, "planning time budget, s")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--node-limit", args->node_limit, "cell expansions budget")
      ->capture_default_str()
      ->check(integerIn(1, INT64_MAX));
  sub->add_option("--exact", args->exact,
                  "globally optimal min-time plan with exactly K segments (MILP, Cbc; "
                  "--time-limit applies; stats exact_proved and mip_gap)")
      ->check(integerIn(1, INT32_MAX));
  return [args] {
    const planner::Scenario scenario = io::readScenarioFile(args->scenario);
    planner::PlannerOptions options;
    options.vmax = args->vmax;
    options.final_time = args->final_time;
    options.time_limit_s = args->time_limit;
    options.node_limit = args->node_limit;
    options.exact_segments = args->exact;
    static const std::map<std::string, planner::ObjectiveType> objectives{
        {"min_time", planner::ObjectiveType::kMinTime},
        {"fixed_time", planner::ObjectiveType::kFixedTime},
        {"min_distance", planner::ObjectiveType::kMinDistance}};
    if (!args->objective.empty()) options.objective = objectives.at(args->objective);
    if (!args->speed_norm.empty()) {
      options.speed_norm = args->speed_norm == "2" ? planner::SpeedNorm::kTwo : planner::SpeedNorm::kInf;
    }
    const planner::Scenario effective = planner::applyOverrides(scenario, options);
    if (effective.objective.type == planner::ObjectiveType::kFixedTime && !effective.objective.final_time) {
      throw io::InputError("--final-time: required by objective fixed_time");
    }
    if (args->final_time && effective.objective.type != planner::ObjectiveType::kFixedTime) {
      throw io::InputError("--final-time: only with objective fixed_time (give --objective fixed_time; the "
                           "objective here is " + std::string(objectiveName(effective.objective.type)) + ")");
    }
    const planner::Plan plan = planner::plan(scenario, options);
    const std::string output = args->output.empty() ? "-" : args->output;
    io::writeFileAtomic(output, io::planToJson(plan));
    std::ostream& summary = output == "-" ? std::cerr : std::cout;
    summary << planner::toString(plan.status);
    if (plan.status == planner::PlanStatus::kSolved) {
      summary << ": arrival " << plan.arrivalTime() << " s, length " << plan.length() << " m, "
                << plan.trajectory.size() << " waypoints";
      if (args->exact > 0) {
        summary << (plan.stats.at("exact_proved") > 0.0 ? ", optimal (proved)" : ", not proved optimal")
                  << ", MIP gap " << plan.stats.at("mip_gap");
      }
    } else {
      summary << ": " << plan.reason;
    }
    summary << " (" << plan.stats.at("plan_seconds") * 1e3 << " ms)\n";
    return plan.status == planner::PlanStatus::kSolved ? kExitOk : kExitNoPlan;
  };
}

}  // namespace stplan::cli
