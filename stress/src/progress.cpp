#include "stplan/stress/progress.h"

#include <algorithm>
#include <cmath>

namespace stplan::stress {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buf[48];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

std::string progressLine(long done, long total, long fatal, double elapsed_s, int bar_width) {
  const double share = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
  std::string line;
  if (bar_width > 0) {
    const int filled = static_cast<int>(share * bar_width);
    line.append(1, '[').append(filled, '#').append(bar_width - filled, '.').append("] ");
  }
  char buf[160];
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  std::snprintf(buf, sizeof buf, "%ld/%ld (%.1f%%), %.1f scenarios/s", done, total, 100.0 * share, rate);
  line += buf;
  // No ETA before the first result: there is no rate to extrapolate.
  line += done > 0 && done < total ? ", ETA " + formatDuration((total - done) / rate) : "";
  line += ", " + formatDuration(elapsed_s) + " elapsed";
  if (fatal > 0) line += ", " + std::to_string(fatal) + " failing";
  return line;
}

Progress::Progress(std::FILE* out, bool terminal, double plain_every_s)
    : out_(out), terminal_(terminal), plain_every_s_(plain_every_s), start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::update(long done, long total, long fatal) {
  const double quiet = since(last_);
  if (terminal_ ? (quiet < 0.1 || done == last_done_) : quiet < plain_every_s_) return;
  draw(done, total, fatal);
}

void Progress::finish(long done, long total, long fatal) {
  draw(done, total, fatal);
  if (terminal_) std::fputc('\n', out_);
  std::fflush(out_);
}

void Progress::draw(long done, long total, long fatal) {
  const double elapsed = since(start_);
  if (terminal_) {
    // \r and clear-to-end-of-line: redraw in place, whatever was longer before.
    std::fprintf(out_, "\r%s\x1b[K", progressLine(done, total, fatal, elapsed, 30).c_str());
  } else {
    std::fprintf(out_, "stplan stress: %s\n", progressLine(done, total, fatal, elapsed, 0).c_str());
  }
  std::fflush(out_);
  last_ = std::chrono::steady_clock::now();
  last_done_ = done;
}

}  // namespace stplan::stress
