// Plan quality benchmark: how far the planner's min-time arrival is from the
// K-segment optimum that `--exact K` proves, how much of that the reported
// lower bound certifies, and how the planner does in static mazes and
// polygon grids with a few moving boxes.
//
//   quality_bench [--suite quality|maze|all] [--seeds N] [--first-seed S]
//                 [--exact-time S] [--plan-time S] [--timing-runs N]
//                 [--max-obstacles N] [--list 1]
//
// quality: 10 m fields of 5-20 boxes and convex polygons (0.6-2.2 m across),
// 1-3 motion pieces
// up to twice the robot's speed, about half of them never moving; point and
// disc (r = 0.2) robots, the per-axis and the Euclidean speed norm by seed
// parity. K = the plan's segments + 2; an optimum counts only where the
// MILP proved it (stats exact_proved) within --exact-time (wall s, 20);
// "beaten" counts the fields where the MILP found an earlier plan, proved
// optimal or not, and best_max is the worst arrival / the earlier of the two.
// maze: 10 x 10 to 20 x 20 static mazes (1 m cells, 0.1 m walls, some loops)
// and grids of random convex polygons (1 m cells), each with 5-10 moving
// boxes that patrol and then park; arrival against the static
// shortest-path bound (staticArrivalBound).
//
// Times are process CPU ms (std::clock), robust to other load on the
// machine; a plan that takes under a second is timed `--timing-runs` times
// and the median kept.
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include "lower_bound.h"
#include "search/static_bound.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"

using namespace stplan;
using planner::VecX;

namespace {

// splitmix64: the same numbers on every machine.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : s_(seed * 0x9E3779B97F4A7C15ull + 1) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }

 private:
  std::uint64_t s_;
};


double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

