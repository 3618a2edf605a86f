// End-to-end runs of the stplan executable.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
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

/// Runs stplan with stdout and stderr into separate files (and `input`, when
/// not empty, as stdin); returns the exit status.
struct Split {
  int status = -1;
  std::string out, err;
};
Split runSplit(const std::string& args, const std::filesystem::path& dir, const std::string& input = "") {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::string cmd = std::string(STPLAN_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  if (!input.empty()) cmd += " < " + input;
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, io::readFile(out.string()), io::readFile(err.string())};
}

TEST(Cli, PlanWithoutOutputPrintsThePlan) {
  const auto dir = tempDir("cli_plan_stdout");
  const std::string s = sourcePath("scenarios/wait.json");
  for (const std::string& o : {std::string(""), std::string(" -o -")}) {
    const Split r = runSplit("plan " + s + o, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    // stdout is the plan file, the summary is on stderr.
    EXPECT_EQ(io::parsePlan(r.out, 2).status, planner::PlanStatus::kSolved) << r.out;
    EXPECT_NE(r.err.find("solved: arrival 11.272"), std::string::npos) << r.err;
  }
  // With a file, stdout has the summary only.
  const Split f = runSplit("plan " + s + " -o " + (dir / "p.json").string(), dir);
  EXPECT_EQ(f.out.find("stplan-plan/1"), std::string::npos) << f.out;
  EXPECT_NE(f.out.find("solved"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Cli, DashReadsStandardInput) {
  const auto dir = tempDir("cli_stdin");
  const std::string s = sourcePath("scenarios/wait.json");
  const std::string plan = (dir / "p.json").string();
  ASSERT_EQ(runSplit("plan - -o " + plan, dir, s).status, 0);
  EXPECT_EQ(runSplit("check " + s + " -", dir, plan).status, 0);
  const Split report = runSplit("check - " + plan + " -o -", dir, s);
  EXPECT_EQ(report.status, 0) << report.err;
  EXPECT_NE(report.out.find("\"stplan-validation/1\""), std::string::npos) << report.out;
  EXPECT_NE(report.err.find("valid: min clearance"), std::string::npos) << report.err;
  const Split both = runSplit("check - -", dir, s);
  EXPECT_EQ(both.status, 1);
  EXPECT_NE(both.err.find("standard input can be the scenario or the plan, not both"), std::string::npos) << both.err;
  // A pipe all the way: plan | check.
  const RunResult piped = runStplan("plan " + s + " 2>/dev/null | " + STPLAN_BINARY + " check " + s + " -");
  EXPECT_EQ(piped.status, 0) << piped.output;
  std::filesystem::remove_all(dir);
}

// Exit statuses of the README's table: 2 for "no plan" in every
// subcommand that gets one.
TEST(Cli, NoPlanIsExitTwoEverywhere) {
  const auto dir = tempDir("cli_no_plan");
  const std::string s = sourcePath("scenarios/negative/infeasible.json");
  const std::string plan = (dir / "p.json").string();
  EXPECT_EQ(runStplan("plan " + s + " -o " + plan).status, 2);
  const RunResult check = runStplan("check " + s + " " + plan);
  EXPECT_EQ(check.status, 2) << check.output;
  EXPECT_NE(check.output.find("plan status is infeasible: nothing to check"), std::string::npos) << check.output;
  EXPECT_EQ(runStplan("validate " + s + " " + plan).status, 2);
  EXPECT_EQ(runStplan("run " + s).status, 2);
  // A plan that collides outranks one that is missing: 3.
  writeText(dir / "hit.json", R"({"format": "stplan-scenario/1", "name": "hit",
    "workspace": {"min": [0, 0], "max": [10, 10]}, "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1},
    "obstacles": [{"shape": {"type": "box", "center": [5, 5], "half_extents": [1, 1]}}]})");
  writeText(dir / "through.json", R"({"format": "stplan-plan/1", "status": "solved",
    "trajectory": [[0, 0, 5], [10, 10, 5]]})");
  EXPECT_EQ(runStplan("check " + (dir / "hit.json").string() + " " + (dir / "through.json").string()).status, 3);
  EXPECT_EQ(runStplan("validate " + (dir / "hit.json").string() + " " + (dir / "through.json").string()).status, 3);
  std::filesystem::remove_all(dir);
}

// A first try from the README: every shipped scenario passes; the negative
// examples live apart.
TEST(Cli, RunOnEveryShippedScenarioPasses) {
  const RunResult r = runStplan("run " + sourcePath("scenarios") + "/*.json");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("8 of 8 scenarios passed"), std::string::npos) << r.output;
}

