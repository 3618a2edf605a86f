// stplan stress-merge on what a cluster leaves behind: folders without
// their completion marker (a task still running, killed or requeued), a
// shard twice (a rerun into a second folder), copies that differ, results
// cut short after the run, missing shards, merges of merges, and a failed
// merge that must leave the previous output as it was.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "stress_json.h"
#include "test_util.h"

namespace stplan::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string kRun = "--count 8 --seed 900 --obstacles 3..5 --no-png";

class StressMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    ASSERT_EQ(runStplan("stress " + kRun + " -o " + (dir / "all").string()).status, 0);
    for (int i = 0; i < 2; ++i) shard(i, "s" + std::to_string(i));
  }
  void TearDown() override { fs::remove_all(dir); }

  void shard(int i, const std::string& name) {
    const RunResult r = runStplan("stress " + kRun + " --shard " + std::to_string(i) + "/2 -o " + (dir / name).string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  RunResult merge(const std::string& inputs, const std::string& out, const std::string& extra = "") {
    std::string args;
    std::stringstream names(inputs);
    for (std::string n; names >> n;) args += " " + (dir / n).string();
    return runStplan("stress-merge" + args + " -o " + (dir / out).string() + " --no-png " + extra);
  }
  void expectEqualsSingleRun(const std::string& out) {
    EXPECT_EQ(withoutSeconds(summaryOf(dir / "all")), withoutSeconds(summaryOf(dir / out)));
    EXPECT_TRUE(fs::exists(dir / out / "complete.json"));
  }
  fs::path dir;
};

TEST_F(StressMerge, ACompleteShardHasItsMarker) {
  const json marker = json::parse(readAll(dir / "s1" / "complete.json"));
  EXPECT_EQ(marker["shard"], "1/2");
  EXPECT_EQ(marker["results"], 4);
  EXPECT_EQ(marker["results_bytes"], fs::file_size(dir / "s1" / "results.jsonl"));
}

TEST_F(StressMerge, AFolderWithoutItsMarkerIsLeftOutWithAWarning) {
  fs::remove(dir / "s1" / "complete.json");
  const RunResult r = merge("s0 s1", "out");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("warning: " + (dir / "s1").string() + ": incomplete"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing shard 1/2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));

  const RunResult partial = merge("s0 s1", "out", "--allow-partial");
  ASSERT_EQ(partial.status, 0) << partial.output;
  EXPECT_EQ(summaryOf(dir / "out")["shard"], "0/2");
  EXPECT_EQ(summaryOf(dir / "out")["done"], 4);

  fs::create_directories(dir / "empty");
  const RunResult none = merge("empty", "out2");
  EXPECT_EQ(none.status, 1) << none.output;
  EXPECT_NE(none.output.find("not the output folder of stplan stress"), std::string::npos) << none.output;
}

TEST_F(StressMerge, ARepeatedShardWithTheSameResultsIsMergedOnce) {
  shard(1, "s1-again");  // a second run: other _seconds, same results
  const RunResult r = merge("s0 s1 s1-again", "out");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("merged once"), std::string::npos) << r.output;
  expectEqualsSingleRun("out");
  std::ifstream lines(dir / "out" / "results.jsonl");
  long n = 0;
  for (std::string l; std::getline(lines, l);) { EXPECT_EQ(json::parse(l)["index"], n++); }
  EXPECT_EQ(n, 8);
}

TEST_F(StressMerge, CopiesOfAShardThatDifferAreRefused) {
  fs::copy(dir / "s1", dir / "s1-other", fs::copy_options::recursive);
  // One digit of one result changed, the size kept (the marker still fits).
  std::string text = readAll(dir / "s1-other" / "results.jsonl");
  const std::size_t at = text.find("\"nodes_expanded\":") + 17;
  text[at] = text[at] == '9' ? '8' : static_cast<char>(text[at] + 1);
  writeText(dir / "s1-other" / "results.jsonl", text);
  const RunResult r = merge("s0 s1 s1-other", "out");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("with other results"), std::string::npos) << r.output;
}

TEST_F(StressMerge, ResultsChangedAfterTheMarkerAreRefused) {
  std::string text = readAll(dir / "s0" / "results.jsonl");
  text.erase(text.rfind('\n', text.size() - 2) + 1);  // the last line gone
  writeText(dir / "s0" / "results.jsonl", text);
  const RunResult r = merge("s0 s1", "out");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("cut short"), std::string::npos) << r.output;
}

TEST_F(StressMerge, MergesOfPartsMergeAgain) {
  ASSERT_EQ(merge("s0", "m0", "--allow-partial").status, 0);
  ASSERT_EQ(merge("s1", "m1", "--allow-partial").status, 0);
  const RunResult r = merge("m1 m0", "out");
  ASSERT_EQ(r.status, 0) << r.output;
  expectEqualsSingleRun("out");
  EXPECT_EQ(summaryOf(dir / "out")["shard"], "0/1");
  // The whole run and one of its shards overlap: refused.
  const RunResult overlap = merge("out s1", "out2");
  EXPECT_EQ(overlap.status, 1) << overlap.output;
  EXPECT_NE(overlap.output.find("is not a shard of /1"), std::string::npos) << overlap.output;
}

TEST_F(StressMerge, AFailedMergeLeavesThePreviousOutput) {
  ASSERT_EQ(merge("s0 s1", "out").status, 0);
  const std::string before = readAll(dir / "out" / "results.jsonl");
  // A bad last line, the size kept: found only while streaming.
  std::string text = readAll(dir / "s1" / "results.jsonl");
  text[text.rfind('{')] = '[';
  writeText(dir / "s1" / "results.jsonl", text);
  const RunResult r = merge("s0 s1", "out");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "s1" / "results.jsonl").string() + ":4"), std::string::npos) << r.output;
  EXPECT_EQ(readAll(dir / "out" / "results.jsonl"), before);
  EXPECT_TRUE(fs::exists(dir / "out" / "complete.json"));
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

}  // namespace
}  // namespace stplan::test
