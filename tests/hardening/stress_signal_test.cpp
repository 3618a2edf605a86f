// SIGINT / SIGTERM during `stplan stress`: exit 130 / 143, one
// clear line on stderr, and the output folder holds only complete files:
// no temporary file of an atomic write is left behind and every .json file
// and every results.jsonl line parses. (tests/stress checks the contents of
// the partial summary; this checks the files as files.)
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace stplan {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t finishedLines(const fs::path& dir) {
  const std::string text = slurp(dir / "results.jsonl");
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

struct Stopped {
  int status = -1;
  std::string err;
};

/// Runs a long stress run, sends `sig` once `lines` scenarios have finished
/// (or at once when lines == 0), and returns the exit status and stderr.
Stopped stopStress(const fs::path& dir, int sig, std::size_t lines) {
  const fs::path err = dir / "stderr.txt";
  const fs::path out = dir / "out";
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
    ::execl(STPLAN_BINARY, STPLAN_BINARY, "stress", "--count", "100000", "--obstacles", "3..6", "--jobs", "2",
            "--no-png", "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && finishedLines(out) < lines) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, sig);
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  // Death by the signal itself (no handling) is -signal, never 128 + signal.
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw), slurp(err)};
}

void expectOnlyCompleteFiles(const fs::path& out) {
  ASSERT_TRUE(fs::is_directory(out));
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "left-over temporary file " << e.path();
    if (e.path().extension() == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(slurp(e.path()))) << e.path();
    } else if (e.path().extension() == ".jsonl") {
      std::istringstream lines(slurp(e.path()));
      for (std::string line; std::getline(lines, line);) {
        EXPECT_TRUE(nlohmann::json::accept(line)) << e.path() << ": " << line;
      }
    }
  }
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST(StressSignal, SigtermLeavesOnlyCompleteFiles) {
  const fs::path dir = test::tempDir("stress_sigterm");
  const Stopped s = stopStress(dir, SIGTERM, 2);
  EXPECT_EQ(s.status, 143) << s.err;
  EXPECT_NE(s.err.find("stopped by signal 15"), std::string::npos) << s.err;
  expectOnlyCompleteFiles(dir / "out");
  fs::remove_all(dir);
}

TEST(StressSignal, SigintLeavesOnlyCompleteFiles) {
  const fs::path dir = test::tempDir("stress_sigint");
  const Stopped s = stopStress(dir, SIGINT, 1);
  EXPECT_EQ(s.status, 130) << s.err;
  EXPECT_NE(s.err.find("stopped by signal 2"), std::string::npos) << s.err;
  expectOnlyCompleteFiles(dir / "out");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stplan
