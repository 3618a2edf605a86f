// stress-merge at cluster scale: made-up shard folders (the test helper
// tests/stress/synthetic_shards.h; 1,000 folders holding 1,000,000 result
// lines by default, failures/ for the listed ones) merged by the stplan
// executable, several times. Prints one JSON line per merge (wall time, the
// merge process's peak RSS) and the medians, with the machine.
//
//   merge_bench [--shards N] [--count C] [--runs R] [--dir DIR] [--keep 1]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "synthetic_shards.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Merge {
  double seconds = 0;
  long max_rss_kib = 0;
  int status = -1;
};

Merge runMerge(const std::vector<std::string>& shards, const std::string& out) {
  std::vector<std::string> args{STPLAN_BINARY, "stress-merge"};
  args.insert(args.end(), shards.begin(), shards.end());
  args.insert(args.end(), {"-o", out});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int raw = 0;
  rusage usage{};
  ::wait4(pid, &raw, 0, &usage);
  Merge m;
  m.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  m.max_rss_kib = usage.ru_maxrss;  // KiB on Linux
  m.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return m;
}

long countLines(const fs::path& file) {
  std::ifstream in(file);
  long n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  int shards = 1000, runs = 5, keep = 0;
  long count = 1000000;
  std::string dir = (fs::temp_directory_path() / "stplan_merge_bench").string();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string opt = argv[i];
    if (opt == "--shards") shards = std::stoi(argv[i + 1]);
    else if (opt == "--count") count = std::stol(argv[i + 1]);
    else if (opt == "--runs") runs = std::stoi(argv[i + 1]);
    else if (opt == "--dir") dir = argv[i + 1];
    else if (opt == "--keep") keep = std::stoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "merge_bench: unknown option %s\n", opt.c_str());
      return 1;
    }
  }
  fs::remove_all(dir);
  const auto t0 = Clock::now();
  const std::vector<std::string> folders =
      stplan::test::writeSyntheticShards(dir, stplan::test::syntheticOptions(count), shards, true);
  const double made = std::chrono::duration<double>(Clock::now() - t0).count();
  double load[3] = {0, 0, 0};
  ::getloadavg(load, 3);
  std::printf("{\"machine\": \"%u cores, %s\", \"load_1min\": %.2f, \"shards\": %d, \"results\": %ld, "
              "\"make_seconds\": %.1f}\n",
              std::thread::hardware_concurrency(), cpuModel().c_str(), load[0], shards, count, made);
  std::fflush(stdout);  // before fork: not printed again by the merges

  std::vector<double> seconds, rss_mib;
  const std::string out = (fs::path(dir) / "all").string();
  for (int r = 0; r < runs; ++r) {
    fs::remove_all(out);
    const Merge m = runMerge(folders, out);
    const long lines = countLines(fs::path(out) / "results.jsonl");
    // The made-up run has a few collisions: exit 3, a finding.
    if (m.status != 3 || lines != count) {
      std::fprintf(stderr, "merge_bench: merge %d: exit %d, %ld lines of %ld\n", r, m.status, lines, count);
      return 1;
    }
    seconds.push_back(m.seconds);
    rss_mib.push_back(static_cast<double>(m.max_rss_kib) / 1024.0);
    std::printf("{\"run\": %d, \"merge_seconds\": %.2f, \"max_rss_mib\": %.1f}\n", r, m.seconds, rss_mib.back());
    std::fflush(stdout);
  }
  std::printf("{\"median_merge_seconds\": %.2f, \"median_max_rss_mib\": %.1f, \"limits\": \"60 s, 512 MiB\"}\n",
              median(seconds), median(rss_mib));
  std::fflush(stdout);
  if (!keep) fs::remove_all(dir);
  return median(seconds) < 60 && median(rss_mib) < 512 ? 0 : 2;
}