double worst(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

struct Timed {
  planner::Plan plan;
  double cpu_ms = 0.0;
};

// The plan and its CPU time (the median of `runs` when it is quick).
Timed timedPlan(const planner::Scenario& sc, const planner::PlannerOptions& opt, int runs) {
  Timed out;
  std::vector<double> ms;
  for (int i = 0; i < std::max(1, runs); ++i) {
    const std::clock_t c0 = std::clock();
    planner::Plan p = planner::plan(sc, opt);
    ms.push_back(1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    if (i == 0) out.plan = std::move(p);
    if (ms.front() > 1000.0) break;  // slow plans: one run is timing enough
  }
  out.cpu_ms = percentile(ms, 0.5);
  return out;
}

bool valid(const planner::Scenario& sc, const planner::Plan& p) {
  return planner::checkTrajectory(sc, p.trajectory).valid;
}

// ---- quality suite ---------------------------------------------------------

// A random field in which about half of the obstacles never move (at their
// time-0 position, kept off the goal as the generator keeps the resting ones).
planner::Scenario qualityField(std::uint64_t seed, int obstacles, double radius) {
  fields::FieldOptions f;
  // Another field (start, goal and all) for every count and robot.
  f.seed = seed * 1000 + static_cast<std::uint64_t>(obstacles) * 10 + (radius > 0.0 ? 1 : 0);
  f.obstacles = obstacles;
  f.max_pieces = 3;
  f.boxes = f.polygons = true;
  f.speed_ratio = 2.0;
  f.workspace = 10.0;
  f.min_size = 0.6;  // larger than the generator's default: static ones in the way
  f.max_size = 2.2;
  f.radius = radius;
  planner::Scenario sc = fields::generateField(f);
  Rng rng(f.seed);
  std::vector<planner::Obstacle> kept;
  for (planner::Obstacle& ob : sc.obstacles) {
    if (rng.uniform(0, 1) < 0.5) {
      ob.motion.clear();
      if (ob.body.signedDistance(sc.robot.goal) <= radius + 0.05) continue;
    }
    kept.push_back(std::move(ob));
  }
  sc.obstacles = std::move(kept);
  sc.robot.speed_norm = seed % 2 ? planner::SpeedNorm::kTwo : planner::SpeedNorm::kInf;
  sc.name = "quality-" + std::to_string(obstacles) + "-r" + std::to_string(radius).substr(0, 3) + "-seed" +
            std::to_string(seed);
  return sc;
}

struct QualityRow {
  std::string family;
  int fields = 0, solved = 0, invalid = 0, exact_solved = 0, proved = 0;
  int beaten = 0;  // the MILP found an earlier plan, proved optimal or not
  int unsound = 0;  // stats.lower_bound above a plan's arrival: a bug
  std::vector<double> ratio, gap, free_gap, cpu_ms, exact_ms;
  std::vector<double> best;  // arrival / the earlier of it and the MILP's plan, proved or not
};

void printQualityHeader() {
  std::printf("%-18s %6s %6s %6s %6s | %8s %8s %8s | %8s | %8s %8s | %8s %8s | %8s %8s %9s\n", "family", "fields",
              "solved", "proved", "beaten", "opt_med", "opt_p95", "opt_max", "best_max", "gap_med", "gap_p95",
              "free_med", "free_p95", "cpu_med", "cpu_p95", "exact_med");
}

void printQuality(const QualityRow& r) {
  auto pct = [](double v) { return 100.0 * (v - 1.0); };
  std::printf("%-18s %6d %6d %6d %6d | %7.2f%% %7.2f%% %7.2f%% | %7.2f%% | %7.1f%% %7.1f%% | %7.1f%% %7.1f%% | "
              "%8.1f %8.1f %9.0f\n",
              r.family.c_str(), r.fields, r.solved, r.proved, r.beaten, pct(percentile(r.ratio, 0.5)),
              pct(percentile(r.ratio, 0.95)), pct(worst(r.ratio)), pct(worst(r.best)),
              100.0 * percentile(r.gap, 0.5), 100.0 * percentile(r.gap, 0.95), 100.0 * percentile(r.free_gap, 0.5),
              100.0 * percentile(r.free_gap, 0.95), percentile(r.cpu_ms, 0.5), percentile(r.cpu_ms, 0.95),
              percentile(r.exact_ms, 0.5));
  if (r.invalid) std::printf("  %d INVALID plans\n", r.invalid);
  if (r.unsound) std::printf("  %d LOWER BOUNDS ABOVE A PLAN'S ARRIVAL\n", r.unsound);
}

void add(QualityRow& to, const QualityRow& r) {
  to.fields += r.fields;
  to.solved += r.solved;
  to.invalid += r.invalid;
  to.exact_solved += r.exact_solved;
  to.proved += r.proved;
  to.beaten += r.beaten;
  to.unsound += r.unsound;
  for (auto [a, b] : {std::pair{&to.ratio, &r.ratio}, {&to.best, &r.best}, {&to.gap, &r.gap},
                      {&to.free_gap, &r.free_gap}, {&to.cpu_ms, &r.cpu_ms}, {&to.exact_ms, &r.exact_ms}}) {
    a->insert(a->end(), b->begin(), b->end());
  }
}

struct Settings {
  int seeds = 5;
  std::uint64_t first_seed = 1;
  double exact_time = 20.0;
  double plan_time = 10.0;
  int timing_runs = 3;
  int max_obstacles = 1 << 30;
  bool list = false;
};

void qualitySuite(const Settings& s) {
  std::printf("== quality: arrival / proved K-segment optimum - 1 (opt_*), arrival / stats.lower_bound - 1\n"
              "   (gap_*), the same with the free-space bound alone (free_*), CPU ms to the plan (cpu_*; the\n"
              "   planner returns its first plan) and of --exact K; beaten: the MILP found an earlier plan\n");
  printQualityHeader();
  QualityRow all;
  all.family = "all";
  for (double radius : {0.0, 0.2}) {
    for (int n : {5, 10, 15, 20}) {
      if (n > s.max_obstacles) break;
      QualityRow row;
      row.family = (radius > 0 ? "disc " : "point ") + std::to_string(n);
      for (int i = 0; i < s.seeds; ++i) {
        const planner::Scenario sc = qualityField(s.first_seed + static_cast<std::uint64_t>(i), n, radius);
        ++row.fields;
        planner::PlannerOptions opt;
        opt.time_limit_s = s.plan_time;
        const Timed t = timedPlan(sc, opt, s.timing_runs);
        if (t.plan.status != planner::PlanStatus::kSolved) {
          if (s.list) std::printf("  %s: %s (%s)\n", sc.name.c_str(), planner::toString(t.plan.status),
                                  t.plan.reason.c_str());
          continue;
        }
        ++row.solved;
        if (!valid(sc, t.plan)) ++row.invalid;
        row.cpu_ms.push_back(t.cpu_ms);
        const double arrival = t.plan.arrivalTime();
        if (t.plan.stats.at("lower_bound") > arrival + 1e-9) ++row.unsound;
        row.gap.push_back(arrival / t.plan.stats.at("lower_bound") - 1.0);
        row.free_gap.push_back(arrival / planner::internal::freeSpaceLowerBound(sc) - 1.0);
        planner::PlannerOptions ex;
        ex.exact_segments = static_cast<int>(t.plan.trajectory.size()) - 1 + 2;
        ex.time_limit_s = s.exact_time;
        const std::clock_t c0 = std::clock();
        const planner::Plan e = planner::plan(sc, ex);
        row.exact_ms.push_back(1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
        const bool proved = e.status == planner::PlanStatus::kSolved && e.stats.at("exact_proved") == 1.0;
        row.best.push_back(e.status == planner::PlanStatus::kSolved ? arrival / std::min(arrival, e.arrivalTime())
                                                                     : 1.0);
        if (e.status == planner::PlanStatus::kSolved) {
          ++row.exact_solved;
          if (t.plan.stats.at("lower_bound") > e.arrivalTime() + 1e-9) ++row.unsound;
          if (e.arrivalTime() < arrival * (1.0 - 1e-6)) ++row.beaten;
        }
        if (proved) {
          ++row.proved;
          row.ratio.push_back(arrival / e.arrivalTime());
        }
        if (s.list) {
          std::printf("  %s: arrival %.6f, K=%d %s %.6f, lower bound %.6f, cpu %.1f ms\n", sc.name.c_str(),
                      arrival, ex.exact_segments, proved ? "optimum" : "not proved", e.arrivalTime(),
                      t.plan.stats.at("lower_bound"), t.cpu_ms);
        }
      }
      printQuality(row);
      add(all, row);
    }
  }
  printQuality(all);
}

// ---- maze-and-grid suite ----------------------------------------------------

planner::Obstacle box(const std::string& id, double cx, double cy, double hx, double hy) {
  return planner::Obstacle{id, planner::ShapeKind::kBox, planner::ConvexPolytope::box(planner::vec2(cx, cy), planner::vec2(hx, hy)), {}};
}

// 5-10 boxes (0.3-0.4 m) that start at the given points, patrol back and
// forth along x or y at up to twice the robot's speed, and park where they
// started (so never on the start or the goal, which no point is).
void addPatrols(planner::Scenario& sc, Rng& rng, const std::vector<VecX>& spots) {
  const int count = rng.integer(5, 10);
  for (int k = 0; k < count && !spots.empty(); ++k) {
    const VecX& at = spots[rng.integer(0, static_cast<int>(spots.size()) - 1)];
    const double half = rng.uniform(0.15, 0.2);
    planner::Obstacle ob = box("patrol" + std::to_string(k), at[0], at[1], half, half);
    const double speed = rng.uniform(0.5, 2.0) * sc.robot.vmax;
    const VecX v = rng.integer(0, 1) ? planner::vec2(speed, 0) : planner::vec2(0, speed);
    const double d = rng.uniform(0.5, 2.0);
    for (int rounds = rng.integer(1, 3); rounds > 0; --rounds) {
      ob.motion.push_back({d, v});
      ob.motion.push_back({2 * d, -v});
      ob.motion.push_back({d, v});
    }
    sc.obstacles.push_back(std::move(ob));
  }
}

planner::Scenario baseScenario(const std::string& name, int n, std::uint64_t seed) {
  planner::Scenario sc;
  sc.name = name;
  sc.workspace.min = planner::vec2(0, 0);
  sc.workspace.max = planner::vec2(n, n);
  sc.robot.start = planner::vec2(0.5, 0.5);
  sc.robot.goal = planner::vec2(n - 0.5, n - 0.5);
  sc.robot.vmax = 1.0;
  sc.robot.radius = seed % 2 ? 0.1 : 0.0;
  sc.robot.speed_norm = (seed / 2) % 2 ? planner::SpeedNorm::kTwo : planner::SpeedNorm::kInf;
  return sc;
}

// An n x n maze of 1 m cells: a random depth-first spanning tree, then a
// tenth of the walls left removed too (loops); 0.1 m walls, collinear runs
// merged into one box, the workspace's border the outer wall.
planner::Scenario maze(int n, std::uint64_t seed) {
  planner::Scenario sc = baseScenario("maze-" + std::to_string(n) + "-seed" + std::to_string(seed), n, seed);
  Rng rng(seed * 7919 + static_cast<std::uint64_t>(n));
  // east[i][j]: wall between (i, j) and (i + 1, j); north[i][j]: (i, j)-(i, j + 1).
  std::vector<std::vector<char>> east(n, std::vector<char>(n, 1)), north(n, std::vector<char>(n, 1));
  std::vector<char> seen(n * n, 0);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0] = 1;
  while (!stack.empty()) {
    auto [i, j] = stack.back();
    std::vector<int> dirs;
    const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
    for (int d = 0; d < 4; ++d) {
      const int a = i + di[d], b = j + dj[d];
      if (a >= 0 && a < n && b >= 0 && b < n && !seen[a * n + b]) dirs.push_back(d);
    }
    if (dirs.empty()) {
      stack.pop_back();
      continue;
    }
    const int d = dirs[rng.integer(0, static_cast<int>(dirs.size()) - 1)];
    const int a = i + di[d], b = j + dj[d];
    if (d == 0) east[i][j] = 0;
    if (d == 1) east[a][b] = 0;
    if (d == 2) north[i][j] = 0;
    if (d == 3) north[a][b] = 0;
    seen[a * n + b] = 1;
    stack.push_back({a, b});
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (rng.uniform(0, 1) < 0.1) east[i][j] = 0;
      if (rng.uniform(0, 1) < 0.1) north[i][j] = 0;
    }
  }
  const double t = 0.05;  // half thickness
  int id = 0;
  for (int k = 0; k + 1 < n; ++k) {
    for (int axis = 0; axis < 2; ++axis) {  // 0: x = k + 1, runs in y; 1: y = k + 1, runs in x
      for (int j = 0; j < n;) {
        if (!(axis == 0 ? east[k][j] : north[j][k])) {
          ++j;
          continue;
        }
        int e = j;
        while (e < n && (axis == 0 ? east[k][e] : north[e][k])) ++e;
        const double mid = 0.5 * (j + e), half = 0.5 * (e - j) + t;
        sc.obstacles.push_back(axis == 0 ? box("wall" + std::to_string(id++), k + 1, mid, t, half)
                                         : box("wall" + std::to_string(id++), mid, k + 1, half, t));
        j = e;
      }
    }
  }
  std::vector<VecX> spots;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if ((i > 1 || j > 1) && (i < n - 2 || j < n - 2)) spots.push_back(planner::vec2(i + 0.5, j + 0.5));
  addPatrols(sc, rng, spots);
  return sc;
}

// A random convex polygon (3-8 vertices on a circle of the given diameter).
planner::ConvexPolytope polygon(Rng& rng, double cx, double cy, double diameter) {
  const int k = rng.integer(3, 8);
  const double phase = rng.uniform(0, 2 * std::numbers::pi);
  std::vector<VecX> v;
  for (int i = 0; i < k; ++i) {
    const double a = phase + 2 * std::numbers::pi * (i + rng.uniform(-0.2, 0.2)) / k;
    v.push_back(planner::vec2(cx + 0.5 * diameter * std::cos(a), cy + 0.5 * diameter * std::sin(a)));
  }
  return planner::ConvexPolytope::polygon(v);
}

// An n x n grid of 1 m cells, each but the start's and goal's holding a
// random convex polygon (0.5-0.75 m across, centre jittered) with
// probability 0.85; the patrols start at the cell corners, between them.
planner::Scenario polygonGrid(int n, std::uint64_t seed) {
  planner::Scenario sc = baseScenario("grid-" + std::to_string(n) + "-seed" + std::to_string(seed), n, seed);
  Rng rng(seed * 104729 + static_cast<std::uint64_t>(n));
  int id = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if ((i == 0 && j == 0) || (i == n - 1 && j == n - 1) || rng.uniform(0, 1) > 0.85) continue;
      const double cx = i + 0.5 + rng.uniform(-0.1, 0.1), cy = j + 0.5 + rng.uniform(-0.1, 0.1);
      sc.obstacles.push_back({"poly" + std::to_string(id++), planner::ShapeKind::kPolygon,
                              polygon(rng, cx, cy, rng.uniform(0.5, 0.75)), {}});
    }
  }
  std::vector<VecX> spots;
  for (int i = 1; i < n; ++i)
    for (int j = 1; j < n; ++j) spots.push_back(planner::vec2(i, j));
  addPatrols(sc, rng, spots);
  return sc;
}

