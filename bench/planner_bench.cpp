// Planner benchmark: prints, per scenario family, the median and p95
// planning time, LPs solved, the median optimality gap (to the lower bound)
// and the share solved / infeasible / failed, with one JSON line per run on
// request (--jsonl FILE).
//
//   planner_bench [--runs N] [--suite paper|scaling|all] [--max-obstacles N]
//                 [--jsonl FILE] [--scenarios DIR]
//
// paper: figure4 at the three speeds and 10 m fields of 5-50
// moving squares with 2 pieces. scaling: 20 m fields of 10-200
// squares and convex polygons, 1-4 pieces, obstacles up to twice the robot's
// speed.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"

using namespace stplan;

namespace {

struct Row {
  std::string family;
  std::vector<double> ms;
  std::vector<double> cpu_ms;  // process CPU time: robust to other load on the machine
  std::vector<double> lps;
  std::vector<double> gaps;  // solved plans only
  int solved = 0, infeasible = 0, failed = 0, invalid = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

void run(Row& row, const planner::Scenario& sc, const planner::PlannerOptions& opt, std::ofstream* log) {
  const std::clock_t c0 = std::clock();
  const planner::Plan p = planner::plan(sc, opt);
  row.cpu_ms.push_back(1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  const double ms = p.stats.at("plan_seconds") * 1e3;
  row.ms.push_back(ms);
  row.lps.push_back(p.stats.count("lps_solved") ? p.stats.at("lps_solved") : 0.0);
  if (p.status == planner::PlanStatus::kSolved) {
    ++row.solved;
    if (p.stats.count("optimality_gap")) row.gaps.push_back(p.stats.at("optimality_gap"));
    if (!planner::checkTrajectory(planner::applyOverrides(sc, opt), p.trajectory).valid) ++row.invalid;
  } else if (p.status == planner::PlanStatus::kInfeasible) {
    ++row.infeasible;
  } else {
    ++row.failed;
  }
  if (log) {
    *log << "{\"family\": \"" << row.family << "\", \"scenario\": \"" << sc.name << "\", \"status\": \""
         << planner::toString(p.status) << "\", \"plan_ms\": " << ms << ", \"lps\": " << row.lps.back()
         << ", \"arrival\": " << p.arrivalTime() << "}\n";
  }
}

void print(const Row& r) {
  const double n = static_cast<double>(r.ms.size());
  std::printf("%-24s %5zu %10.3f %10.3f %10.3f %10.3f %9.0f %7.1f%% %8.1f%% %8.1f%% %7.1f%% %7d\n",
              r.family.c_str(), r.ms.size(), percentile(r.ms, 0.5), percentile(r.ms, 0.95),
              percentile(r.cpu_ms, 0.5), percentile(r.cpu_ms, 0.95), percentile(r.lps, 0.5),
              100.0 * percentile(r.gaps, 0.5), 100.0 * r.solved / n,
              100.0 * r.infeasible / n, 100.0 * r.failed / n, r.invalid);
}

// One row per obstacle count: `runs` fields seeded first_seed, first_seed + 1, ...
void fieldRows(const std::string& name, const std::string& suffix, fields::FieldOptions f,
            std::uint64_t first_seed, std::initializer_list<int> counts, int runs, int max_obstacles,
            std::ofstream* log) {
  for (int n : counts) {
    if (n > max_obstacles) break;
    Row row;
    row.family = name + " " + std::to_string(n) + suffix;
    f.obstacles = n;
    for (int i = 0; i < runs; ++i) {
      f.seed = first_seed + static_cast<std::uint64_t>(i);
      run(row, fields::generateField(f), {}, log);
    }
    print(row);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // As in the stplan executable: keep Clp's freed work areas in the process.
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  int runs = 50, max_obstacles = 1 << 30;
  std::string jsonl, suite = "all", scenarios = STPLAN_SOURCE_DIR "/scenarios";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--suite")) suite = argv[i + 1];
    else if (!std::strcmp(argv[i], "--max-obstacles")) max_obstacles = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--jsonl")) jsonl = argv[i + 1];
    else if (!std::strcmp(argv[i], "--scenarios")) scenarios = argv[i + 1];
  }
  std::ofstream log;
  if (!jsonl.empty()) log.open(jsonl);
  std::ofstream* logp = jsonl.empty() ? nullptr : &log;
  std::printf("%-24s %5s %10s %10s %10s %10s %9s %8s %9s %9s %8s %7s\n", "family", "runs", "median_ms",
              "p95_ms", "cpu_med_ms", "cpu_p95_ms", "lps_med", "gap_med", "solved", "infeas", "failed",
              "invalid");
  const bool paper = suite == "all" || suite == "paper", scaling = suite == "all" || suite == "scaling";

  {
    // Warm-up (page faults, the allocator's first growth), not measured: the
    // first row otherwise ran up to 60 % slow.
    fields::FieldOptions warm;
    warm.obstacles = 20;
    for (int i = 0; i < 5; ++i) planner::plan(fields::generateField(warm));
  }
  if (paper) {
    try {
      const planner::Scenario fig = io::readScenarioFile(scenarios + "/figure4.json");
      for (double v : {1.5, 1.0, 0.5}) {
        Row row;
        row.family = "figure4 v=" + std::to_string(v).substr(0, 3);
        planner::PlannerOptions opt;
        opt.vmax = v;
        for (int i = 0; i < runs; ++i) run(row, fig, opt, logp);
        print(row);
      }
    } catch (const io::InputError& e) {
      std::printf("(figure4 skipped: %s)\n", e.what());
    }
    fields::FieldOptions squares;  // paper: 10 m, moving squares, 2 pieces
    squares.max_pieces = 2;
    squares.workspace = 10.0;
    fieldRows("field", " x2 pieces", squares, 1000, {5, 10, 20, 50}, runs, max_obstacles, logp);
  }
  if (scaling) {
    fields::FieldOptions mixed;  // scaling: 20 m, squares and polygons, 1-4 pieces, up to 2x speed
    mixed.max_pieces = 4;
    mixed.polygons = true;
    mixed.speed_ratio = 2.0;
    mixed.workspace = 20.0;
    fieldRows("scaling", " x1-4 r2", mixed, 5000, {10, 20, 50, 100, 200}, runs, max_obstacles, logp);
  }
  return 0;
}
