// End-to-end runs of `stplan render`.
#include <gtest/gtest.h>

#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include "stplan/render/png.h"
#include "stplan/render/video.h"
#include "test_util.h"

namespace stplan::test {
namespace {

namespace fs = std::filesystem;

const char* kScenario = R"({"format": "stplan-scenario/1", "name": "cli-render",
  "workspace": {"min": [0, 0], "max": [10, 10]},
  "robot": {"start": [0, 5], "goal": [10, 5], "vmax": 1},
  "obstacles": [{"id": "S", "shape": {"type": "box", "center": [5, 5], "half_extents": [1, 1]},
                 "motion": [{"duration": 2, "velocity": [0, 1]}]}]})";
const char* kPlan = R"({"format": "stplan-plan/1", "status": "solved",
  "trajectory": [[0, 0, 5], [4, 4, 6], [6, 6, 6], [10, 10, 5]]})";

struct Files {
  fs::path dir, scenario, plan;
  explicit Files(const std::string& name) : dir(tempDir(name)), scenario(dir / "s.json"), plan(dir / "p.json") {
    writeText(scenario, kScenario);
    writeText(plan, kPlan);
  }
  ~Files() { fs::remove_all(dir); }
  std::string args() const { return "render " + scenario.string() + " " + plan.string(); }
};

