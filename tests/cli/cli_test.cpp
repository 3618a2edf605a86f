// End-to-end runs of the stplan executable.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_util.h"

namespace stplan::test {
namespace {

const char* kScenario = R"({"format": "stplan-scenario/1", "name": "cli",
  "workspace": {"min": [0, 0], "max": [10, 10]},
  "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1},
  "obstacles": [{"id": "S", "shape": {"type": "box", "center": [5, 5], "half_extents": [1, 1]}}]})";

TEST(Cli, HelpAndVersion) {
  const RunResult help = runStplan("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("check"), std::string::npos);
  EXPECT_EQ(runStplan("check --help").status, 0);
  const RunResult version = runStplan("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.output.find("stplan"), std::string::npos);
  EXPECT_EQ(runStplan("no-such-command").status, 1);
}

TEST(Cli, CheckValidAndInvalid) {
  const auto dir = tempDir("cli_check");
  writeText(dir / "s.json", kScenario);
  writeText(dir / "good.json", R"({"format": "stplan-plan/1", "status": "solved",
    "trajectory": [[0, 0, 5], [4, 4, 6], [6, 6, 6], [10, 10, 5]]})");
  writeText(dir / "bad.json", R"({"format": "stplan-plan/1", "status": "solved",
    "trajectory": [[0, 0, 5], [10, 10, 5]]})");
  const std::string s = (dir / "s.json").string();
  const RunResult good = runStplan("check " + s + " " + (dir / "good.json").string() + " -o " +
                                   (dir / "report.json").string());
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "report.json"));
  const std::string report = io::readFile((dir / "report.json").string());
  EXPECT_NE(report.find("\"stplan-validation/1\""), std::string::npos);
  EXPECT_NE(report.find("\"collision_free\": true"), std::string::npos);
  const RunResult bad = runStplan("check " + s + " " + (dir / "bad.json").string() + " -o " +
                                  (dir / "bad_report.json").string());
  EXPECT_EQ(bad.status, 3) << bad.output;
  EXPECT_NE(io::readFile((dir / "bad_report.json").string()).find("\"obstacle\": \"S\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Cli, BadInputIsOneErrorAndNoOutput) {
  const auto dir = tempDir("cli_bad");
  writeText(dir / "s.json", R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1},
    "obstacles": [{"shape": {"type": "box", "center": [5, 5], "half_extents": [1, 1]},
                   "motion": [{"duration": -1, "velocity": [0, 0]}]}]})");
  writeText(dir / "p.json", R"({"format": "stplan-plan/1", "status": "solved", "trajectory": [[0, 0, 5]]})");
  const RunResult r = runStplan("check " + (dir / "s.json").string() + " " + (dir / "p.json").string() +
                                " -o " + (dir / "r.json").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("obstacles[0].motion[0].duration: must be > 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json"));
  EXPECT_EQ(runStplan("check " + (dir / "missing.json").string() + " " + (dir / "p.json").string()).status, 1);
  std::filesystem::remove_all(dir);
}

TEST(Cli, PlanThenCheck) {
  const auto dir = tempDir("cli_plan");
  const std::string plan = (dir / "wait.plan.json").string();
  const RunResult r = runStplan("plan " + sourcePath("scenarios/wait.json") + " -o " + plan);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("solved: arrival 11.272"), std::string::npos) << r.output;
  EXPECT_EQ(runStplan("check " + sourcePath("scenarios/wait.json") + " " + plan).status, 0);
  const std::string text = io::readFile(plan);
  EXPECT_NE(text.find("\"format\": \"stplan-plan/1\""), std::string::npos);
  EXPECT_NE(text.find("\"nodes_expanded\""), std::string::npos);
  // A slower robot (--vmax) arrives later.
  const RunResult slow = runStplan("plan " + sourcePath("scenarios/maze.json") + " --vmax 0.5");
  EXPECT_NE(slow.output.find("arrival 36"), std::string::npos) << slow.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, PlanInfeasibleAndBadOptions) {
  const auto dir = tempDir("cli_plan_bad");
  const std::string out = (dir / "p.json").string();
  const RunResult r = runStplan("plan " + sourcePath("scenarios/negative/infeasible.json") + " -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(io::readFile(out).find("\"status\": \"infeasible\""), std::string::npos);
  EXPECT_EQ(runStplan("plan " + sourcePath("scenarios/wait.json") + " --vmax -1").status, 1);
  EXPECT_EQ(runStplan("plan " + sourcePath("scenarios/wait.json") + " --objective fastest").status, 1);
  const RunResult fixed = runStplan("plan " + sourcePath("scenarios/wait.json") + " --objective fixed_time");
  EXPECT_EQ(fixed.status, 1);
  EXPECT_NE(fixed.output.find("--final-time"), std::string::npos) << fixed.output;
  std::filesystem::remove_all(dir);
}

TEST(Cli, GenerateIsDeterministic) {
  const auto dir = tempDir("cli_generate");
  const std::string a = (dir / "a.json").string(), b = (dir / "b.json").string();
  EXPECT_EQ(runStplan("generate --seed 5 --obstacles 12 --pieces 3 --shapes box,polygon --speed-ratio 2 -o " + a).status, 0);
  EXPECT_EQ(runStplan("generate --seed 5 --obstacles 12 --pieces 3 --shapes box,polygon --speed-ratio 2 -o " + b).status, 0);
  EXPECT_EQ(io::readFile(a), io::readFile(b));
  const planner::Scenario sc = io::readScenarioFile(a);
  EXPECT_EQ(sc.obstacles.size(), 12u);
  EXPECT_EQ(runStplan("generate --seed 6 --obstacles 12 -o " + b).status, 0);
  EXPECT_NE(io::readFile(a), io::readFile(b));
  EXPECT_EQ(runStplan("generate --size 2 1").status, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stplan::test
