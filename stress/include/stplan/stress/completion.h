// complete.json: the marker `stplan stress` (and stress-merge) writes into
// an output folder last, once every other file of a finished run is in
// place. A folder without it is a run still going, stopped or killed (a
// node failure, a job requeued by Slurm): stress-merge leaves it out. A new
// run into the folder removes the marker before anything else.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace stplan::stress {

inline constexpr const char* kCompletionFile = "complete.json";

/// What the marker records of the finished folder.
struct Completion {
  std::string shard;                ///< the summary's shard label
  long results = 0;                 ///< lines of results.jsonl
  std::uintmax_t results_bytes = 0; ///< size of results.jsonl (a truncated or rewritten file shows)
};

/// Writes `dir`/complete.json for `shard` and `results` lines, with the
/// size of `dir`/results.jsonl as it is now.
void markComplete(const std::string& dir, const std::string& shard, long results);

/// The marker of `dir`, or nothing when there is none; io::InputError
/// naming the file when it is not one.
std::optional<Completion> readCompletion(const std::string& dir);

}  // namespace stplan::stress
