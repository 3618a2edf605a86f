// The stress library without processes: option parsing, the failure
// classification of a result, summary counts and percentiles, the
// results.jsonl line round trip, shard selection and the progress line.
#include <gtest/gtest.h>

#include "stplan/io/io.h"
#include "stplan/stress/merge.h"
#include "stplan/stress/options.h"
#include "stplan/stress/progress.h"
#include "stplan/stress/result.h"
#include "stplan/stress/summary.h"

namespace stplan::stress {
namespace {

ScenarioResult solved(long index, int obstacles, Verdict exact, Verdict replay, double clearance, double plan_s) {
  ScenarioResult r;
  r.index = index;
  r.seed = 100 + static_cast<std::uint64_t>(index);
  r.obstacles = obstacles;
  r.status = planner::PlanStatus::kSolved;
  r.arrival_time = 10.0;
  r.lower_bound = 9.0;
  r.gap = 0.1;
  r.exact = exact;
  r.replay = replay;
  r.exact_min_clearance = clearance;
  r.replay_min_clearance = clearance;
  r.plan_seconds = plan_s;
  return r;
}

ScenarioResult unsolved(long index, int obstacles, planner::PlanStatus status) {
  ScenarioResult r;
  r.index = index;
  r.seed = 100 + static_cast<std::uint64_t>(index);
  r.obstacles = obstacles;
  r.status = status;
  r.reason = "limit";
  r.plan_seconds = 0.5;
  return r;
}

TEST(StressOptions, ObstacleListsAndRanges) {
  EXPECT_EQ(parseObstacleList("20"), (std::vector<int>{20}));
  EXPECT_EQ(parseObstacleList("5,10,20"), (std::vector<int>{5, 10, 20}));
  EXPECT_EQ(parseObstacleList("3..6"), (std::vector<int>{3, 4, 5, 6}));
  EXPECT_EQ(parseObstacleList("3-5, 10"), (std::vector<int>{3, 4, 5, 10}));
  EXPECT_EQ(obstacleListLabel({3, 4, 5, 6, 10, 12, 13}), "3..6,10,12,13");
  for (const char* bad : {"", "x", "5..", "6..3", "-1", "3,,4", "1..20000", "2.5"}) {
    EXPECT_THROW(parseObstacleList(bad), io::InputError) << bad;
  }
  try {
    parseObstacleList("6..3");
    FAIL();
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--obstacles"), std::string::npos) << e.what();
  }
}

TEST(StressOptions, ShardsTakeEveryNthScenarioAndCoverTheRun) {
  EXPECT_EQ(parseShard("1/4"), (Shard{1, 4}));
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x"}) {
    EXPECT_THROW(parseShard(bad), io::InputError) << bad;
  }
  StressOptions o;
  o.count = 10;
  o.shard = {1, 4};
  EXPECT_EQ(shardIndices(o), (std::vector<long>{1, 5, 9}));
  std::vector<int> seen(10, 0);
  for (int i = 0; i < 4; ++i) {
    o.shard = {i, 4};
    for (long k : shardIndices(o)) ++seen[k];
  }
  EXPECT_EQ(seen, std::vector<int>(10, 1));
  EXPECT_EQ(parseShardSet("0,2/4", "x").first, (std::vector<int>{0, 2}));
  EXPECT_THROW(parseShardSet("2,2/4", "x"), io::InputError);
}

TEST(StressOptions, ObstacleCountsCycleBySeedAndCommandsRepeatTheField) {
  StressOptions o;
  o.seed = 7;
  o.obstacles = {5, 10, 20};
  o.field.speed_ratio = 0.1;  // not exact in binary: the command must print it so it reads back the same
  EXPECT_EQ(fieldFor(o, 0).obstacles, 5);
  EXPECT_EQ(fieldFor(o, 4).obstacles, 10);
  EXPECT_EQ(fieldFor(o, 4).seed, 11u);
  const std::string cmd = reproduceStressCommand(o, 4, "repro");
  EXPECT_NE(cmd.find("--count 1 --seed 11 --obstacles 10"), std::string::npos) << cmd;
  EXPECT_NE(cmd.find("--speed-ratio 0.1 "), std::string::npos) << cmd;
  EXPECT_NE(generateCommand(o, 4, "s.json").find("stplan generate --seed 11 --obstacles 10"), std::string::npos);
}

TEST(StressResult, FailureKinds) {
  EXPECT_EQ(solved(0, 5, Verdict::kValid, Verdict::kValid, 0.1, 0).failure(), FailureKind::kNone);
  EXPECT_EQ(solved(0, 5, Verdict::kCollision, Verdict::kCollision, -0.1, 0).failure(), FailureKind::kCollision);
  EXPECT_EQ(solved(0, 5, Verdict::kValid, Verdict::kCollision, 0.005, 0).failure(), FailureKind::kDisagreement);
  EXPECT_EQ(solved(0, 5, Verdict::kValid, Verdict::kError, 0.1, 0).failure(), FailureKind::kError);
  EXPECT_EQ(solved(0, 5, Verdict::kInvalid, Verdict::kInvalid, 0.1, 0).failure(), FailureKind::kInvalid);
  EXPECT_EQ(unsolved(0, 5, planner::PlanStatus::kFailed).failure(), FailureKind::kNoPlan);
  EXPECT_FALSE(unsolved(0, 5, planner::PlanStatus::kFailed).fatal());
  EXPECT_EQ(unsolved(0, 5, planner::PlanStatus::kInfeasible).failure(), FailureKind::kNone);
}

TEST(StressResult, JsonLineRoundTrip) {
  ScenarioResult r = solved(3, 7, Verdict::kValid, Verdict::kCollision, 0.1 + 1e-17, 0.123456789);
  r.problem = "replay: contact with obstacle \"4\"\n";
  r.in_band = true;
  r.replay_min_clearance.reset();
  const std::string line = resultToJsonLine(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const ScenarioResult back = parseResultLine(line, "t");
  EXPECT_EQ(resultToJsonLine(back), line);
  EXPECT_EQ(back.exact_min_clearance, r.exact_min_clearance);  // bit for bit
  EXPECT_FALSE(back.replay_min_clearance.has_value());
  EXPECT_TRUE(back.disagree());
  EXPECT_THROW(parseResultLine("{\"index\": 1}", "f:2"), io::InputError);
  EXPECT_THROW(parseResultLine("not json", "f:3"), io::InputError);
}

TEST(StressSummary, Counts) {
  // Given in shuffled order: the summary is of the set, not of the order.
  const std::vector<ScenarioResult> results{
      solved(4, 10, Verdict::kValid, Verdict::kCollision, 0.005, 0.4),  // disagreement
      solved(0, 5, Verdict::kValid, Verdict::kValid, 0.05, 0.1),
      unsolved(5, 10, planner::PlanStatus::kInfeasible),
      solved(2, 5, Verdict::kValid, Verdict::kValid, 0.03, 0.3),
      solved(3, 10, Verdict::kCollision, Verdict::kCollision, -0.2, 0.2),
      unsolved(6, 10, planner::PlanStatus::kFailed),
      solved(1, 5, Verdict::kValid, Verdict::kError, 0.04, 0.2),
  };
  const Summary s = summarize(results);
  EXPECT_EQ(s.done, 7);
  EXPECT_EQ(s.solved, 5);
  EXPECT_EQ(s.infeasible, 1);
  EXPECT_EQ(s.failed, 1);
  EXPECT_DOUBLE_EQ(s.success_rate, 5.0 / 7.0);
  EXPECT_EQ(s.collisions, 2);  // the disagreeing replay contact and the double one
  EXPECT_EQ(s.exact_collisions, 1);
  EXPECT_EQ(s.replay_collisions, 2);
  EXPECT_EQ(s.disagreements, 1);
  EXPECT_EQ(s.errors, 1);
  EXPECT_EQ(s.fatal, 3);
  EXPECT_EQ(s.listed, 4);  // + the planner limit
  EXPECT_FALSE(s.passed());
  ASSERT_EQ(s.by_obstacles.size(), 2u);
  EXPECT_EQ(s.by_obstacles[0].obstacles, 5);
  EXPECT_EQ(s.by_obstacles[0].count, 3);
  EXPECT_EQ(s.by_obstacles[0].fatal, 1);
  EXPECT_EQ(s.by_obstacles[1].count, 4);
  EXPECT_EQ(s.by_obstacles[1].solved, 2);
  EXPECT_DOUBLE_EQ(s.by_obstacles[1].success_rate, 0.5);
  EXPECT_EQ(s.exact_min_clearance.count, 5);
  EXPECT_DOUBLE_EQ(s.exact_min_clearance.min, -0.2);
  EXPECT_DOUBLE_EQ(s.exact_min_clearance.p50, 0.03);
  EXPECT_DOUBLE_EQ(s.plan_seconds.max, 0.5);
  EXPECT_TRUE(summarize({solved(0, 5, Verdict::kValid, Verdict::kValid, 0.05, 0.1)}).passed());
}

TEST(StressSummary, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Percentiles p = percentiles(v);
  EXPECT_EQ(p.count, 100);
  EXPECT_EQ(p.p50, 50);
  EXPECT_EQ(p.p90, 90);
  EXPECT_EQ(p.p99, 99);
  EXPECT_EQ(p.max, 100);
  EXPECT_DOUBLE_EQ(p.mean, 50.5);
  EXPECT_EQ(percentiles({7}).p50, 7);
  EXPECT_EQ(percentiles({}).count, 0);
}

TEST(StressSummary, RunInfoRoundTripThroughSummaryJson) {
  RunInfo info;
  info.options.seed = 42;
  info.options.count = 300;
  info.options.obstacles = {3, 4, 5};
  info.options.field.speed_ratio = 2;
  info.options.field.polygons = true;
  info.shard = "1/3";
  info.expected = 100;
  info.interrupted = true;
  const std::string text = summaryToJson(info, summarize({}));
  const RunInfo back = parseRunInfo(text, "s");
  EXPECT_EQ(firstDifference(info.options, back.options), "");
  EXPECT_EQ(back.shard, "1/3");
  EXPECT_EQ(back.expected, 100);
  EXPECT_TRUE(back.interrupted);
  EXPECT_THROW(parseRunInfo("{\"format\": \"stplan-plan/1\"}", "s"), io::InputError);
}

TEST(StressProgress, LineHasRateEtaAndFailures) {
  EXPECT_EQ(formatDuration(42.4), "42s");
  EXPECT_EQ(formatDuration(187), "3m07s");
  EXPECT_EQ(formatDuration(3720), "1h02m");
  const std::string bar = progressLine(25, 100, 2, 10.0, 20);
  EXPECT_EQ(bar.rfind("[#####...............] 25/100 (25.0%), 2.5 scenarios/s, ETA 30s", 0), 0u) << bar;
  EXPECT_NE(bar.find("2 failing"), std::string::npos);
  EXPECT_EQ(progressLine(0, 100, 0, 1.0, 0).find("ETA"), std::string::npos);
}

}  // namespace
}  // namespace stplan::stress
