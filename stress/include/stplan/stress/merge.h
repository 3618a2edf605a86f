// stress-merge: shard outputs of one run (same options, different --shard)
// combined into one folder whose summary.json equals that of a single
// unsharded run apart from "_seconds" figures, and whose results.jsonl
// holds every line in scenario order. It streams: the results files are
// read side by side, line by line, so memory grows with the number of
// folders and a few doubles per result (the exact percentiles), not with
// the results themselves.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "stplan/stress/runner.h"

namespace stplan::stress {

struct MergeOptions {
  bool render_png = true;  ///< summary.png (OSMesa)
  /// Merge what is there when shards are missing (the summary's shard then
  /// lists the ones merged, e.g. "0,2/4"); otherwise a missing shard is an error.
  bool allow_partial = false;
};

/// Merges the folders `dirs` into `out_dir`: results.jsonl, summary.json,
/// the listed failures/ (copied), summary.png, report.html and the
/// completion marker last. A folder without its completion marker is left
/// out with a warning on stderr; two folders holding the same shards are
/// one shard when their results are the same apart from "_seconds" values.
/// The merged wall_seconds is the longest shard's (shards run side by side).
/// io::InputError naming the folder and the problem for a folder that is
/// no stress output, different options, copies of a shard that differ,
/// shards that overlap, missing shards (without allow_partial), a bad
/// results line or `out_dir` being one of `dirs`; `out_dir` then keeps
/// what it held.
RunOutcome mergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir, const MergeOptions& options = {});

/// The shard indices and count of a summary's "shard" ("1/4", "0,2/4").
/// io::InputError naming `where` otherwise.
std::pair<std::vector<int>, int> parseShardSet(const std::string& label, const std::string& where);

}  // namespace stplan::stress
