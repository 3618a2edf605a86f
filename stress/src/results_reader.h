// One shard folder's results.jsonl read line by line, each line checked:
// a result, of the folder's shards, after the one before it.
#pragma once

#include <fstream>
#include <string>

#include "merge_inputs.h"
#include "stplan/stress/result.h"

namespace stplan::stress::internal {

class ResultsReader {
 public:
  /// Opens `input.dir`/results.jsonl; io::InputError when it cannot.
  explicit ResultsReader(const MergeInput& input);

  /// The next result into `out`; false at the end. io::InputError naming
  /// the file and line for a line that is no result, an index that does not
  /// ascend or is not a scenario of the folder's shards.
  bool next(ScenarioResult& out);

  long line() const { return line_; }
  /// The text of the last line read (no newline).
  const std::string& text() const { return text_; }
  const std::string& path() const { return path_; }

 private:
  const MergeInput* input_;
  std::string path_;
  std::ifstream in_;
  std::string text_;
  long line_ = 0;
  long last_index_ = -1;
};

}  // namespace stplan::stress::internal