struct MazeRow {
  std::string family;
  int instances = 0, solved = 0, invalid = 0, within_1s = 0;
  int unsound = 0;  // the static bound above a plan's arrival: a bug
  std::vector<double> cpu_ms, ratio, bound_ms;
};

void printMaze(const MazeRow& r) {
  auto pct = [](double v) { return 100.0 * (v - 1.0); };
  std::printf("%-14s %9d %6d %9d | %8.1f %9.1f | %8.2f%% %8.2f%% | %8.1f %8.1f\n", r.family.c_str(), r.instances,
              r.solved, r.within_1s, percentile(r.cpu_ms, 0.5), worst(r.cpu_ms), pct(percentile(r.ratio, 0.5)),
              pct(worst(r.ratio)), percentile(r.bound_ms, 0.5), worst(r.bound_ms));
  if (r.invalid) std::printf("  %d INVALID plans\n", r.invalid);
  if (r.unsound) std::printf("  %d STATIC BOUNDS ABOVE A PLAN'S ARRIVAL\n", r.unsound);
}

void mazeSuite(const Settings& s) {
  std::printf("== maze and grid: solved, CPU ms per plan (unsolved ones too), arrival / static\n"
              "   shortest-path bound - 1 (solved ones), CPU ms of that bound alone (bound_*)\n");
  std::printf("%-14s %9s %6s %9s | %8s %9s | %9s %9s | %8s %8s\n", "family", "instances", "solved", "within_1s",
              "cpu_med", "cpu_max", "stat_med", "stat_max", "bound_med", "bound_max");
  MazeRow all;
  all.family = "all";
  for (int kind = 0; kind < 2; ++kind) {
    for (int n : {10, 15, 20}) {
      MazeRow row;
      row.family = (kind == 0 ? "maze " : "grid ") + std::to_string(n);
      for (int i = 0; i < s.seeds; ++i) {
        const std::uint64_t seed = s.first_seed + static_cast<std::uint64_t>(i);
        const planner::Scenario sc = kind == 0 ? maze(n, seed) : polygonGrid(n, seed);
        ++row.instances;
        planner::PlannerOptions opt;
        opt.time_limit_s = s.plan_time;
        const Timed t = timedPlan(sc, opt, s.timing_runs);
        row.cpu_ms.push_back(t.cpu_ms);
        const std::clock_t c0 = std::clock();
        const std::optional<double> bound = planner::internal::staticArrivalBound(sc);
        row.bound_ms.push_back(1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
        if (t.plan.status == planner::PlanStatus::kSolved) {
          ++row.solved;
          if (t.cpu_ms <= 1000.0) ++row.within_1s;
          if (!valid(sc, t.plan)) ++row.invalid;
          if (bound) row.ratio.push_back(t.plan.arrivalTime() / *bound);
          if (bound && *bound > t.plan.arrivalTime() + 1e-9) ++row.unsound;
        }
        if (s.list) {
          std::printf("  %s (%zu obstacles): %s, arrival %.6f, static bound %.6f, cpu %.1f ms%s%s\n",
                      sc.name.c_str(), sc.obstacles.size(), planner::toString(t.plan.status),
                      t.plan.arrivalTime(), bound.value_or(NAN), t.cpu_ms, t.plan.reason.empty() ? "" : ": ",
                      t.plan.reason.c_str());
        }
      }
      printMaze(row);
      all.instances += row.instances;
      all.solved += row.solved;
      all.invalid += row.invalid;
      all.within_1s += row.within_1s;
      all.unsound += row.unsound;
      all.cpu_ms.insert(all.cpu_ms.end(), row.cpu_ms.begin(), row.cpu_ms.end());
      all.ratio.insert(all.ratio.end(), row.ratio.begin(), row.ratio.end());
      all.bound_ms.insert(all.bound_ms.end(), row.bound_ms.begin(), row.bound_ms.end());
    }
  }
  printMaze(all);
}

}  // namespace

int main(int argc, char** argv) {
  // As in the stplan executable: keep Clp's freed work areas in the process.
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_MMAP_THRESHOLD, 16 << 20);
  Settings s;
  std::string suite = "all";
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--suite")) suite = argv[i + 1];
    else if (!std::strcmp(argv[i], "--seeds")) s.seeds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--first-seed")) s.first_seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--exact-time")) s.exact_time = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--plan-time")) s.plan_time = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--timing-runs")) s.timing_runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--max-obstacles")) s.max_obstacles = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--list")) s.list = std::atoi(argv[i + 1]) != 0;
  }
  {
    // Warm-up (page faults, the allocator's first growth), not measured.
    fields::FieldOptions warm;
    warm.obstacles = 20;
    for (int i = 0; i < 5; ++i) planner::plan(fields::generateField(warm));
  }
  if (suite == "all" || suite == "quality") qualitySuite(s);
  if (suite == "all" || suite == "maze") mazeSuite(s);
  return 0;
}
