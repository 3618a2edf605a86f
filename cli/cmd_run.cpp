// stplan run SCENARIO... [--junit FILE] [-o DIR]: for each scenario plan,
// check exactly and replay in Box2D; one JUnit test case per scenario (the
// CI mode). Exit 0 when every scenario passes, 3 when any plan is invalid
// or collides, else 2 when any has no plan.
// SIGINT/SIGTERM stop it between scenarios or inside a plan or replay
// (exit 130/143); the files written by then are complete.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "option_checks.h"
#include "stop_signals.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"
#include "stplan/sim/junit.h"
#include "stplan/sim/replay.h"
#include "stplan/sim/report_json.h"
#include "stplan/sim/skin_note.h"
#include "stplan/sim/verification.h"

namespace stplan::cli {

namespace {

struct Outcome {
  sim::JUnitCase test_case;
  std::string summary;  // one line for the terminal
};

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

void fail(Outcome& o, const std::string& type, const std::string& message, const std::string& details) {
  o.test_case.failed = true;
  o.test_case.failure_type = type;
  o.test_case.failure_message = message;
  o.test_case.details = details;
  o.summary = "FAIL (" + type + "): " + message;
}

/// Plans, checks and replays one scenario; writes its files into `dir`
/// (when not empty) as <stem>.plan.json, <stem>.check.json, <stem>.replay.json.
Outcome runOne(const std::string& stem, const planner::Scenario& sc, const planner::PlannerOptions& popt,
               const sim::ReplayOptions& ropt, const std::filesystem::path& dir) {
  Outcome o;
  o.test_case.name = stem;
  o.test_case.classname = "stplan.run";
  const auto t0 = std::chrono::steady_clock::now();
  const planner::Plan plan = planner::plan(sc, popt);
  auto write = [&](const std::string& suffix, const std::string& text) {
    // A plan or replay cut short by a stop is no result: not written.
    if (!dir.empty() && !stopRequested()) io::writeFileAtomic((dir / (stem + suffix)).string(), text);
  };
  write(".plan.json", io::planToJson(plan));
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  if (plan.status != planner::PlanStatus::kSolved) {
    fail(o, "no_plan", std::string("plan ") + planner::toString(plan.status) + ": " + plan.reason, plan.reason);
    o.test_case.time_s = elapsed();
    return o;
  }
  const planner::Scenario effective = planner::applyOverrides(sc, popt);
  sim::VerifyOptions vopt;
  vopt.replay = ropt;
  vopt.replay_invalid = false;
  vopt.after_exact = [&](const planner::CheckReport& exact) {
    write(".check.json", io::checkReportToJson(effective, exact));
  };
  const sim::Verification v = sim::verifyTrajectory(effective, plan.trajectory, vopt);
  const planner::CheckReport& exact = v.exact;
  if (!exact.valid) {
    fail(o, "invalid", "exact check: " + (exact.problems.empty() ? std::string("invalid") : exact.problems.front()),
         joined(exact.problems));
    o.test_case.time_s = elapsed();
    return o;
  }
  std::ostringstream ok;
  ok << "ok: arrival " << plan.arrivalTime() << " s, exact clearance " << exact.min_clearance << " m";
  if (effective.dim() != 2) {
    // Box2D is 2D: a 3D plan is proved by the exact checker alone.
    o.test_case.details = "3D scenario: checked exactly; no Box2D replay";
    o.summary = ok.str() + " (3D: no replay)";
    o.test_case.time_s = elapsed();
    return o;
  }
  if (!v.replay) {  // e.g. too many steps for --dt
    fail(o, "error", "Box2D replay: " + v.replay_error, v.replay_error);
    o.test_case.time_s = elapsed();
    return o;
  }
  const sim::ReplayReport& replay = *v.replay;
  write(".replay.json", sim::replayReportToJson(effective, replay));
  o.test_case.time_s = elapsed();
  if (!replay.valid) {
    const std::string first = replay.contacts.empty()
                                  ? (replay.problems.empty() ? std::string("invalid") : replay.problems.front())
                                  : sim::describe(replay.contacts.front());
    const std::string note = sim::skinNote(replay, exact);
    fail(o, replay.collision_free ? "invalid" : "collision",
         "Box2D replay: " + first + (note.empty() ? "" : " (" + note + ")"), joined(replay.problems));
    return o;
  }
  ok << ", replay clearance " << replay.min_clearance << " m, " << replay.steps << " steps";
  o.summary = ok.str();
  return o;
}

}  // namespace

Action addRunCommand(CLI::App& app) {
  struct Args {
    std::vector<std::string> scenarios;
    std::string junit, output;
    double dt = 1e-3;
    double time_limit = 10.0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "run", "Plan, check exactly and replay in Box2D each scenario; JUnit for CI (exit 0 all pass, 2 a scenario "
             "has no plan, 3 a plan is invalid or collides)");
  sub->add_option("SCENARIO", args->scenarios, "stplan-scenario/1 files")->required();
  sub->add_option("--junit", args->junit, "write a JUnit XML report here, one test case per scenario");
  sub->add_option("-o,--output", args->output, "write <name>.plan.json, .check.json, .replay.json into this folder");
  sub->add_option("--dt", args->dt, "largest replay step, s")->capture_default_str()->check(positiveNumber());
  sub->add_option("--time-limit", args->time_limit, "planning time budget per scenario, s")
      ->capture_default_str()
      ->check(positiveNumber());
  return [args] {
    // Read every scenario first: bad input stops the run before any output.
    std::vector<std::pair<std::string, planner::Scenario>> scenarios;
    for (const std::string& path : args->scenarios) {
      scenarios.emplace_back(std::filesystem::path(path).stem().string(), io::readScenarioFile(path));
      try {
        if (scenarios.back().second.dim() == 2) sim::requireReplayable(scenarios.back().second);
      } catch (const std::invalid_argument& e) {
        throw io::InputError(path + ": " + e.what());
      }
    }
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      for (std::size_t k = 0; k < i; ++k) {
        if (scenarios[k].first == scenarios[i].first) {
          throw io::InputError(args->scenarios[i] + ": same file name as " + args->scenarios[k] +
                               " (test cases and output files are named after it)");
        }
      }
    }
    planner::PlannerOptions popt;
    popt.time_limit_s = args->time_limit;
    sim::ReplayOptions ropt;
    ropt.dt = args->dt;
    StopSignals signals;
    popt.should_stop = stopRequested;
    ropt.should_stop = stopRequested;
    std::vector<sim::JUnitCase> cases;
    int failures = 0, no_plans = 0;
    for (const auto& [stem, sc] : scenarios) {
      if (stopRequested()) break;
      const Outcome o = runOne(stem, sc, popt, ropt, args->output);
      if (stopRequested()) break;  // its outcome is the stop's, not the scenario's
      std::cout << stem << ": " << o.summary << "\n";
      failures += o.test_case.failed ? 1 : 0;
      no_plans += o.test_case.failure_type == "no_plan" ? 1 : 0;
      cases.push_back(o.test_case);
    }
    if (stopRequested()) {
      // No JUnit report: one without the unfinished scenarios would read as a smaller, passing run.
      return reportStop("run", std::to_string(cases.size()) + " of " + std::to_string(scenarios.size()) +
                                   " scenarios finished, no JUnit report written");
    }
    if (!args->junit.empty()) io::writeFileAtomic(args->junit, sim::junitXml("stplan run", cases));
    std::cout << cases.size() - failures << " of " << cases.size() << " scenarios passed\n";
    if (failures > no_plans) return kExitInvalid;
    return failures > 0 ? kExitNoPlan : kExitOk;
  };
}

}  // namespace stplan::cli
