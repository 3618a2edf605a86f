// stplan check SCENARIO PLAN [-o REPORT]: the exact checker (exit 0 valid, 2 no
// plan to check, 3 invalid).
#include <iostream>
#include <memory>

#include "commands.h"
#include "plan_inputs.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"

namespace stplan::cli {

Action addCheckCommand(CLI::App& app) {
  struct Args {
    std::string scenario, plan, output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "check", "Decide exactly whether a plan is collision-free and feasible (exit 0 valid, 2 no plan, 3 invalid)");
  sub->add_option("SCENARIO", args->scenario, "stplan-scenario/1 file (- reads stdin)")->required();
  sub->add_option("PLAN", args->plan, "stplan-plan/1 file (- reads stdin)")->required();
  sub->add_option("-o,--output", args->output, "write the stplan-validation/1 report here (-: stdout)");
  return [args] {
    const planner::Scenario scenario = io::readScenarioFile(args->scenario);
    std::ostream& out = summaryStream(args->output);
    const planner::Plan plan = readPlanFor(scenario, args->scenario, args->plan, out);
    if (plan.status != planner::PlanStatus::kSolved) {
      out << "plan status is " << planner::toString(plan.status) << ": nothing to check\n";
      return kExitNoPlan;
    }
    const planner::CheckReport report = planner::checkTrajectory(scenario, plan.trajectory);
    if (!args->output.empty()) io::writeFileAtomic(args->output, io::checkReportToJson(scenario, report));
    out << (report.valid ? "valid" : "INVALID") << ": min clearance " << report.min_clearance << " m at t = "
        << report.min_clearance_t << " s\n";
    for (const std::string& p : report.problems) out << "  " << p << "\n";
    return report.valid ? kExitOk : kExitInvalid;
  };
}

}  // namespace stplan::cli
