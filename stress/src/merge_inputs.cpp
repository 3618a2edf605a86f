#include "merge_inputs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "results_reader.h"
#include "stplan/io/io.h"
#include "stplan/stress/completion.h"
#include "stplan/stress/merge.h"

namespace stplan::stress::internal {

namespace {

namespace fs = std::filesystem;

void warn(const std::string& text) { std::fprintf(stderr, "stplan stress-merge: warning: %s\n", text.c_str()); }

/// The complete folder `dir`, or nothing (with a warning) when it is unfinished.
std::optional<MergeInput> readInput(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw io::InputError(dir + ": no such folder (no summary.json to merge)");
  const fs::path results = fs::path(dir) / "results.jsonl", summary = fs::path(dir) / "summary.json";
  const std::optional<Completion> done = readCompletion(dir);
  if (!done) {
    if (!fs::exists(results, ec) && !fs::exists(summary, ec)) {
      throw io::InputError(dir + ": not the output folder of stplan stress (no summary.json, results.jsonl or " +
                           kCompletionFile + ")");
    }
    warn(dir + ": incomplete (no " + kCompletionFile + ": the run is still going, was stopped or failed); left out");
    return std::nullopt;
  }
  MergeInput in;
  in.dir = dir;
  if (!fs::is_regular_file(summary, ec)) throw io::InputError(dir + ": no summary.json beside " + kCompletionFile);
  in.info = parseRunInfo(io::readFile(summary.string()), summary.string());
  std::tie(in.shards, in.shard_count) = parseShardSet(in.info.shard, summary.string() + ": shard");
  const std::string marker = (fs::path(dir) / kCompletionFile).string();
  if (done->shard != in.info.shard) {
    throw io::InputError(marker + ": shard " + done->shard + ", summary.json says " + in.info.shard);
  }
  if (in.info.interrupted || done->results != in.info.expected) {
    throw io::InputError(marker + ": " + std::to_string(done->results) + " results of the " +
                         std::to_string(in.info.expected) + " the shard has (an interrupted run is not complete)");
  }
  const std::uintmax_t bytes = fs::file_size(results, ec);
  if (ec || bytes != done->results_bytes) {
    throw io::InputError(results.string() + ": " + (ec ? "missing" : std::to_string(bytes) + " bytes") + ", " +
                         kCompletionFile + " recorded " + std::to_string(done->results_bytes) +
                         " (changed or cut short after the run finished)");
  }
  in.results = done->results;
  return in;
}

ScenarioResult withoutSeconds(ScenarioResult r) {
  r.plan_seconds = r.check_seconds = r.replay_seconds = 0;
  return r;
}

/// Throws unless `copy` holds the results of `kept` apart from "_seconds" values.
void checkSameResults(const MergeInput& kept, const MergeInput& copy) {
  ResultsReader a(kept), b(copy);
  ScenarioResult x, y;
  for (;;) {
    const bool more_a = a.next(x), more_b = b.next(y);
    if (!more_a && !more_b) return;
    if (more_a != more_b || resultToJsonLine(withoutSeconds(x)) != resultToJsonLine(withoutSeconds(y))) {
      throw io::InputError(copy.dir + ": shard " + copy.info.shard + " is also in " + kept.dir +
                           " with other results (" + b.path() + ":" + std::to_string(b.line()) +
                           "): two runs that differ; merge one of them");
    }
  }
}

std::string shardSetLabel(const std::vector<MergeInput>& inputs, int count) {
  std::vector<int> shards;
  for (const MergeInput& in : inputs) shards.insert(shards.end(), in.shards.begin(), in.shards.end());
  std::sort(shards.begin(), shards.end());
  if (static_cast<int>(shards.size()) == count) return "0/1";  // every shard: the whole run
  std::string out;
  for (int s : shards) {
    if (!out.empty()) out += ',';
    out += std::to_string(s);
  }
  return out + "/" + std::to_string(count);
}

}  // namespace

std::string shardList(const std::vector<int>& shards, int count, std::size_t max_listed) {
  std::string out;
  for (std::size_t i = 0; i < shards.size() && i < max_listed; ++i) {
    if (i > 0) out += ", ";
    out += std::to_string(shards[i]) + "/" + std::to_string(count);
  }
  if (shards.size() > max_listed) out += ", ... (" + std::to_string(shards.size()) + " in all)";
  return out;
}

MergePlan planMerge(const std::vector<std::string>& dirs, bool allow_partial) {
  if (dirs.empty()) throw io::InputError("DIR: give at least one stress output folder");
  std::vector<MergeInput> complete;
  for (const std::string& d : dirs) {
    if (std::optional<MergeInput> in = readInput(d)) complete.push_back(std::move(*in));
  }
  if (complete.empty()) {
    throw io::InputError("no complete shard folder among the " + std::to_string(dirs.size()) + " given");
  }
  const MergeInput& first = complete.front();
  std::error_code ec;
  for (const MergeInput& in : complete) {
    const std::string diff = firstDifference(first.info.options, in.info.options);
    if (!diff.empty()) {
      throw io::InputError(in.dir + "/summary.json: options." + diff + " differs from " + first.dir +
                           " (not shards of the same run)");
    }
    if (in.shard_count != first.shard_count) {
      throw io::InputError(in.dir + "/summary.json: shard " + in.info.shard + " is not a shard of /" +
                           std::to_string(first.shard_count) + " like " + first.dir);
    }
  }
  // One folder named twice (a typo in a list, a glob and a name): by its
  // real path, one lookup per folder (pairs of 1,000 folders are half a million).
  std::map<std::string, std::string> real;
  for (const MergeInput& in : complete) {
    const fs::path path = fs::canonical(in.dir, ec);
    if (!real.emplace(ec ? in.dir : path.string(), in.dir).second) {
      throw io::InputError(in.dir + ": shard " + in.info.shard + " is given twice");
    }
  }

  // A shard may come twice (Slurm reran a task into a second folder, a copy
  // back from a node): one of them counts when both hold the same results.
  const int count = first.shard_count;
  MergePlan plan;
  std::map<std::vector<int>, std::size_t> by_shards;
  for (MergeInput& in : complete) {
    const auto [it, fresh] = by_shards.emplace(in.shards, plan.inputs.size());
    if (fresh) {
      plan.inputs.push_back(std::move(in));
      continue;
    }
    checkSameResults(plan.inputs[it->second], in);
    warn(in.dir + ": the same results as " + plan.inputs[it->second].dir + " (shard " + in.info.shard +
         " twice); merged once");
  }

  std::vector<int> owner(static_cast<std::size_t>(count), -1);
  for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
    for (int s : plan.inputs[i].shards) {
      if (owner[s] >= 0) {
        throw io::InputError(plan.inputs[i].dir + ": shard " + std::to_string(s) + "/" + std::to_string(count) +
                             " is also in " + plan.inputs[owner[s]].dir + " (folders that overlap)");
      }
      owner[s] = static_cast<int>(i);
    }
  }
  std::vector<int> missing;
  for (int s = 0; s < count; ++s) {
    if (owner[s] < 0) missing.push_back(s);
  }
  if (!missing.empty()) {
    const std::string what = std::string(missing.size() == 1 ? "missing shard " : "missing shards ") +
                             shardList(missing, count) + " (no complete folder holds them)";
    if (!allow_partial) throw io::InputError(what + "; give them, or --allow-partial to merge the rest");
    warn(what + "; merging the rest (--allow-partial)");
  }

  plan.info.options = plan.inputs.front().info.options;
  plan.info.shard = shardSetLabel(plan.inputs, count);
  for (const MergeInput& in : plan.inputs) {
    plan.info.expected += in.info.expected;
    plan.info.wall_seconds = std::max(plan.info.wall_seconds, in.info.wall_seconds);
  }
  return plan;
}

}  // namespace stplan::stress::internal
