// The folders given to stress-merge, checked before a line is merged:
// complete (their marker), shards of one run, each shard once (identical
// copies folded into one), none missing unless allowed.
#pragma once

#include <string>
#include <vector>

#include "stplan/stress/summary.h"

namespace stplan::stress::internal {

/// One complete folder to merge.
struct MergeInput {
  std::string dir;
  RunInfo info;
  std::vector<int> shards;  ///< ascending
  int shard_count = 1;
  long results = 0;         ///< lines of its results.jsonl (its marker)
};

struct MergePlan {
  std::vector<MergeInput> inputs;  ///< disjoint shard sets
  RunInfo info;                    ///< of the merge: options, shard label, expected, wall_seconds
};

/// Reads the summaries and markers of `dirs`; warns on stderr about the
/// folders it leaves out. io::InputError as mergeRuns (merge.h) describes.
MergePlan planMerge(const std::vector<std::string>& dirs, bool allow_partial);

/// The shard list "1/4, 3/4", at most `max_listed` of them, then how many in all.
std::string shardList(const std::vector<int>& shards, int count, std::size_t max_listed = 20);

}  // namespace stplan::stress::internal
