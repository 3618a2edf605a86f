// End-to-end runs of `stplan stress` and `stplan stress-merge`: the same
// output for any --jobs, shards merged equal to a single run, the failure
// folders and exit 3, a signal keeping a valid summary, bad input (exit 1).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "stress_json.h"
#include "test_util.h"

namespace stplan::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Small mixed fields, some obstacles faster than the robot: quick, yet every
// stage runs and every obstacle count differs from its neighbour.
const std::string kRun = "--count 12 --seed 500 --obstacles 3..6 --speed-ratio 2 --no-png";

class StressCli : public ::testing::Test {
 protected:
  void SetUp() override { dir = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(StressCli, SameOutputForAnyNumberOfJobs) {
  const RunResult one = runStplan("stress " + kRun + " --jobs 1 -o " + (dir / "j1").string());
  const RunResult two = runStplan("stress " + kRun + " --jobs 2 -o " + (dir / "j2").string());
  ASSERT_EQ(one.status, 0) << one.output;
  ASSERT_EQ(two.status, 0) << two.output;
  const auto a = resultLines(dir / "j1"), b = resultLines(dir / "j2");
  ASSERT_EQ(a.size(), 12u);
  ASSERT_EQ(b.size(), 12u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["index"], i) << "written in scenario order";
    EXPECT_EQ(withoutSeconds(a[i]), withoutSeconds(b[i])) << "line " << i;
  }
  EXPECT_EQ(withoutSeconds(summaryOf(dir / "j1")), withoutSeconds(summaryOf(dir / "j2")));
  // Mixed sizes cycle per seed: 3, 4, 5, 6, 3, ...
  EXPECT_EQ(a[5]["obstacles"], 4);
  EXPECT_EQ(a[5]["seed"], 505);
}

TEST_F(StressCli, SummaryCountsMatchTheLines) {
  const RunResult r = runStplan("stress " + kRun + " -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json s = summaryOf(dir);
  long solved = 0, infeasible = 0, failed = 0;
  for (const json& line : resultLines(dir)) {
    solved += line["status"] == "solved";
    infeasible += line["status"] == "infeasible";
    failed += line["status"] == "failed";
    if (line["status"] == "solved") {
      EXPECT_EQ(line["exact"], "valid") << line;
      EXPECT_EQ(line["replay"], "valid") << line;
    }
  }
  EXPECT_EQ(s["done"], 12);
  EXPECT_EQ(s["expected"], 12);
  EXPECT_EQ(s["solved"], solved);
  EXPECT_EQ(s["infeasible"], infeasible);
  EXPECT_EQ(s["failed"], failed);
  EXPECT_GT(solved, 6);
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["disagreements"], 0);
  EXPECT_EQ(s["passed"], true);
  EXPECT_EQ(s["interrupted"], false);
  EXPECT_EQ(s["by_obstacles"].size(), 4u);
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  // Not a terminal: plain progress lines, no bar redrawn with \r.
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stplan stress: 12/12 (100.0%)"), std::string::npos) << r.output;
}

TEST_F(StressCli, ShardsMergedEqualTheSingleRun) {
  ASSERT_EQ(runStplan("stress " + kRun + " -o " + (dir / "all").string()).status, 0);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const fs::path d = dir / ("s" + std::to_string(i));
    const RunResult r = runStplan("stress " + kRun + " --shard " + std::to_string(i) + "/3 -o " + d.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(resultLines(d).size(), 4u);
    shards += " " + d.string();
  }
  // Shard order on the command line does not matter.
  const RunResult m = runStplan("stress-merge" + shards.substr(0) + " -o " + (dir / "merged").string() + " --no-png");
  ASSERT_EQ(m.status, 0) << m.output;
  const auto single = resultLines(dir / "all"), merged = resultLines(dir / "merged");
  ASSERT_EQ(merged.size(), single.size());
  for (std::size_t i = 0; i < single.size(); ++i) { EXPECT_EQ(withoutSeconds(single[i]), withoutSeconds(merged[i])); }
  EXPECT_EQ(withoutSeconds(summaryOf(dir / "all")), withoutSeconds(summaryOf(dir / "merged")));
  EXPECT_EQ(summaryOf(dir / "merged")["shard"], "0/1");

  // Two of three shards: refused, naming the missing one, unless asked for.
  const std::string two = "stress-merge " + (dir / "s2").string() + " " + (dir / "s0").string() + " -o " +
                          (dir / "part").string() + " --no-png";
  const RunResult refused = runStplan(two);
  EXPECT_EQ(refused.status, 1) << refused.output;
  EXPECT_NE(refused.output.find("missing shard 1/3"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir / "part" / "summary.json"));
  const RunResult part = runStplan(two + " --allow-partial");
  ASSERT_EQ(part.status, 0) << part.output;
  EXPECT_EQ(summaryOf(dir / "part")["shard"], "0,2/3");
  EXPECT_EQ(summaryOf(dir / "part")["expected"], 8);
}

TEST_F(StressCli, GrazingPlansAreListedWithTheirFilesAndFailTheRun) {
  // Without a safety margin plans touch obstacles exactly: the exact checker
  // passes them, Box2D's 0.01 m skin reports the touch. Both outcomes must
  // show up as disagreements (inside the band), saved and exit 3.
  const RunResult r = runStplan("stress --count 12 --seed 500 --obstacles 6 --safety-margin 0 --no-png -o " +
                                dir.string());
  ASSERT_EQ(r.status, 3) << r.output;
  const json s = summaryOf(dir);
  EXPECT_GT(s["disagreements"].get<int>(), 0) << s;
  EXPECT_EQ(s["disagreements"], s["disagreements_in_band"]);
  EXPECT_EQ(s["passed"], false);
  int listed = 0;
  for (const json& line : resultLines(dir)) {
    if (line["failure"].is_null()) continue;
    ++listed;
    const fs::path f = dir / ("failures/seed-" + std::to_string(line["seed"].get<long>()));
    for (const char* file : {"scenario.json", "plan.json", "command.sh"}) {
      EXPECT_TRUE(fs::exists(f / file)) << f / file;
    }
    if (line["failure"] == "disagreement") {
      EXPECT_TRUE(fs::exists(f / "replay.json"));
      EXPECT_NE(readAll(f / "command.sh").find("stplan stress --count 1 --seed " + std::to_string(line["seed"].get<long>())),
                std::string::npos);
      // The generator command in it writes the same scenario again.
      const RunResult g = runStplan("generate --seed " + std::to_string(line["seed"].get<long>()) +
                                    " --obstacles 6 --safety-margin 0 -o " + (dir / "again.json").string());
      ASSERT_EQ(g.status, 0) << g.output;
      EXPECT_EQ(readAll(dir / "again.json"), readAll(f / "scenario.json"));
    }
  }
  EXPECT_EQ(listed, s["failures_listed"].get<int>());
  const std::string report = readAll(dir / "report.html");
  EXPECT_NE(report.find("failures/seed-"), std::string::npos);
  // "This run again" writes where this run wrote.
  EXPECT_NE(report.find(" -o " + dir.string() + "</pre>"), std::string::npos) << report;
}

TEST_F(StressCli, CommandShRerunsTheCaseNextToItselfFromAnyFolder) {
  const RunResult r = runStplan("stress --count 6 --seed 500 --obstacles 6 --safety-margin 0 --no-png -o " +
                                (dir / "run").string());
  ASSERT_EQ(r.status, 3) << r.output;
  const json line = [&] {
    for (const json& l : resultLines(dir / "run")) {
      if (l["failure"] == "disagreement") return l;
    }
    return json();
  }();
  ASSERT_FALSE(line.is_null()) << "no disagreement among 6 grazing plans";
  const fs::path folder = dir / "run" / ("failures/seed-" + std::to_string(line["seed"].get<long>()));
  // As the merge leaves it: the folder copied elsewhere, run from a third folder.
  fs::copy(folder, dir / "copied", fs::copy_options::recursive);
  fs::create_directories(dir / "elsewhere");
  const std::string bin = fs::path(STPLAN_BINARY).parent_path().string();
  const int status = std::system(("cd " + (dir / "elsewhere").string() + " && PATH=" + bin + ":$PATH sh " +
                                  (dir / "copied" / "command.sh").string() + " >/dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const auto again = resultLines(dir / "copied" / "rerun");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0]["seed"], line["seed"]);
  EXPECT_EQ(again[0]["exact"], line["exact"]);
  EXPECT_EQ(again[0]["replay"], line["replay"]);
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
}

/// Starts `stplan stress` as a child, waits for some finished lines, sends
/// `sig` and returns the exit status.
int interrupt(const fs::path& dir, int sig) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    const std::string out = dir.string();
    ::execl(STPLAN_BINARY, STPLAN_BINARY, "stress", "--count", "100000", "--obstacles", "3..8", "--jobs", "2",
            "--no-png", "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && resultLines(dir).size() < 3) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, sig);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

void expectValidPartialSummary(const fs::path& dir) {
  const auto lines = resultLines(dir);  // every line parses (json::parse throws otherwise)
  const json s = summaryOf(dir);
  EXPECT_EQ(s["interrupted"], true);
  EXPECT_EQ(s["done"], lines.size());
  EXPECT_GE(lines.size(), 3u);
  EXPECT_EQ(s["expected"], 100000);
  EXPECT_EQ(s["solved"].get<long>() + s["infeasible"].get<long>() + s["failed"].get<long>(), s["done"].get<long>());
  for (std::size_t i = 1; i < lines.size(); ++i) { EXPECT_LT(lines[i - 1]["index"], lines[i]["index"]); }
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_FALSE(fs::exists(dir / "complete.json")) << "an interrupted run is no complete shard";
}

TEST_F(StressCli, SigintKeepsFinishedLinesAndAValidSummary) {
  EXPECT_EQ(interrupt(dir, SIGINT), 130);
  expectValidPartialSummary(dir);
}

TEST_F(StressCli, SigtermKeepsFinishedLinesAndAValidSummary) {
  // Into the folder of a finished run (a requeued Slurm task): its marker goes first.
  ASSERT_EQ(runStplan("stress --count 2 --obstacles 3 --no-png -o " + dir.string()).status, 0);
  ASSERT_TRUE(fs::exists(dir / "complete.json"));
  EXPECT_EQ(interrupt(dir, SIGTERM), 143);
  expectValidPartialSummary(dir);
}

TEST_F(StressCli, BadInputIsRefusedNamingTheOption) {
  const std::string out = " -o " + (dir / "bad").string();
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--count 0", "--count"},          {"--obstacles 5..x", "--obstacles"}, {"--obstacles 9..3", "--obstacles"},
      {"--shard 3/2", "--shard"},        {"--shard 1", "--shard"},            {"--jobs -1", "--jobs"},
      {"--speed-ratio -1", "--speed-ratio"}, {"--size 2 1", "--size"},        {"--shapes circle", "--shapes"},
      {"--dt 0", "--dt"},                {"--time-limit 0", "--time-limit"},  {"--pieces 0", "--pieces"},
  };
  for (const auto& [args, option] : cases) {
    const RunResult r = runStplan("stress " + args + out);
    EXPECT_EQ(r.status, 1) << args << ": " << r.output;
    EXPECT_NE(r.output.find(option), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "bad" / "summary.json")) << args;
  }
  const RunResult missing = runStplan("stress-merge " + (dir / "nope").string() + out);
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("summary.json"), std::string::npos) << missing.output;

  // Shards of different runs do not merge.
  ASSERT_EQ(runStplan("stress --count 4 --obstacles 3 --no-png --shard 0/2 -o " + (dir / "a").string()).status, 0);
  ASSERT_EQ(runStplan("stress --count 4 --obstacles 4 --no-png --shard 1/2 -o " + (dir / "b").string()).status, 0);
  const RunResult mixed = runStplan("stress-merge " + (dir / "a").string() + " " + (dir / "b").string() + out);
  EXPECT_EQ(mixed.status, 1) << mixed.output;
  EXPECT_NE(mixed.output.find("options.obstacles"), std::string::npos) << mixed.output;
  const RunResult twice = runStplan("stress-merge " + (dir / "a").string() + " " + (dir / "a").string() + out);
  EXPECT_EQ(twice.status, 1) << twice.output;
  EXPECT_NE(twice.output.find("given twice"), std::string::npos) << twice.output;
}

}  // namespace
}  // namespace stplan::test
