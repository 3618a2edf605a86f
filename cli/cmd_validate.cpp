// stplan validate SCENARIO PLAN [--dt S] [-o REPORT] [--junit FILE]: the
// Box2D replay of a plan (exit 0 collision-free, 2 no plan to replay, 3
// collision or invalid).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "option_checks.h"
#include "plan_inputs.h"
#include "stplan/planner/checker.h"
#include "stplan/io/io.h"
#include "stplan/sim/junit.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"
#include "stplan/sim/skin_note.h"
#include "stplan/sim/verification.h"

namespace stplan::cli {

namespace {

std::string firstFailure(const sim::ReplayReport& r) {
  if (!r.contacts.empty()) return sim::describe(r.contacts.front());
  return r.problems.empty() ? std::string("invalid") : r.problems.front();
}

std::string allProblems(const sim::ReplayReport& r) {
  std::string text;
  for (const std::string& p : r.problems) text += p + "\n";
  return text;
}

}  // namespace

Action addValidateCommand(CLI::App& app) {
  struct Args {
    std::string scenario, plan, output, junit;
    double dt = 1e-3;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Replay a plan in a Box2D world and report every contact (exit 0 collision-free, 2 no plan, 3 collision or invalid)");
  sub->add_option("SCENARIO", args->scenario, "stplan-scenario/1 file (2D; - reads stdin)")->required();
  sub->add_option("PLAN", args->plan, "stplan-plan/1 file (- reads stdin)")->required();
  sub->add_option("--dt", args->dt, "largest replay step, s")->capture_default_str()->check(positiveNumber());
  sub->add_option("-o,--output", args->output, "write the stplan-validation/1 report here (-: stdout)");
  sub->add_option("--junit", args->junit, "write a JUnit XML test report here (for CI; -: stdout)");
  return [args] {
    const planner::Scenario scenario = io::readScenarioFile(args->scenario);
    std::ostream& out = args->output == "-" || args->junit == "-" ? std::cerr : std::cout;
    const planner::Plan plan = readPlanFor(scenario, args->scenario, args->plan, out);
    if (scenario.dim() != 2) {
      throw io::InputError(args->scenario + ": workspace.min: the Box2D replay needs a 2D scenario, this one is " +
                           std::to_string(scenario.dim()) + "D");
    }
    try {
      sim::requireReplayable(scenario, plan.trajectory);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(args->scenario + ": " + e.what());
    }
    sim::JUnitCase test_case;
    test_case.name = scenario.name.empty() ? std::filesystem::path(args->scenario).stem().string() : scenario.name;
    test_case.classname = "stplan.validate";
    if (plan.status != planner::PlanStatus::kSolved) {
      out << "plan status is " << planner::toString(plan.status) << ": nothing to replay\n";
      if (!args->junit.empty()) {
        test_case.failed = true;
        test_case.failure_type = "no_plan";
        test_case.failure_message = std::string("plan status is ") + planner::toString(plan.status);
        test_case.details = plan.reason;
        io::writeFileAtomic(args->junit, sim::junitXml("stplan validate", {test_case}));
      }
      return kExitNoPlan;
    }
    sim::ReplayOptions options;
    options.dt = args->dt;
    const auto t0 = std::chrono::steady_clock::now();
    const sim::ReplayReport report = sim::replayTrajectory(scenario, plan.trajectory, options);
    test_case.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (!args->output.empty()) io::writeFileAtomic(args->output, sim::replayReportToJson(scenario, report));
    if (!args->junit.empty()) {
      test_case.failed = !report.valid;
      if (test_case.failed) {
        test_case.failure_type = report.collision_free ? "invalid" : "collision";
        test_case.failure_message = firstFailure(report);
        test_case.details = allProblems(report);
      }
      io::writeFileAtomic(args->junit, sim::junitXml("stplan validate", {test_case}));
    }
    out << (report.valid ? "collision-free" : report.collision_free ? "INVALID" : "COLLISION")
        << ": min clearance " << report.min_clearance << " m at t = " << report.min_clearance_t << " s, "
        << report.contacts.size() << " contacts, " << report.steps << " steps to t = " << report.t_end
        << " s (Box2D, skin " << sim::kPolygonSkin << " m)\n";
    if (!report.contacts.empty()) {
      const std::string note = sim::skinNote(report, planner::checkTrajectory(scenario, plan.trajectory));
      if (!note.empty()) out << "  " << note << "\n";
    }
    for (const std::string& p : report.problems) out << "  " << p << "\n";
    return report.valid ? kExitOk : kExitInvalid;
  };
}

}  // namespace stplan::cli
