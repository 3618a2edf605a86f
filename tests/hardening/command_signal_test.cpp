// SIGINT / SIGTERM during `stplan figure4` and `stplan run`: exit
// 130 / 143 (not a death by the signal), one clear line on stderr, a prompt
// stop, and the output folder holds only complete files: every PNG has its
// signature and IEND chunk, every JSON file parses, no temporary file of an
// atomic write is left behind, no half-made video. Each signal arrives while
// the command is demonstrably working (its first output files exist).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace stplan {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Stopped {
  int status = -1;  ///< exit status; -N for a death by signal N
  std::string err;
  double stop_s = 0;  ///< from the signal to the exit
};

/// Starts `stplan args...` (stderr into `err`), waits until `ready()` holds,
/// sends `sig`, and waits for the exit.
Stopped stopWhen(const std::vector<std::string>& args, const fs::path& err, const std::function<bool()>& ready,
                 int sig) {
  std::vector<char*> argv{const_cast<char*>(STPLAN_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
    ::execv(STPLAN_BINARY, argv.data());
    ::_exit(127);
  }
  int raw = 0;
  bool exited = false;
  const auto deadline = Clock::now() + std::chrono::seconds(120);
  while (Clock::now() < deadline && !ready()) {
    if (::waitpid(pid, &raw, WNOHANG) == pid) {
      exited = true;  // finished or failed before it was ready: no signal
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto sent = Clock::now();
  if (!exited) {
    ::kill(pid, sig);
    ::waitpid(pid, &raw, 0);
  }
  const double stop_s = std::chrono::duration<double>(Clock::now() - sent).count();
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw), slurp(err), stop_s};
}

bool isCompletePng(const std::string& data) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  static const std::string iend = std::string("IEND\xae\x42\x60\x82", 8);
  return data.size() >= signature.size() + 12 && data.compare(0, signature.size(), signature) == 0 &&
         data.compare(data.size() - iend.size(), iend.size(), iend) == 0;
}

/// Every file under `out` is complete; returns how many there are.
int expectOnlyCompleteFiles(const fs::path& out) {
  int files = 0;
  if (!fs::exists(out)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const std::string name = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "left-over temporary file " << e.path();
    if (ext == ".png") {
      EXPECT_TRUE(isCompletePng(slurp(e.path()))) << "incomplete PNG " << e.path();
    } else if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(slurp(e.path()))) << "incomplete JSON " << e.path();
    } else {
      ADD_FAILURE() << "unexpected file " << e.path();  // e.g. figure4.mp4 of a stopped motion
    }
  }
  return files;
}

void expectStopped(const Stopped& s, int sig, const std::string& command) {
  EXPECT_EQ(s.status, 128 + sig) << "(negative: killed by the signal) " << s.err;
  EXPECT_NE(s.err.find("stplan " + command + ": stopped by signal " + std::to_string(sig) + ";"), std::string::npos)
      << s.err;
  // Well under a second unloaded; the bound leaves room for a busy machine
  // and is still far below what the remaining work would take.
  EXPECT_LT(s.stop_s, 2.0);
}

// figure4 with PNG frames at 240 fps: ~3000 frames, minutes of work; the
// signal arrives once the first frame is written.
void figure4Frames(int sig, const std::string& tag) {
  const fs::path dir = test::tempDir("figure4_frames_" + tag);
  const fs::path out = dir / "out";
  const Stopped s = stopWhen({"figure4", "--frames", "--fps", "240", "-o", out.string()}, dir / "stderr.txt",
                             [&] { return fs::exists(out / "frames" / "frame_00000.png"); }, sig);
  expectStopped(s, sig, "figure4");
  expectOnlyCompleteFiles(out);
  EXPECT_TRUE(fs::exists(out / "figure4.png"));
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_03000.png")) << "not stopped: every frame written";
  fs::remove_all(dir);
}

// figure4 with its video at 240 fps (or frames, without ffmpeg); the signal
// arrives once the motion has begun: a temporary video or the first frame.
void figure4Video(int sig, const std::string& tag) {
  const fs::path dir = test::tempDir("figure4_video_" + tag);
  const fs::path out = dir / "out";
  auto motion_begun = [&] {
    if (fs::exists(out / "frames" / "frame_00000.png")) return true;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec)) {
      if (e.path().filename().string().rfind("figure4.mp4.tmp", 0) == 0) return true;
    }
    return false;
  };
  const Stopped s = stopWhen({"figure4", "--fps", "240", "-o", out.string()}, dir / "stderr.txt", motion_begun, sig);
  expectStopped(s, sig, "figure4");
  expectOnlyCompleteFiles(out);
  EXPECT_TRUE(fs::exists(out / "figure4.png"));
  EXPECT_FALSE(fs::exists(out / "figure4.mp4"));
  fs::remove_all(dir);
}

// run with a 0.1 us replay step: some 40 million Box2D steps for
// figure4.json; the signal arrives once the plan and the exact check are
// written, during the replay.
void runReplay(int sig, const std::string& tag) {
  const fs::path dir = test::tempDir("run_" + tag);
  const fs::path out = dir / "out";
  const Stopped s = stopWhen({"run", test::sourcePath("scenarios/figure4.json"), "--dt", "1e-7", "-o", out.string(),
                              "--junit", (out / "junit.xml").string()},
                             dir / "stderr.txt", [&] { return fs::exists(out / "figure4.check.json"); }, sig);
  expectStopped(s, sig, "run");
  EXPECT_NE(s.err.find("0 of 1 scenarios finished"), std::string::npos) << s.err;
  EXPECT_EQ(expectOnlyCompleteFiles(out), 2);  // the plan and the check
  EXPECT_FALSE(fs::exists(out / "figure4.replay.json"));
  EXPECT_FALSE(fs::exists(out / "junit.xml"));
  fs::remove_all(dir);
}

TEST(CommandSignal, Figure4SigintDuringFrames) { figure4Frames(SIGINT, "int"); }
TEST(CommandSignal, Figure4SigtermDuringFrames) { figure4Frames(SIGTERM, "term"); }
TEST(CommandSignal, Figure4SigintDuringVideo) { figure4Video(SIGINT, "int"); }
TEST(CommandSignal, Figure4SigtermDuringVideo) { figure4Video(SIGTERM, "term"); }
TEST(CommandSignal, RunSigintDuringReplay) { runReplay(SIGINT, "int"); }
TEST(CommandSignal, RunSigtermDuringReplay) { runReplay(SIGTERM, "term"); }

}  // namespace
}  // namespace stplan
