// Render benchmark: an 800 x 800 frame of 50 moving obstacles (boxes and
// hexagons with their ids) and three robots with trails and a legend
// (target: under 20 ms per frame). Prints the median and the spread of
// several runs and frames per second; also the PNG encoding time.
//
//   render_bench [--runs N] [--obstacles N] [--size PX] [--samples N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <time.h>

#include "stplan/render/png.h"
#include "stplan/render/renderer.h"

using namespace stplan;
using planner::vec2;

namespace {


/// A 20 m x 20 m field; seeded, so every run and machine draws the same scene.
planner::Scenario makeScene(int obstacles, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  planner::Scenario s;
  s.name = "render_bench";
  s.workspace = {vec2(0, 0), vec2(20, 20)};
  s.robot.start = vec2(1, 1);
  s.robot.goal = vec2(19, 19);
  for (int j = 0; j < obstacles; ++j) {
    const planner::VecX c = vec2(uniform(2, 18), uniform(2, 18));
    const double size = uniform(0.3, 0.9);
    planner::Obstacle o{.id = std::to_string(j),
                        .kind = planner::ShapeKind::kBox,
                        .body = planner::ConvexPolytope::box(c, vec2(size, size)),
                        .motion = {}};
    if (j % 2) {
      std::vector<planner::VecX> hexagon;
      for (int k = 0; k < 6; ++k) {
        const double a = k * 3.14159265358979 / 3.0;
        hexagon.push_back(c + vec2(size * std::cos(a), size * std::sin(a)));
      }
      o.kind = planner::ShapeKind::kPolygon;
      o.body = planner::ConvexPolytope::polygon(hexagon);
    }
    o.motion.push_back({uniform(2, 8), vec2(uniform(-0.5, 0.5), uniform(-0.5, 0.5))});
    o.motion.push_back({uniform(2, 6), vec2(uniform(-0.5, 0.5), uniform(-0.5, 0.5))});
    s.obstacles.push_back(std::move(o));
  }
  return s;
}

std::vector<render::RobotTrack> makeRobots() {
  std::vector<render::RobotTrack> robots(3);
  const render::Rgba colors[] = {{0, 0, 0, 255}, {150, 150, 150, 255}, {0, 0, 0, 255}};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k <= 14; ++k) {
      const double t = k;
      robots[i].trajectory.push_back({t, vec2(1 + 18 * t / 14, 1 + 18 * t / 14 + (k % 2 ? 1.0 : -1.0) * (i + 1) * 0.3)});
    }
    robots[i].trajectory.front().x = vec2(1, 1);
    robots[i].color = colors[i];
    robots[i].label = "robot " + std::to_string(i + 1);
  }
  robots[2].marker = render::Marker::kCircle;
  return robots;
}

/// CPU time of the whole process (llvmpipe's threads included), ms: less
/// sensitive than wall-clock time to other programs sharing the cores.
double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 30, obstacles = 50, size = 800, samples = 4;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--obstacles")) obstacles = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--samples")) samples = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: render_bench [--runs N] [--obstacles N] [--size PX] [--samples N]\n");
      return 1;
    }
  }
  if (runs < 1 || obstacles < 0 || size < 16 || samples < 1) {
    std::fprintf(stderr, "render_bench: --runs, --size and --samples must be positive\n");
    return 1;
  }
  const planner::Scenario scenario = makeScene(obstacles, 20261214);
  const std::vector<render::RobotTrack> robots = makeRobots();
  render::Renderer renderer({.samples = samples});
  render::FrameStyle style;
  style.legend = true;
  using Clock = std::chrono::steady_clock;
  // The first frames compile llvmpipe's shaders: warm up before measuring.
  for (int i = 0; i < 3; ++i) renderer.render(scenario, robots, 7.0, {size, size}, style);
  std::vector<double> frame_ms, cpu_ms, png_ms;
  render::Image last;
  for (int i = 0; i < runs; ++i) {
    const double t = 14.0 * i / runs;
    const double cpu = processCpuMs();
    const auto a = Clock::now();
    last = renderer.render(scenario, robots, t, {size, size}, style);
    const auto b = Clock::now();
    cpu_ms.push_back(processCpuMs() - cpu);
    const std::string png = render::encodePng(last);
    const auto c = Clock::now();
    frame_ms.push_back(std::chrono::duration<double, std::milli>(b - a).count());
    png_ms.push_back(std::chrono::duration<double, std::milli>(c - b).count());
  }
  const double med = median(frame_ms);
  std::printf("render_bench: %dx%d px, %d obstacles, 3 robots, %d MSAA samples (%s)\n", size, size, obstacles,
              renderer.samples(), renderer.description().c_str());
  std::printf("frame: median %.2f ms, min %.2f ms, max %.2f ms over %d runs -> %.0f frames/s (target: < 20 ms)\n",
              med, *std::min_element(frame_ms.begin(), frame_ms.end()),
              *std::max_element(frame_ms.begin(), frame_ms.end()), runs, 1000.0 / med);
  std::printf("frame CPU time (all threads): median %.2f ms\n", median(cpu_ms));
  std::printf("png encoding: median %.2f ms\n", median(png_ms));
  return med < 20.0 ? 0 : 1;
}
