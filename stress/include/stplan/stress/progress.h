// Progress of a long run on stderr: on a terminal, one bar redrawn in place
// with the rate and the time left; otherwise (a CI log, a file) a plain
// line now and then, so logs stay short and readable.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace stplan::stress {

/// "1h02m", "3m07s", "42s" (whole seconds).
std::string formatDuration(double seconds);

/// The text of one progress line (no newline): counts, share, rate, ETA and
/// the scenarios failing the run. `bar_width` 0: no bar (the plain form).
std::string progressLine(long done, long total, long fatal, double elapsed_s, int bar_width);

class Progress {
 public:
  /// `terminal`: draw the bar (usually isatty(fileno(out))). `plain_every_s`:
  /// seconds between plain lines.
  Progress(std::FILE* out, bool terminal, double plain_every_s = 10.0);

  /// A new state; drawn when due (terminal: at most 10 times a second).
  void update(long done, long total, long fatal);
  /// The final state, always drawn (ends the bar's line).
  void finish(long done, long total, long fatal);

 private:
  void draw(long done, long total, long fatal);

  std::FILE* out_;
  bool terminal_;
  double plain_every_s_;
  std::chrono::steady_clock::time_point start_, last_;
  long last_done_ = -1;
};

}  // namespace stplan::stress
