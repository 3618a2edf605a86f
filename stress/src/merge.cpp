#include "stplan/stress/merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "stplan/io/io.h"

namespace stplan::stress {

namespace {

namespace fs = std::filesystem;

struct Input {
  std::string dir;
  RunInfo info;
  std::vector<int> shards;
  int shard_count = 1;
  std::vector<ScenarioResult> results;
};

Input readInput(const std::string& dir) {
  Input in;
  in.dir = dir;
  const fs::path summary = fs::path(dir) / "summary.json", results = fs::path(dir) / "results.jsonl";
  std::error_code ec;
  if (!fs::is_regular_file(summary, ec)) {
    throw io::InputError(dir + ": no summary.json (not the output folder of stplan stress?)");
  }
  in.info = parseRunInfo(io::readFile(summary.string()), summary.string());
  std::tie(in.shards, in.shard_count) = parseShardSet(in.info.shard, summary.string() + ": shard");
  std::ifstream lines(results);
  if (!lines) throw io::InputError(results.string() + ": cannot be read");
  std::string line;
  for (long number = 1; std::getline(lines, line); ++number) {
    if (line.empty()) continue;
    in.results.push_back(parseResultLine(line, results.string() + ":" + std::to_string(number)));
    const long k = in.results.back().index;
    if (k >= in.info.options.count ||
        !std::binary_search(in.shards.begin(), in.shards.end(), static_cast<int>(k % in.shard_count))) {
      throw io::InputError(results.string() + ":" + std::to_string(number) + ": index " + std::to_string(k) +
                           " is not a scenario of shard " + in.info.shard);
    }
  }
  return in;
}

std::string shardSetLabel(const std::set<int>& shards, int count) {
  if (static_cast<int>(shards.size()) == count) return "0/1";  // every shard: the whole run
  std::string out;
  for (int s : shards) {
    if (!out.empty()) out += ',';
    out += std::to_string(s);
  }
  out += '/';
  out += std::to_string(count);
  return out;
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

RunOutcome mergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir, bool render_png) {
  if (dirs.empty()) throw io::InputError("DIR: give at least one stress output folder");
  std::error_code ec;
  for (const std::string& d : dirs) {
    if (fs::exists(out_dir, ec) && fs::equivalent(d, out_dir, ec)) {
      throw io::InputError("-o: " + out_dir + " is one of the inputs; merge into a new folder");
    }
  }
  std::vector<Input> inputs;
  for (const std::string& d : dirs) inputs.push_back(readInput(d));

  const Input& first = inputs.front();
  std::set<int> shards;
  std::map<long, std::string> owner;  // scenario index -> folder, to name a double
  RunOutcome out;
  out.info.options = first.info.options;
  for (const Input& in : inputs) {
    const std::string diff = firstDifference(first.info.options, in.info.options);
    if (!diff.empty()) {
      throw io::InputError(in.dir + "/summary.json: options." + diff + " differs from " + first.dir +
                           " (not shards of the same run)");
    }
    if (in.shard_count != first.shard_count) {
      throw io::InputError(in.dir + "/summary.json: shard " + in.info.shard + " is not a shard of /" +
                           std::to_string(first.shard_count) + " like " + first.dir);
    }
    for (int s : in.shards) {
      if (!shards.insert(s).second) {
        throw io::InputError(in.dir + ": shard " + std::to_string(s) + "/" + std::to_string(in.shard_count) +
                             " is given twice");
      }
    }
    for (const ScenarioResult& r : in.results) {
      if (!owner.emplace(r.index, in.dir).second) {
        throw io::InputError(in.dir + ": scenario " + std::to_string(r.index) + " is also in " + owner[r.index]);
      }
      out.results.push_back(r);
    }
    out.info.expected += in.info.expected;
    out.info.interrupted = out.info.interrupted || in.info.interrupted;
    out.info.wall_seconds = std::max(out.info.wall_seconds, in.info.wall_seconds);
  }
  out.info.shard = shardSetLabel(shards, first.shard_count);
  std::sort(out.results.begin(), out.results.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  out.summary = summarize(out.results);

  prepareOutputDir(out_dir);
  std::ostringstream lines;
  for (const ScenarioResult& r : out.results) lines << resultToJsonLine(r) << '\n';
  io::writeFileAtomic((fs::path(out_dir) / "results.jsonl").string(), lines.str());
  for (const ScenarioResult& r : out.results) {
    if (r.failure() == FailureKind::kNone) continue;
    const fs::path from = fs::path(owner[r.index]) / failureFolder(r);
    if (!fs::is_directory(from, ec)) continue;  // listed, but its folder was removed: the line still tells
    fs::copy(from, fs::path(out_dir) / failureFolder(r), fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw io::InputError("-o: cannot copy " + from.string() + ": " + ec.message());
  }
  writeRunOutputs(out_dir, out.info, out.summary, out.results, render_png);
  return out;
}

}  // namespace stplan::stress
