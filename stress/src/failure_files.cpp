#include "failure_files.h"

#include <filesystem>
#include <sstream>

#include "stplan/io/io.h"

namespace stplan::stress::internal {

namespace {

// Anything that reaches a shell comment must stay on its line.
std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

}  // namespace

std::string commandScript(const StressOptions& options, const ScenarioResult& r) {
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# Scenario " << r.index << " of a stress run: seed " << r.seed << ", " << r.obstacles << " obstacles.\n"
    << "# Listed as: " << toString(r.failure()) << " (plan " << planner::toString(r.status) << ", exact " << toString(r.exact)
    << ", replay " << toString(r.replay) << ")\n";
  if (!r.problem.empty()) s << "# " << oneLine(r.problem) << "\n";
  if (!r.reason.empty()) s << "# planner: " << oneLine(r.reason) << "\n";
  // Run from anywhere, and still right once stress-merge has copied the
  // folder: the case is rerun into rerun/ next to this script.
  s << "#\n"
    << "# The whole pipeline again (generate, plan, exact check, Box2D replay), into rerun/ here:\n"
    << "cd \"$(dirname \"$0\")\" || exit 1\n"
    << reproduceStressCommand(options, r.index, "rerun") << "\n"
    << "#\n"
    << "# Or step by step in this folder (the generator writes this scenario.json again):\n"
    << "#   " << generateCommand(options, r.index, "scenario.json") << "\n"
    << "#   stplan plan scenario.json -o plan.json\n"
    << "#   stplan check scenario.json plan.json\n"
    << "#   stplan validate scenario.json plan.json --dt " << formatNumber(options.dt) << "\n";
  return s.str();
}

void writeFailureFiles(const std::string& out_dir, const StressOptions& options, const ScenarioOutcome& o) {
  const std::filesystem::path dir = std::filesystem::path(out_dir) / failureFolder(o.result);
  io::writeFileAtomic((dir / "scenario.json").string(), io::scenarioToJson(o.scenario));
  io::writeFileAtomic((dir / "plan.json").string(), io::planToJson(o.plan));
  if (!o.check_json.empty()) io::writeFileAtomic((dir / "check.json").string(), o.check_json);
  if (!o.replay_json.empty()) io::writeFileAtomic((dir / "replay.json").string(), o.replay_json);
  const std::string script = (dir / "command.sh").string();
  io::writeFileAtomic(script, commandScript(options, o.result));
  std::filesystem::permissions(script, std::filesystem::perms::owner_exec | std::filesystem::perms::group_exec,
                               std::filesystem::perm_options::add);
}

}  // namespace stplan::stress::internal