TEST(Cli, OptionErrorsNameTheOptionTheValueAndWhatIsAllowed) {
  const std::string s = sourcePath("scenarios/wait.json");
  const std::pair<std::string, std::string> cases[] = {
      {"plan " + s + " --vmax -1", "stplan: error: --vmax: must be a number > 0, not \"-1\" (see stplan plan --help)"},
      {"plan " + s + " --vmax abc", "stplan: error: --vmax: must be a number > 0, not \"abc\""},
      {"plan " + s + " --objective fastest",
       "--objective: must be min_time, fixed_time or min_distance, not \"fastest\""},
      {"plan " + s + " --node-limit 1.5", "--node-limit: must be an integer from 1 to"},
      {"generate --seed -1", "--seed: must be an integer from 0 to 18446744073709551615, not \"-1\""},
      {"generate --obstacles 20000", "--obstacles: must be an integer from 0 to 10000, not \"20000\""},
      {"generate --shapes circle", "--shapes: must be box, polygon, box,polygon or polygon,box, not \"circle\""},
      {"validate " + s + " x.json --dt 0", "--dt: must be a number > 0, not \"0\""},
      {"render " + s + " --fps 0 --frames x", "--fps: must be an integer from 1 to 240, not \"0\""},
      {"plna " + s, "stplan: error: unknown subcommand \"plna\" (did you mean \"plan\"?)"},
      {"plan " + s + " --final-time 20",
       "--final-time: only with objective fixed_time (give --objective fixed_time; the objective here is min_time)"},
  };
  for (const auto& [args, message] : cases) {
    const RunResult r = runStplan(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line: " << r.output;
    EXPECT_LT(r.output.size(), 200u) << r.output;
  }
  // Choices are listed once in --help.
  const RunResult help = runStplan("generate --help");
  const std::size_t first = help.output.find("box,polygon");
  ASSERT_NE(first, std::string::npos) << help.output;
  EXPECT_EQ(help.output.find("box,polygon", first + 1), std::string::npos) << help.output;
}

TEST(Cli, APlanForAnotherScenarioIsNamedFirst) {
  const auto dir = tempDir("cli_mismatch");
  const std::string plan = (dir / "wait.plan.json").string();
  ASSERT_EQ(runStplan("plan " + sourcePath("scenarios/wait.json") + " -o " + plan).status, 0);
  const RunResult r = runStplan("check " + sourcePath("scenarios/maze.json") + " " + plan);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.output.rfind("note: " + plan + " is a plan for scenario \"wait\", not for \"maze\"", 0), 0u) << r.output;
  const RunResult swapped = runStplan("check " + plan + " " + sourcePath("scenarios/wait.json"));
  EXPECT_EQ(swapped.status, 1);
  EXPECT_NE(swapped.output.find("this is a plan file (\"stplan-plan/1\"), not a scenario; the scenario comes first"),
            std::string::npos) << swapped.output;
  std::filesystem::remove_all(dir);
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

// generate's fields keep the stress runner's 0.02 m margin, above Box2D's
// 1 cm skin: their plans pass the replay as well as the exact check.
TEST(Cli, GeneratedFieldsPassBothCheckers) {
  const auto dir = tempDir("cli_generate_margin");
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string f = (dir / ("f" + std::to_string(seed) + ".json")).string();
    ASSERT_EQ(runStplan("generate --seed " + std::to_string(seed) + " -o " + f).status, 0);
    EXPECT_DOUBLE_EQ(io::readScenarioFile(f).robot.safety_margin, 0.02);
  }
  const RunResult r = runStplan("run " + (dir / "*.json").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("10 of 10 scenarios passed"), std::string::npos) << r.output;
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
