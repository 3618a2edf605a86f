#include "frame_progress.h"

#include <unistd.h>

namespace stplan::cli {

namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

FrameProgress::FrameProgress(long total, std::string what, std::FILE* out)
    : total_(total), what_(std::move(what)), out_(out), terminal_(::isatty(::fileno(out)) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void FrameProgress::update(long done) {
  if (!terminal_ || (drawn_ && since(last_) < 0.1)) return;
  draw(done);
}

void FrameProgress::finish(long done) {
  if (!terminal_) return;
  draw(done);
  std::fputc('\n', out_);
  std::fflush(out_);
}

void FrameProgress::draw(long done) {
  constexpr int kWidth = 30;
  const double share = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int filled = static_cast<int>(share * kWidth);
  const double elapsed = since(start_);
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const long left = done > 0 && rate > 0 ? static_cast<long>((total_ - done) / rate + 0.5) : -1;
  // \r and clear-to-end-of-line: redrawn in place.
  std::fprintf(out_, "\r[%s%s] %ld/%ld frames of %s, %.1f frames/s%s\x1b[K", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, total_, what_.c_str(), rate,
               left >= 0 && done < total_ ? (", " + std::to_string(left) + " s left").c_str() : "");
  std::fflush(out_);
  last_ = std::chrono::steady_clock::now();
  drawn_ = true;
}

}  // namespace stplan::cli
