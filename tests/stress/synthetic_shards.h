// Shard folders of a stress run made up without planning anything, for the
// merge at scale (tests and bench/merge_bench): the files stplan stress
// writes (results.jsonl, summary.json, report.html, the completion marker,
// failures/ for the listed scenarios), with results that are a fixed
// function of the scenario index.
#pragma once

#include <string>
#include <vector>

#include "stplan/stress/options.h"
#include "stplan/stress/result.h"

namespace stplan::test {

/// The options of the made-up run: `count` scenarios, obstacles 3..20.
stress::StressOptions syntheticOptions(long count);

/// Result `index` of the made-up run: mostly solved, some infeasible, some
/// planner limits and a few collisions, with spread-out figures.
stress::ScenarioResult syntheticResult(const stress::StressOptions& options, long index);

/// Writes `dir`/shard-<i> for every shard i of `shards` of the run.
/// `failure_files`: a command.sh under failures/seed-<seed>/ for every listed result.
/// Returns the folders.
std::vector<std::string> writeSyntheticShards(const std::string& dir, const stress::StressOptions& options,
                                              int shards, bool failure_files);

}  // namespace stplan::test
