#include "results_reader.h"

#include <algorithm>
#include <filesystem>

#include "stplan/io/io.h"

namespace stplan::stress::internal {

ResultsReader::ResultsReader(const MergeInput& input)
    : input_(&input), path_((std::filesystem::path(input.dir) / "results.jsonl").string()), in_(path_) {
  if (!in_) throw io::InputError(path_ + ": cannot be read");
}

bool ResultsReader::next(ScenarioResult& out) {
  while (std::getline(in_, text_)) {
    ++line_;
    if (text_.empty()) continue;
    const std::string where = path_ + ":" + std::to_string(line_);
    out = parseResultLine(text_, where);
    const long k = out.index;
    const MergeInput& in = *input_;
    if (k >= in.info.options.count ||
        !std::binary_search(in.shards.begin(), in.shards.end(), static_cast<int>(k % in.shard_count))) {
      throw io::InputError(where + ": index " + std::to_string(k) + " is not a scenario of shard " + in.info.shard);
    }
    // Runs write in scenario order; anything else is a line twice or a file put together by hand.
    if (k <= last_index_) {
      throw io::InputError(where + ": index " + std::to_string(k) + " after " + std::to_string(last_index_) +
                           " (lines must ascend, each scenario once)");
    }
    last_index_ = k;
    return true;
  }
  if (in_.bad()) throw io::InputError(path_ + ": read failed");
  return false;
}

}  // namespace stplan::stress::internal
