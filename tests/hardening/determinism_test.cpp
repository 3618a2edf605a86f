// Same input, same options: byte-identical plans and reports.
// Wall-clock figures live only under stats keys ending in "_seconds"; they
// are the one thing erased before comparing.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using fields::FieldOptions;
using fields::generateField;

bool endsWithSeconds(const std::string& key) {
  const std::string suffix = "_seconds";
  return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string planText(Plan p) {
  for (auto it = p.stats.begin(); it != p.stats.end();) it = endsWithSeconds(it->first) ? p.stats.erase(it) : ++it;
  return io::planToJson(p);
}

PlannerOptions byNodesOnly() {
  PlannerOptions o;
  o.time_limit_s = 1e6;  // a clock limit would make the outcome depend on the machine's load
  o.node_limit = 20000;
  return o;
}

void expectDeterministic(const Scenario& sc) {
  const Plan a = plan(sc, byNodesOnly()), b = plan(sc, byNodesOnly());
  EXPECT_EQ(planText(a), planText(b)) << sc.name;
  const bool seconds = std::any_of(a.stats.begin(), a.stats.end(), [](const auto& kv) { return endsWithSeconds(kv.first); });
  EXPECT_TRUE(seconds) << "the erased keys exist, so the comparison is not vacuous";
  if (a.status == PlanStatus::kSolved) {
    EXPECT_EQ(io::checkReportToJson(sc, checkTrajectory(sc, a.trajectory)),
              io::checkReportToJson(sc, checkTrajectory(sc, b.trajectory)));
  }
}

TEST(Determinism, ShippedScenarios) {
  for (const char* name : {"disc", "maze", "wait", "negative/infeasible"}) {
    expectDeterministic(io::readScenarioFile(test::sourcePath(std::string("scenarios/") + name + ".json")));
  }
}

TEST(Determinism, SeededRandomFields) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    FieldOptions f;
    f.seed = seed;
    f.obstacles = 6;
    expectDeterministic(generateField(f));
  }
}

}  // namespace
}  // namespace stplan::planner
