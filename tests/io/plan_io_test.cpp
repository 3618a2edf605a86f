#include <gtest/gtest.h>

#include <filesystem>

#include "stplan/io/io.h"
#include "test_util.h"

namespace stplan::io {
namespace {

TEST(PlanIo, RoundTrip) {
  planner::Plan plan;
  plan.scenario = "figure4";
  plan.status = planner::PlanStatus::kSolved;
  plan.trajectory = test::traj({{0, 5, 0}, {1.25, 3.4, 1.1}, {4, 0, 2}});
  plan.stats["plan_seconds"] = 0.002;
  const std::string text = planToJson(plan);
  const planner::Plan back = parsePlan(text, 2);
  EXPECT_EQ(back.status, planner::PlanStatus::kSolved);
  ASSERT_EQ(back.trajectory.size(), 3u);
  EXPECT_DOUBLE_EQ(back.trajectory[1].t, 1.25);
  EXPECT_DOUBLE_EQ(back.trajectory[1].x[1], 1.1);
  EXPECT_DOUBLE_EQ(back.arrivalTime(), 4.0);
  EXPECT_EQ(planToJson(back), text);
}

// The writer keeps rows of numbers on one line by editing the text; names
// and keys that look like such rows must come out as they went in (a
// fuzz_plan finding: "l[0 0, ,0]ower_bound" was written "l[00, , 0]ower_bound").
TEST(PlanIo, StringsThatLookLikeRowsAreWrittenAsTheyAre) {
  planner::Plan plan;
  plan.scenario = "field [1, 2] \"quoted [3 ,4]\"";
  plan.status = planner::PlanStatus::kSolved;
  plan.trajectory = test::traj({{0, 5, 0}, {4, 0, 2}});
  plan.stats["l[0 0, ,0]ower_bound"] = 1.0;
  const std::string text = planToJson(plan);
  const planner::Plan back = parsePlan(text, 2);
  EXPECT_EQ(back.scenario, plan.scenario);
  EXPECT_EQ(back.stats.count("l[0 0, ,0]ower_bound"), 1u);
  EXPECT_EQ(planToJson(back), text);
  EXPECT_NE(text.find("[0.0, 5.0, 0.0]"), std::string::npos) << text;  // rows still on one line
}

TEST(PlanIo, RowsMustMatchTheDimension) {
  try {
    parsePlan(R"({"format": "stplan-plan/1", "status": "solved", "trajectory": [[0, 1, 2], [1, 2]]})", 2);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "trajectory[1]: must be [t, x_1, ..., x_2] (3 numbers)");
  }
}

TEST(Files, AtomicWriteLeavesNoTemporaryFile) {
  const auto dir = test::tempDir("atomic");
  const std::string path = (dir / "sub" / "x.json").string();
  writeFileAtomic(path, "{}\n");
  EXPECT_EQ(readFile(path), "{}\n");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir / "sub")) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stplan::io

namespace stplan::io {
namespace {

std::string planError(const std::string& text) {
  try {
    parsePlan(text, 2);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(PlanIo, ScenarioOrReportWhereThePlanBelongs) {
  EXPECT_EQ(planError(R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [1, 1]}})"),
            "format: this is a scenario file (\"stplan-scenario/1\"), not a plan; the scenario comes first, then "
            "the plan (stplan check SCENARIO PLAN)");
  EXPECT_NE(planError(R"({"format": "stplan-validation/1"})").find("this is a validation report"), std::string::npos);
}

TEST(PlanIo, DuplicateKeys) {
  EXPECT_EQ(planError(R"({"format": "stplan-plan/1", "status": "solved", "status": "failed", "trajectory": []})"),
            "status: duplicate key (named twice in one object)");
  EXPECT_EQ(planError(R"({"format": "stplan-plan/1", "status": "failed", "trajectory": [],
                          "stats": {"x": [1, {"a": 1, "a": 2}]}})"),
            "stats.x[1].a: duplicate key (named twice in one object)");
}

}  // namespace
}  // namespace stplan::io
