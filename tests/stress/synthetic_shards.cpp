#include "synthetic_shards.h"

#include <cstdint>
#include <filesystem>
#include <fstream>

#include "stplan/io/io.h"
#include "stplan/stress/completion.h"
#include "stplan/stress/report.h"
#include "stplan/stress/runner.h"
#include "stplan/stress/summary.h"

namespace stplan::test {

namespace {

/// A uniform number in [0, 1) from (index, salt): splitmix64.
double uniform(long index, std::uint64_t salt) {
  std::uint64_t z = static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

}  // namespace

stress::StressOptions syntheticOptions(long count) {
  stress::StressOptions o;
  o.field = stress::defaultStressField();
  o.count = count;
  o.seed = 1000;
  o.obstacles = stress::parseObstacleList("3..20");
  return o;
}

stress::ScenarioResult syntheticResult(const stress::StressOptions& o, long index) {
  using stress::Verdict;
  stress::ScenarioResult r;
  r.index = index;
  r.seed = o.seed + static_cast<std::uint64_t>(index);
  r.obstacles = o.obstacles[static_cast<std::size_t>(index) % o.obstacles.size()];
  const double u = uniform(index, 1);
  r.nodes_expanded = static_cast<double>(1 + static_cast<long>(5000 * uniform(index, 2) * uniform(index, 3)));
  r.lps_solved = 3 * r.nodes_expanded;
  r.plan_seconds = 1e-4 * r.nodes_expanded * (0.5 + uniform(index, 4));
  if (u < 0.12) {
    r.status = planner::PlanStatus::kInfeasible;
    r.reason = "the goal is never free";
  } else if (u < 0.125) {
    r.status = planner::PlanStatus::kFailed;
    r.reason = "node limit reached";
  } else {
    r.status = planner::PlanStatus::kSolved;
    r.arrival_time = 10 + 20 * uniform(index, 5);
    r.lower_bound = *r.arrival_time * (1 - 0.05 * uniform(index, 6) * uniform(index, 7));
    r.gap = (*r.arrival_time - *r.lower_bound) / *r.arrival_time;
    r.exact = Verdict::kValid;
    r.replay = u > 0.9995 ? Verdict::kCollision : Verdict::kValid;
    r.exact_min_clearance = o.field.safety_margin + 0.3 * uniform(index, 8) * uniform(index, 9);
    r.replay_min_clearance = r.replay == Verdict::kCollision ? 0.0 : *r.exact_min_clearance;
    r.in_band = r.replay == Verdict::kCollision;
    if (r.replay == Verdict::kCollision) r.problem = "replay: contact with obstacle 2 at t = 3.2 s";
    r.replay_steps = static_cast<long>(*r.arrival_time * 1000);
    r.check_seconds = 1e-3 * uniform(index, 10);
    r.replay_seconds = 5e-3 * uniform(index, 11);
  }
  return r;
}

std::vector<std::string> writeSyntheticShards(const std::string& dir, const stress::StressOptions& options,
                                              int shards, bool failure_files) {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  for (int i = 0; i < shards; ++i) {
    stress::StressOptions o = options;
    o.shard = {i, shards};
    const std::string d = (fs::path(dir) / ("shard-" + std::to_string(i))).string();
    stress::prepareOutputDir(d);
    stress::SummaryBuilder summary(stress::clearanceReach(o));
    stress::FailureRows rows;
    std::ofstream lines(fs::path(d) / "results.jsonl");
    long n = 0;
    for (long k : stress::shardIndices(o)) {
      const stress::ScenarioResult r = syntheticResult(o, k);
      lines << stress::resultToJsonLine(r) << '\n';
      summary.add(r);
      rows.add(r);
      ++n;
      if (failure_files && r.failure() != stress::FailureKind::kNone) {
        io::writeFileAtomic((fs::path(d) / stress::failureFolder(r) / "command.sh").string(),
                            "#!/bin/sh\n" + stress::reproduceStressCommand(o, k, "rerun") + "\n");
      }
    }
    lines.close();
    stress::RunInfo info;
    info.options = o;
    info.shard = stress::shardLabel(o.shard);
    info.expected = n;
    info.wall_seconds = 1.0 + i % 7;
    stress::writeRunOutputs(d, info, summary.finish(), rows.rows(), false);
    stress::markComplete(d, info.shard, n);
    dirs.push_back(d);
  }
  return dirs;
}

}  // namespace stplan::test
