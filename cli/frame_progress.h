// A progress bar for long frame sequences (render --video / --frames,
// figure4's motion): drawn on stderr in place, and only when stderr is a
// terminal (logs and pipes stay clean).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace stplan::cli {

class FrameProgress {
 public:
  /// `what`: the thing being written, e.g. "out.mp4".
  FrameProgress(long total, std::string what, std::FILE* out = stderr);
  /// `done` frames are written; redrawn at most 10 times a second.
  void update(long done);
  /// Ends the bar's line (when one was drawn).
  void finish(long done);

 private:
  void draw(long done);

  long total_;
  std::string what_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_;
  bool drawn_ = false;
};

}  // namespace stplan::cli
