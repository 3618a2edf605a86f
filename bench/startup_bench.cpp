// Start-up cost of the stplan executable: wall time and peak memory of whole
// processes, as CI jobs that call `stplan plan` thousands of times see them.
//
//   startup_bench [--runs N]
//
// Runs `stplan --version` and `stplan plan scenarios/figure4.json -o FILE`
// N times each (after two untimed runs) and prints the median and p90 wall
// milliseconds and the median peak RSS (wait4's ru_maxrss).
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct Sample {
  double ms = 0;
  long rss_kb = 0;
};

Sample runOnce(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
    std::perror("posix_spawn");
    std::exit(1);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const auto t1 = std::chrono::steady_clock::now();
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "%s exited with status %d\n", args[1].c_str(), status);
    std::exit(1);
  }
  return {std::chrono::duration<double, std::milli>(t1 - t0).count(), usage.ru_maxrss};
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

void measure(const char* label, const std::vector<std::string>& args, int runs) {
  for (int i = 0; i < 2; ++i) runOnce(args);
  std::vector<double> ms, rss;
  for (int i = 0; i < runs; ++i) {
    const Sample s = runOnce(args);
    ms.push_back(s.ms);
    rss.push_back(static_cast<double>(s.rss_kb));
  }
  std::printf("%-28s %5d %10.2f %10.2f %10.1f\n", label, runs, percentile(ms, 0.5), percentile(ms, 0.9),
              percentile(rss, 0.5) / 1024.0);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 50;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::max(1, std::atoi(argv[i + 1]));
  }
  const std::string bin = STPLAN_BINARY;
  const std::string out = "/tmp/stplan_startup_bench_" + std::to_string(getpid()) + ".json";
  std::printf("%-28s %5s %10s %10s %10s\n", "command", "runs", "median_ms", "p90_ms", "rss_MiB");
  measure("stplan --version", {bin, "--version"}, runs);
  measure("stplan plan figure4.json", {bin, "plan", STPLAN_SOURCE_DIR "/scenarios/figure4.json", "-o", out}, runs);
  std::remove(out.c_str());
  return 0;
}
