// Replay benchmark: a 14 s trajectory among 50 moving obstacles at 1 ms
// steps (target: under 50 ms per replay). Prints the median and the spread
// of several runs, steps per second and obstacle-steps per second, with one
// JSON line per run on request.
//
//   replay_bench [--runs N] [--obstacles N] [--dt S] [--no-cull] [--jsonl FILE]
//
// --no-cull keeps every obstacle in the Box2D world at every step (see
// ReplayOptions::cull): the figure for Box2D doing all the work.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "stplan/sim/replay.h"

using namespace stplan;
using planner::vec2;

namespace {


/// A 20 m x 20 m field of boxes and hexagons, each moving on 1 to 3 pieces
/// that end by t = 14 s, and a robot crossing it in 14 s on a zig-zag.
/// Seeded, so every run and machine replays the same scene.
struct Scene {
  planner::Scenario scenario;
  planner::Trajectory trajectory;
};

Scene makeScene(int obstacles, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  Scene s;
  planner::Scenario& sc = s.scenario;
  sc.name = "replay_bench";
  sc.workspace = {vec2(0, 0), vec2(20, 20)};
  sc.robot.start = vec2(1, 1);
  sc.robot.goal = vec2(19, 19);
  sc.robot.vmax = 3.0;
  sc.robot.speed_norm = planner::SpeedNorm::kTwo;
  sc.robot.radius = 0.2;
  for (int j = 0; j < obstacles; ++j) {
    const planner::VecX c = vec2(uniform(2, 18), uniform(2, 18));
    const double size = uniform(0.2, 0.8);
    std::vector<planner::VecX> hexagon;
    for (int k = 0; k < 6; ++k) {
      const double a = k * 3.14159265358979 / 3.0;
      hexagon.push_back(c + vec2(size * std::cos(a), size * std::sin(a)));
    }
    const bool box = j % 2 == 0;
    planner::Obstacle ob{"O" + std::to_string(j), box ? planner::ShapeKind::kBox : planner::ShapeKind::kPolygon,
                         box ? planner::ConvexPolytope::box(c, vec2(size, uniform(0.2, 0.8)))
                             : planner::ConvexPolytope::polygon(hexagon),
                         {}};
    const int pieces = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < pieces; ++k) {
      ob.motion.push_back({14.0 / pieces, vec2(uniform(-2, 2), uniform(-2, 2))});
    }
    sc.obstacles.push_back(ob);
  }
  // Zig-zag from start to goal, 14 s, 2.3 m/s at most.
  const int rows = 8;
  for (int i = 0; i <= rows; ++i) {
    const double f = static_cast<double>(i) / rows;
    const double side = (i % 2 ? 2.0 : -2.0) * (i > 0 && i < rows);
    s.trajectory.push_back({14.0 * f, vec2(1 + 18 * f + side, 1 + 18 * f - side)});
  }
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 15, obstacles = 50;
  double dt = 1e-3;
  std::string jsonl;
  bool cull = true;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--runs") && has_value) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--obstacles") && has_value) obstacles = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--dt") && has_value) dt = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--jsonl") && has_value) jsonl = argv[++i];
    else if (!std::strcmp(argv[i], "--no-cull")) cull = false;
    else {
      std::fprintf(stderr, "usage: replay_bench [--runs N] [--obstacles N] [--dt S] [--no-cull] [--jsonl FILE]\n");
      return 1;
    }
  }
  const Scene scene = makeScene(obstacles, 20240601);
  sim::ReplayOptions opt;
  opt.dt = dt;
  opt.cull = cull;
  std::ofstream log;
  if (!jsonl.empty()) log.open(jsonl);
  std::vector<double> ms;
  sim::ReplayReport last;
  for (int run = 0; run < runs; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    last = sim::replayTrajectory(scene.scenario, scene.trajectory, opt);
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (log) {
      log << "{\"bench\": \"replay\", \"run\": " << run << ", \"obstacles\": " << obstacles << ", \"dt\": " << dt
          << ", \"cull\": " << (cull ? "true" : "false") << ", \"steps\": " << last.steps << ", \"ms\": " << ms.back()
          << ", \"contacts\": " << last.contacts.size() << ", \"distance_queries\": " << last.distance_queries << ", \"sweeps\": " << last.sweeps << "}\n";
    }
  }
  const double med = median(ms);
  const double steps_per_s = last.steps / (med * 1e-3);
  std::printf("replay: %d obstacles, %.0f s of trajectory (replayed to t = %.3f s), dt = %g s, culling %s\n",
              obstacles, scene.trajectory.back().t, last.t_end, dt, cull ? "on" : "off");
  std::printf("  steps %ld, contacts %zu, min clearance %.4f m, b2Distance calls %ld, swept intervals %ld\n",
              last.steps, last.contacts.size(), last.min_clearance, last.distance_queries, last.sweeps);
  std::printf("  %d runs: median %.2f ms, min %.2f ms, max %.2f ms (target < 50 ms)\n", runs, med,
              *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()));
  std::printf("  %.0f steps/s, %.0f obstacle-steps/s (%.0f of them with the obstacle in the Box2D world)\n",
              steps_per_s, steps_per_s * obstacles, last.obstacle_steps / (med * 1e-3));
  return 0;
}
