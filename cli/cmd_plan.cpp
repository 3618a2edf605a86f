// stplan plan SCENARIO [-o PLAN] [--vmax V] [--time-limit S] ...: the planner.
#include <iostream>
#include <map>
#include <memory>

#include "commands.h"
#include "stplan/io/io.h"
#include "stplan/planner/planner.h"

namespace stplan::cli {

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
  sub->add_option("SCENARIO", args->scenario, "stplan-scenario/1 file")->required();
  sub->add_option("-o,--output", args->output, "write the stplan-plan/1 file here");
  sub->add_option("--vmax", args->vmax, "robot speed limit, m/s (overrides robot.vmax)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--objective", args->objective, "min_time, fixed_time or min_distance")
      ->check(CLI::IsMember({"min_time", "fixed_time", "min_distance"}));
  sub->add_option("--final-time", args->final_time, "arrival time for fixed_time, s")
      ->check(CLI::PositiveNumber);
  sub->add_option("--speed-norm", args->speed_norm, "inf (per axis) or 2 (Euclidean)")
      ->check(CLI::IsMember({"inf", "2"}));
  sub->add_option("--time-limit", args->time_limit, "planning time budget, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--node-limit", args->node_limit, "cell expansions budget")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--exact", args->exact,
                  "globally optimal min-time plan with exactly K segments (MILP, Cbc; "
                  "--time-limit applies; stats exact_proved and mip_gap)")
      ->check(CLI::PositiveNumber);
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
    const planner::Plan plan = planner::plan(scenario, options);
    if (!args->output.empty()) io::writeFileAtomic(args->output, io::planToJson(plan));
    std::cout << planner::toString(plan.status);
    if (plan.status == planner::PlanStatus::kSolved) {
      std::cout << ": arrival " << plan.arrivalTime() << " s, length " << plan.length() << " m, "
                << plan.trajectory.size() << " waypoints";
      if (args->exact > 0) {
        std::cout << (plan.stats.at("exact_proved") > 0.0 ? ", optimal (proved)" : ", not proved optimal")
                  << ", MIP gap " << plan.stats.at("mip_gap");
      }
    } else {
      std::cout << ": " << plan.reason;
    }
    std::cout << " (" << plan.stats.at("plan_seconds") * 1e3 << " ms)\n";
    return plan.status == planner::PlanStatus::kSolved ? kExitOk : kExitNoPlan;
  };
}

}  // namespace stplan::cli
