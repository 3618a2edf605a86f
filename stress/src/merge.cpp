// stress-merge (merge.h): the inputs checked first (merge_inputs.h), then
// one pass over every results.jsonl side by side, smallest index first,
// into the merged results.jsonl, the summary and the report's rows.
#include "stplan/stress/merge.h"

#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <queue>
#include <sstream>

#include "atomic_file.h"
#include "merge_inputs.h"
#include "results_reader.h"
#include "stplan/io/io.h"
#include "stplan/stress/completion.h"
#include "stplan/stress/report.h"

namespace stplan::stress {

namespace {

namespace fs = std::filesystem;

/// Every input's results file stays open for the pass: ask for enough
/// descriptors (the soft limit is often 1024; the hard one much higher).
void needOpenFiles(std::size_t files) {
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0) return;
  const rlim_t want = static_cast<rlim_t>(files) + 64;
  if (limit.rlim_cur >= want) return;
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < want) {
    throw io::InputError("DIR: " + std::to_string(files) + " folders need " + std::to_string(want) +
                         " open files, the limit is " + std::to_string(limit.rlim_max) +
                         "; merge them in groups (--allow-partial) and merge the groups");
  }
  limit.rlim_cur = want;
  ::setrlimit(RLIMIT_NOFILE, &limit);
}

}  // namespace

std::pair<std::vector<int>, int> parseShardSet(const std::string& label, const std::string& where) {
  const std::size_t slash = label.find('/');
  auto bad = [&] { return io::InputError(where + ": expected i/n or i,j,.../n (got \"" + label + "\")"); };
  if (slash == std::string::npos) throw bad();
  int count = 0;
  try {
    std::size_t used = 0;
    count = std::stoi(label.substr(slash + 1), &used);
    if (used != label.size() - slash - 1) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (count < 1) throw bad();
  std::vector<int> shards;
  std::stringstream parts(label.substr(0, slash));
  for (std::string part; std::getline(parts, part, ',');) {
    shards.push_back(parseShard(part + "/" + std::to_string(count), where).index);
  }
  if (shards.empty()) throw bad();
  std::sort(shards.begin(), shards.end());
  if (std::adjacent_find(shards.begin(), shards.end()) != shards.end()) throw bad();
  // "0/1" of a complete merge means every shard: the whole run.
  return {shards, count};
}

RunOutcome mergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir, const MergeOptions& options) {
  std::error_code ec;
  for (const std::string& d : dirs) {
    if (fs::exists(out_dir, ec) && fs::equivalent(d, out_dir, ec)) {
      throw io::InputError("-o: " + out_dir + " is one of the inputs; merge into a new folder");
    }
  }
  const internal::MergePlan plan = internal::planMerge(dirs, options.allow_partial);
  if (fs::exists(out_dir, ec) && !fs::is_directory(out_dir, ec)) {
    throw io::InputError("-o: " + out_dir + " exists and is not a folder");
  }
  fs::create_directories(out_dir, ec);
  if (ec) throw io::InputError("-o: cannot create " + out_dir + ": " + ec.message());

  needOpenFiles(plan.inputs.size());
  std::vector<internal::ResultsReader> readers;
  readers.reserve(plan.inputs.size());
  for (const internal::MergeInput& in : plan.inputs) readers.emplace_back(in);
  std::vector<ScenarioResult> head(readers.size());
  using Next = std::pair<long, std::size_t>;  // index of an input's next line, input
  std::priority_queue<Next, std::vector<Next>, std::greater<>> order;
  for (std::size_t i = 0; i < readers.size(); ++i) {
    if (readers[i].next(head[i])) order.push({head[i].index, i});
  }

  // The old outputs stay until every line has been read and written.
  internal::AtomicFile results((fs::path(out_dir) / "results.jsonl").string());
  SummaryBuilder summary(clearanceReach(plan.info.options));
  FailureRows rows;
  std::vector<std::pair<std::uint64_t, std::size_t>> listed;  // seed, input: failures/ to copy
  std::vector<long> lines(readers.size(), 0);
  while (!order.empty()) {
    const std::size_t i = order.top().second;
    order.pop();
    const ScenarioResult& r = head[i];
    // The line as the shard wrote it (resultToJsonLine), checked by parsing:
    // writing it again would cost as much as the rest of the merge.
    results.write(readers[i].text());
    results.write("\n");
    summary.add(r);
    rows.add(r);
    if (r.failure() != FailureKind::kNone) listed.emplace_back(r.seed, i);
    ++lines[i];
    if (readers[i].next(head[i])) order.push({head[i].index, i});
  }
  for (std::size_t i = 0; i < readers.size(); ++i) {
    if (lines[i] != plan.inputs[i].results) {
      throw io::InputError(readers[i].path() + ": " + std::to_string(lines[i]) + " results, " + kCompletionFile +
                           " recorded " + std::to_string(plan.inputs[i].results));
    }
  }

  RunOutcome out;
  out.info = plan.info;
  out.summary = summary.finish();
  prepareOutputDir(out_dir);
  results.commit();
  for (const auto& [seed, i] : listed) {
    ScenarioResult r;
    r.seed = seed;
    const fs::path from = fs::path(plan.inputs[i].dir) / failureFolder(r);
    if (!fs::is_directory(from, ec)) continue;  // listed, but its folder was removed: the line still tells
    fs::copy(from, fs::path(out_dir) / failureFolder(r), fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw io::InputError("-o: cannot copy " + from.string() + ": " + ec.message());
  }
  writeRunOutputs(out_dir, out.info, out.summary, rows.rows(), options.render_png);
  markComplete(out_dir, out.info.shard, out.summary.done);
  return out;
}

}  // namespace stplan::stress