std::size_t countFiles(const fs::path& dir) {
  if (!fs::exists(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(RenderCli, WritesOnePngPerTime) {
  const Files f("render_cli_times");
  const RunResult r = runStplan(f.args() + " --times 0,1,2.5 --size 200 -o " + (f.dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"t_0.000.png", "t_1.000.png", "t_2.500.png"}) {
    const render::Image img = render::readPng((f.dir / "out" / name).string());
    EXPECT_EQ(img.width, 200) << name;
    EXPECT_EQ(img.height, 200) << name;
  }
  EXPECT_EQ(countFiles(f.dir / "out"), 3u);
  EXPECT_NE(render::readPng((f.dir / "out" / "t_0.000.png").string()).pixels,
            render::readPng((f.dir / "out" / "t_2.500.png").string()).pixels);
}

TEST(RenderCli, BadInputIsOneErrorAndNoOutput) {
  const Files f("render_cli_bad");
  const std::string out = (f.dir / "out").string();
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {" --times 0 --size 5 -o " + out, "--size: must be an integer from 16 to 4096, not \"5\""},
      {" --times 0,-1 -o " + out, "--times: must be a number >= 0, not \"-1\""},
      {" --times 1,1 -o " + out, "--times: must not repeat a time, 1.000000 is given twice"},
      {" --times 0", "-o: required with --times"},
      {"", "nothing to render"},
      {" --frames " + out + " --fps 0", "--fps: must be an integer from 1 to 240, not \"0\""},
  };
  for (const Case& c : cases) {
    const RunResult r = runStplan(f.args() + c.args);
    EXPECT_EQ(r.status, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  // A scenario error names the field; a missing plan names the file.
  writeText(f.dir / "bad.json", R"({"format": "stplan-scenario/1", "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [0, 5], "goal": [10, 5], "vmax": -1}})");
  const RunResult bad = runStplan("render " + (f.dir / "bad.json").string() + " --times 0 -o " + out);
  EXPECT_EQ(bad.status, 1) << bad.output;
  EXPECT_NE(bad.output.find("robot.vmax"), std::string::npos) << bad.output;
  const RunResult missing = runStplan("render " + f.scenario.string() + " " + (f.dir / "nope.json").string() +
                                      " --times 0 -o " + out);
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_NE(missing.output.find("nope.json"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, VideoWithoutFfmpegIsAClearError) {
  const Files f("render_cli_noffmpeg");
  const std::string video = (f.dir / "v.mp4").string();
  // The binary by its absolute path, so the empty PATH only hides ffmpeg.
  const std::string cmd = "env PATH=/nonexistent-stplan " + std::string(STPLAN_BINARY) + " " + f.args() +
                          " --video " + video + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[512];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) output.append(buf, n);
  const int status = ::pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find("--video: ffmpeg is not installed"), std::string::npos) << output;
  EXPECT_NE(output.find("--frames DIR"), std::string::npos) << output;
  fs::remove(video);
  EXPECT_EQ(countFiles(f.dir), 2u);  // only the two inputs
}

TEST(RenderCli, FramesAndVideo) {
  const Files f("render_cli_motion");
  const RunResult frames = runStplan(f.args() + " --frames " + (f.dir / "frames").string() + " --fps 2 --size 64");
  ASSERT_EQ(frames.status, 0) << frames.output;
  EXPECT_EQ(countFiles(f.dir / "frames"), 21u);  // 0 to 10 s at 2 frames/s
  EXPECT_EQ(render::readPng((f.dir / "frames" / "frame_00020.png").string()).width, 64);
  if (render::findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const RunResult video = runStplan(f.args() + " --video " + (f.dir / "v.mp4").string() + " --fps 5 --size 96");
  ASSERT_EQ(video.status, 0) << video.output;
  EXPECT_NE(video.output.find("51 frames"), std::string::npos) << video.output;
  EXPECT_EQ(io::readFile((f.dir / "v.mp4").string()).substr(4, 4), "ftyp");
  const RunResult odd = runStplan(f.args() + " --video " + (f.dir / "w.mp4").string() + " --size 97");
  EXPECT_EQ(odd.status, 1);
  EXPECT_NE(odd.output.find("--size: must be even for --video"), std::string::npos) << odd.output;
}

/// Starts `stplan args` in a process group of its own with stdout and
/// stderr into `out`, or, with `tty_master`, stderr on a new terminal whose
/// master side is returned there.
pid_t startStplan(const std::vector<std::string>& args, const fs::path& out, int* tty_master = nullptr) {
  std::vector<char*> argv{const_cast<char*>(STPLAN_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int master = -1, slave = -1;
  if (tty_master && ::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);  // like a job started from a shell
    if (tty_master) {
      ::dup2(slave, STDERR_FILENO);
      if (!std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    } else if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(out.c_str(), "a", stderr)) {
      ::_exit(126);
    }
    ::execv(STPLAN_BINARY, argv.data());
    ::_exit(127);
  }
  if (tty_master) {
    ::close(slave);
    *tty_master = master;
  }
  return pid;
}

int exitStatus(int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw); }

// Ctrl-C at a terminal signals the whole foreground process group. The
// video is cut off cleanly: exit 130, one line, no temporary file, and no
// error of ffmpeg's (it runs in a group of its own and just sees its input end).
TEST(RenderCli, SigintDuringVideoStopsCleanly) {
  if (render::findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const Files f("render_cli_sigint");
  const fs::path out = f.dir / "out", log = f.dir / "log.txt";
  fs::create_directories(out);
  const pid_t pid = startStplan({"render", f.scenario.string(), f.plan.string(), "--video", (out / "v.mp4").string(),
                                 "--fps", "240", "--end", "600", "--size", "64"},
                                log);
  ASSERT_GT(pid, 0);
  auto tmp_exists = [&] {
    for (const auto& e : fs::directory_iterator(out)) {
      if (e.path().filename().string().rfind("v.mp4.tmp.", 0) == 0) return true;
    }
    return false;
  };
  int raw = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!tmp_exists() && std::chrono::steady_clock::now() < deadline && ::waitpid(pid, &raw, WNOHANG) == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(tmp_exists()) << io::readFile(log.string());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // well into the frames
  ::kill(-pid, SIGINT);
  ::waitpid(pid, &raw, 0);
  const std::string text = io::readFile(log.string());
  EXPECT_EQ(exitStatus(raw), 130) << "(negative: killed by the signal) " << text;
  EXPECT_NE(text.find("stplan render: stopped by signal 2; "), std::string::npos) << text;
  EXPECT_NE(text.find("frames done, no video written"), std::string::npos) << text;
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "one line only (no ffmpeg error): " << text;
  EXPECT_EQ(countFiles(out), 0u) << "no video and no temporary file";
}

// On a terminal, --frames and --video draw a progress bar on stderr; in a
// pipe (a log) they do not.
TEST(RenderCli, ProgressBarOnATerminalOnly) {
  const Files f("render_cli_progress");
  int master = -1;
  const pid_t pid = startStplan({"render", f.scenario.string(), f.plan.string(), "--frames",
                                 (f.dir / "frames").string(), "--fps", "5", "--size", "32"},
                                {}, &master);
  ASSERT_GT(pid, 0);
  std::string tty;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(master, buf, sizeof buf)) > 0) tty.append(buf, static_cast<std::size_t>(n));
  ::close(master);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  EXPECT_EQ(exitStatus(raw), 0) << tty;
  EXPECT_NE(tty.find("\r[##############################] 51/51 frames of " + (f.dir / "frames").string()),
            std::string::npos) << tty;
  const RunResult piped = runStplan(f.args() + " --frames " + (f.dir / "frames2").string() + " --fps 5 --size 32");
  EXPECT_EQ(piped.status, 0);
  EXPECT_EQ(piped.output.find("frames of"), std::string::npos) << piped.output;
}

}  // namespace
}  // namespace stplan::test
