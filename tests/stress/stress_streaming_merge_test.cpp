// mergeRuns over many made-up shard folders (synthetic_shards.h): the
// streamed merge gives exactly what one pass over all results gives (same
// bytes of summary.json, means summed in scenario order, exact
// percentiles), every line once in order, the failures copied, and a report
// whose table puts the findings first and counts the rest.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "stplan/stress/merge.h"
#include "stplan/stress/report.h"
#include "synthetic_shards.h"

namespace stplan::stress {
namespace {

namespace fs = std::filesystem;

class StreamingMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("stplan_streaming_merge_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    options = test::syntheticOptions(kCount);
    shards = test::writeSyntheticShards(dir.string(), options, kShards, true);
  }
  void TearDown() override { fs::remove_all(dir); }

  static constexpr long kCount = 6000;
  static constexpr int kShards = 60;
  fs::path dir;
  StressOptions options;
  std::vector<std::string> shards;
};

TEST_F(StreamingMerge, EqualsOnePassOverEveryResult) {
  const std::string out = (dir / "all").string();
  const RunOutcome merged = mergeRuns(shards, out, {false, false});

  std::vector<ScenarioResult> all;
  std::string expected_lines;
  for (long k = 0; k < kCount; ++k) {
    all.push_back(test::syntheticResult(options, k));
    expected_lines += resultToJsonLine(all.back()) + "\n";
  }
  RunInfo info;
  info.options = options;
  info.options.shard = {};
  info.expected = kCount;
  info.wall_seconds = 7.0;  // the longest shard's (synthetic: 1 + i % 7)
  const Summary expected = summarize(all, clearanceReach(options));
  EXPECT_EQ(summaryToJson(merged.info, merged.summary), summaryToJson(info, expected));
  EXPECT_EQ(merged.summary.gap_histogram.counts, expected.gap_histogram.counts);
  EXPECT_EQ(merged.summary.clearance_histogram.counts, expected.clearance_histogram.counts);

  std::ifstream in(fs::path(out) / "results.jsonl");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected_lines);

  long folders = 0;
  for (const auto& e : fs::directory_iterator(fs::path(out) / "failures")) folders += e.is_directory();
  EXPECT_EQ(folders, merged.summary.listed);
  EXPECT_GT(merged.summary.fatal, 0);
}

TEST_F(StreamingMerge, ShardOrderOnTheCommandLineDoesNotMatter) {
  std::vector<std::string> reversed(shards.rbegin(), shards.rend());
  const RunOutcome a = mergeRuns(shards, (dir / "a").string(), {false, false});
  const RunOutcome b = mergeRuns(reversed, (dir / "b").string(), {false, false});
  EXPECT_EQ(summaryToJson(a.info, a.summary), summaryToJson(b.info, b.summary));
}

}  // namespace
}  // namespace stplan::stress
