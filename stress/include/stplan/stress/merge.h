// stress-merge: shard outputs of one run (same options, different --shard)
// combined into one folder whose summary.json equals that of a single
// unsharded run apart from "_seconds" figures, and whose results.jsonl
// holds every line in scenario order.
#pragma once

#include <string>
#include <vector>

#include "stplan/stress/runner.h"

namespace stplan::stress {

/// Reads `dirs` (each holding summary.json and results.jsonl), checks that
/// they are shards of the same run that do not overlap, and writes the
/// merged outputs (runner.h) with the listed failures/ copied into
/// `out_dir`. The merged wall_seconds is the longest shard's (shards run
/// side by side). io::InputError naming the folder and the problem for a
/// folder that is no stress output, different options, a shard given
/// twice, or `out_dir` being one of `dirs`.
RunOutcome mergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir, bool render_png = true);

/// The shard indices and count of a summary's "shard" ("1/4", "0,2/4").
/// io::InputError naming `where` otherwise.
std::pair<std::vector<int>, int> parseShardSet(const std::string& label, const std::string& where);

}  // namespace stplan::stress
