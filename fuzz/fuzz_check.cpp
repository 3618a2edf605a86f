// Fuzzes the whole `stplan check` path on a (scenario, plan) pair, split at
// kPairSeparator: both readers, the exact checker and the report writer.
// Invariant checked: a report is valid exactly when it lists no problem
// (the CLI prints the problems as the reason for exit status 3).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find(stplan::fuzz::kPairSeparator);
  if (cut == std::string::npos) return 0;
  const std::string sep = stplan::fuzz::kPairSeparator;
  try {
    const stplan::planner::Scenario sc = stplan::io::parseScenario(input.substr(0, cut));
    const stplan::planner::Plan plan = stplan::io::parsePlan(input.substr(cut + sep.size()), sc.dim());
    if (plan.status != stplan::planner::PlanStatus::kSolved) return 0;  // as `stplan check`
    const stplan::planner::CheckReport report = stplan::planner::checkTrajectory(sc, plan.trajectory);
    if (report.valid != report.problems.empty()) {
      stplan::fuzz::fail("valid == no problems", report.valid ? "valid with problems: " + report.problems[0]
                                                              : "invalid without a problem");
    }
    if (report.valid && !report.contacts.empty()) stplan::fuzz::fail("valid => no contacts", "");
    const std::string json = stplan::io::checkReportToJson(sc, report);
    if (json.empty()) stplan::fuzz::fail("report is written", "");
  } catch (const stplan::io::InputError&) {
    return 0;
  }
  return 0;
}
