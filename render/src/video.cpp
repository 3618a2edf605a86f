#include "stplan/render/video.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "stplan/io/io.h"
#include "stplan/render/png.h"

namespace stplan::render {
namespace {

/// Single-quotes a word for /bin/sh.
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

/// Ignores SIGPIPE while alive, so a crashed ffmpeg turns into a write error
/// instead of killing this process.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() { previous_ = std::signal(SIGPIPE, SIG_IGN); }
  ~IgnoreSigpipe() { std::signal(SIGPIPE, previous_); }

 private:
  void (*previous_)(int);
};

/// Waits for `pid`; its wait status, -1 when it cannot be had.
int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status;
}

}  // namespace

std::string findProgram(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + program;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return candidate;
  }
  return "";
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, const VideoOptions& options)
    : path_(path), width_(width), height_(height) {
  const std::string ffmpeg = findProgram("ffmpeg");
  if (ffmpeg.empty()) {
    throw io::InputError(path + ": ffmpeg is not installed (not found on PATH); install it, or write the "
                                "frames as PNG files instead (--frames DIR)");
  }
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw io::InputError(path + ": video frames must have even, positive sizes, not " + std::to_string(width) +
                         "x" + std::to_string(height));
  }
  if (options.fps < 1 || options.fps > 240) throw io::InputError("--fps: must be between 1 and 240");
  const std::filesystem::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path(), ec);
  tmp_path_ = path + ".tmp." + std::to_string(::getpid());
  std::ostringstream cmd;
  // -f mp4 because the temporary name has no .mp4 ending to guess from.
  cmd << shellQuote(ffmpeg) << " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgba -s "
      << width << "x" << height << " -r " << options.fps << " -i - -c:v libx264 -preset "
      << shellQuote(options.preset) << " -tune " << shellQuote(options.tune) << " -crf " << options.crf
      << " -pix_fmt yuv420p -movflags +faststart -f mp4 " << shellQuote(tmp_path_);
  // ffmpeg runs in a process group of its own: a Ctrl-C at the terminal
  // reaches this process only, which stops in order and discards the
  // unfinished video, instead of ffmpeg dying with an error of its own.
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(path + ": cannot start ffmpeg (no pipe)");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  const std::string shell_cmd = cmd.str();
  char* argv[] = {const_cast<char*>("sh"), const_cast<char*>("-c"), const_cast<char*>(shell_cmd.c_str()), nullptr};
  const int spawned = ::posix_spawn(&pid_, "/bin/sh", &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw std::runtime_error(path + ": cannot start ffmpeg");
  }
  pipe_ = ::fdopen(fds[1], "w");
  if (!pipe_) {
    ::close(fds[1]);
    waitFor(pid_);
    pid_ = -1;
    throw std::runtime_error(path + ": cannot start ffmpeg");
  }
}

VideoWriter::~VideoWriter() { discard(); }

void VideoWriter::discard() noexcept {
  if (pipe_) {
    IgnoreSigpipe guard;
    std::fclose(pipe_);  // ffmpeg sees the end of its input and exits
    pipe_ = nullptr;
    waitFor(pid_);
    pid_ = -1;
  }
  if (!tmp_path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp_path_, ec);
  }
}

void VideoWriter::add(const Image& frame) {
  if (!pipe_) throw std::logic_error("VideoWriter::add after finish");
  if (frame.width != width_ || frame.height != height_) {
    throw std::invalid_argument("VideoWriter: frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " px in a video of " + std::to_string(width_) + "x" +
                                std::to_string(height_));
  }
  IgnoreSigpipe guard;
  if (std::fwrite(frame.pixels.data(), 1, frame.pixels.size(), pipe_) != frame.pixels.size()) {
    discard();
    throw std::runtime_error(path_ + ": ffmpeg stopped accepting frames");
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (!pipe_) throw std::logic_error("VideoWriter::finish twice");
  int status;
  {
    IgnoreSigpipe guard;
    std::fclose(pipe_);
    status = waitFor(pid_);
  }
  pipe_ = nullptr;
  pid_ = -1;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    discard();
    throw std::runtime_error(path_ + ": ffmpeg failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    discard();
    throw io::InputError(path_ + ": cannot rename the temporary file into place");
  }
  tmp_path_.clear();
}

int writeMotion(const std::vector<double>& times, const FrameSource& source, const std::string& video_path,
                const std::string& frames_dir, const VideoOptions& options,
                const std::function<bool()>& should_stop) {
  std::unique_ptr<VideoWriter> video;
  int n = 0;
  for (double t : times) {
    if (should_stop && should_stop()) return n;  // ~VideoWriter removes the unfinished video
    const Image frame = source(t);
    if (!video_path.empty()) {
      // Opened at the first frame, whose size the video takes.
      if (!video) video = std::make_unique<VideoWriter>(video_path, frame.width, frame.height, options);
      video->add(frame);
    }
    if (!frames_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", n);
      writePng((std::filesystem::path(frames_dir) / name).string(), frame);
    }
    ++n;
  }
  if (video) video->finish();
  return n;
}

}  // namespace stplan::render
