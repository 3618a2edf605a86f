// The report at scale and its commands: the failure table (findings first,
// capped, the rest counted), the histograms summary.png draws from the
// summary alone, and commands that name the real output folder.
#include <gtest/gtest.h>

#include "stplan/stress/options.h"
#include "stplan/stress/report.h"
#include "stplan/stress/summary.h"
#include "synthetic_shards.h"

namespace stplan::stress {
namespace {

TEST(StressReport, FailureTableShowsFindingsFirstAndCountsTheRest) {
  FailureRows rows;
  std::vector<ScenarioResult> all;
  for (long k = 0; k < 1500; ++k) {
    ScenarioResult r;
    r.index = k;
    r.seed = 10 + static_cast<std::uint64_t>(k);
    r.status = planner::PlanStatus::kFailed;
    r.reason = "node limit";
    all.push_back(r);
  }
  for (long k = 1500; k < 1503; ++k) {
    ScenarioResult r = all.front();
    r.index = k;
    r.seed = 10 + static_cast<std::uint64_t>(k);
    r.status = planner::PlanStatus::kSolved;
    r.exact = Verdict::kValid;
    r.replay = Verdict::kCollision;
    all.push_back(r);
  }
  for (const ScenarioResult& r : all) rows.add(r);
  const std::vector<ScenarioResult> shown = rows.rows();
  ASSERT_EQ(shown.size(), kReportFailureRows);
  for (int i = 0; i < 3; ++i) { EXPECT_EQ(shown[i].index, 1500 + i) << "findings first"; }
  EXPECT_EQ(shown[3].index, 0);

  RunInfo info;
  info.options.count = 1503;
  info.expected = 1503;
  const Summary s = summarize(all);
  const std::string html = reportHtml(info, s, shown, false, "runs/all");
  EXPECT_NE(html.find("1000 of 1503 shown: the 3 that fail the run first"), std::string::npos);
  EXPECT_NE(html.find("seed-1510/command.sh"), std::string::npos);
  EXPECT_EQ(html.find("seed-1010/command.sh"), std::string::npos) << "past the cap";
  EXPECT_NE(html.find("-o runs/all</pre>"), std::string::npos);
}

TEST(StressReport, HistogramsComeWithTheSummary) {
  const StressOptions o = test::syntheticOptions(3000);
  std::vector<ScenarioResult> all;
  for (long k = 0; k < o.count; ++k) all.push_back(test::syntheticResult(o, k));
  const Summary s = summarize(all, clearanceReach(o));
  long gaps = 0, clearances = s.clearance_histogram.above;
  for (long c : s.gap_histogram.counts) gaps += c;
  for (long c : s.clearance_histogram.counts) clearances += c;
  EXPECT_EQ(s.gap_histogram.counts.size(), 20u);
  EXPECT_EQ(s.clearance_histogram.counts.size(), 24u);
  EXPECT_EQ(gaps, s.gap.count);
  EXPECT_EQ(clearances, s.exact_min_clearance.count);
  EXPECT_GT(s.clearance_histogram.above, 0) << "the tail beyond the 90th percentile is counted";
  EXPECT_GE(s.clearance_histogram.lo + 24 * s.clearance_histogram.bin_width, clearanceReach(o) - 1e-12);
}

TEST(StressReport, CommandsNameTheRealOutputFolder) {
  EXPECT_EQ(shellQuote("runs/shard-3"), "runs/shard-3");
  EXPECT_EQ(shellQuote("my runs/it's"), "'my runs/it'\\''s'");
  EXPECT_EQ(shellQuote(""), "''");
  StressOptions o;
  o.shard = {1, 4};
  const std::string cmd = runCommand(o, "/scratch/my runs/shard-1");
  EXPECT_NE(cmd.find(" --shard 1/4 -o '/scratch/my runs/shard-1'"), std::string::npos) << cmd;
  o.shard = {};
  EXPECT_EQ(runCommand(o, "x").find("--shard"), std::string::npos);
}

}  // namespace
}  // namespace stplan::stress
