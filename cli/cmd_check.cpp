// stplan check SCENARIO PLAN [-o REPORT]: the exact checker.
#include <iostream>
#include <memory>

#include "commands.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"

namespace stplan::cli {

Action addCheckCommand(CLI::App& app) {
  struct Args {
    std::string scenario, plan, output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "check", "Decide exactly whether a plan is collision-free and feasible (exit 0 valid, 3 invalid)");
  sub->add_option("SCENARIO", args->scenario, "stplan-scenario/1 file")->required();
  sub->add_option("PLAN", args->plan, "stplan-plan/1 file")->required();
  sub->add_option("-o,--output", args->output, "write the stplan-validation/1 report here");
  return [args] {
    const planner::Scenario scenario = io::readScenarioFile(args->scenario);
    const planner::Plan plan = io::readPlanFile(args->plan, scenario.dim());
    if (plan.status != planner::PlanStatus::kSolved) {
      std::cout << "plan status is " << planner::toString(plan.status) << ": nothing to check\n";
      return kExitInvalid;
    }
    const planner::CheckReport report = planner::checkTrajectory(scenario, plan.trajectory);
    if (!args->output.empty()) io::writeFileAtomic(args->output, io::checkReportToJson(scenario, report));
    std::cout << (report.valid ? "valid" : "INVALID") << ": min clearance "
              << report.min_clearance << " m at t = " << report.min_clearance_t << " s\n";
    for (const std::string& p : report.problems) std::cout << "  " << p << "\n";
    return report.valid ? kExitOk : kExitInvalid;
  };
}

}  // namespace stplan::cli
