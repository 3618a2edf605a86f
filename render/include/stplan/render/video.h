// H.264 video by streaming raw RGBA frames to the ffmpeg program through a
// pipe (ffmpeg runs as a separate process and is never linked).
#pragma once

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "stplan/render/image.h"

namespace stplan::render {

/// The full path of `program` found on $PATH, or "" when it is not there.
std::string findProgram(const std::string& program);

struct VideoOptions {
  int fps = 30;                     ///< frames per second, 1..240
  int crf = 20;                     ///< x264 quality (lower is better, 0..51)
  std::string preset = "veryfast";  ///< x264 speed/size trade-off
  /// x264 tuning: "stillimage" keeps thin lines and text sharp (the default
  /// smears a grey line next to the changing time label).
  std::string tune = "stillimage";
};

/// Writes an .mp4 (H.264, yuv420p) atomically: ffmpeg writes a temporary
/// file beside `path`, which finish() renames into place. Destroying an
/// unfinished writer stops ffmpeg and removes the temporary file.
class VideoWriter {
 public:
  /// io::InputError when ffmpeg is not on $PATH, when width or height is
  /// odd or not positive (yuv420p needs even sizes), or when fps is out of
  /// range; std::runtime_error when ffmpeg cannot be started.
  VideoWriter(const std::string& path, int width, int height, const VideoOptions& options = {});
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends one frame of exactly width x height px.
  void add(const Image& frame);
  /// Waits for ffmpeg, checks its exit status and moves the file into place.
  void finish();
  int frames() const { return frames_; }

 private:
  void discard() noexcept;

  std::string path_, tmp_path_;
  int width_, height_;
  FILE* pipe_ = nullptr;  ///< ffmpeg's standard input
  int pid_ = -1;          ///< ffmpeg's (its shell's) process id
  int frames_ = 0;
};

/// Produces the frame at time t (s).
using FrameSource = std::function<Image(double t_s)>;

/// Renders a frame per time and streams them to `video_path` (when not
/// empty) and writes them as frame_00000.png, frame_00001.png, ... into
/// `frames_dir` (when not empty). Returns the number of frames.
/// `should_stop`, when set, is polled before each frame; returning true ends
/// the motion there: the frames written so far stay, the unfinished video is
/// discarded (no file under video_path).
int writeMotion(const std::vector<double>& times, const FrameSource& source, const std::string& video_path,
                const std::string& frames_dir, const VideoOptions& options = {},
                const std::function<bool()>& should_stop = {});

}  // namespace stplan::render
