// Obstacle poses follow the analytic motion without drift, steps land on
// every waypoint and motion switch, and culling obstacles out of the Box2D
// world changes no contact event.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "stplan/sim/replay.h"
#include "test_util.h"

namespace stplan::test {
namespace {

// Three obstacles with awkward switch times (not multiples of dt) and a
// long run, so integrating velocities would drift far beyond 1e-9.
const std::string kMovers = R"([
  {"id": "A", "shape": {"type": "box", "center": [3, 3], "half_extents": [0.4, 0.3]},
   "motion": [{"duration": 0.3333333, "velocity": [1.7, -0.3]}, {"duration": 2.71828, "velocity": [-0.9, 0.45]},
              {"duration": 1e-4, "velocity": [12, 12]}, {"velocity": [0.123456789, -0.0987654321]}]},
  {"id": "B", "shape": {"type": "polygon", "vertices": [[-2, -2], [-1, -2.5], [-0.5, -1], [-1.5, -0.7]]},
   "motion": [{"duration": 1.23456, "velocity": [0.5, 0.5]}, {"duration": 3.1, "velocity": [0, -0.77]}]},
  {"id": "C", "shape": {"type": "box", "center": [-8, 8], "half_extents": [0.5, 0.5]}}])";

TEST(ReplayPose, PosesEqualTheAnalyticMotionAtEveryStep) {
  const planner::Scenario sc = io::parseScenario(scenario2d(kMovers, "", "[0, 0]", "[0, 0]"));
  // Rests at the start for 20 s.
  const planner::Trajectory tr = traj({{0, 0, 0}, {7.77, 0, 0}, {20, 0, 0}});
  for (bool cull : {false, true}) {
    sim::ReplayOptions opt;
    opt.cull = cull;
    std::set<double> step_times;
    double worst = 0.0, worst_box2d = 0.0;
    long in_world = 0, steps = 0;
    const sim::ReplayReport r = sim::replayTrajectory(sc, tr, opt, [&](const sim::StepView& v) {
      step_times.insert(v.t);
      ++steps;
      for (std::size_t j = 0; j < sc.obstacles.size(); ++j) {
        const planner::VecX exact = sc.obstacles[j].offsetAt(v.t);
        worst = std::max(worst, (v.offsets[j] - exact).cwiseAbs().maxCoeff());
        if (!v.in_world[j]) continue;
        ++in_world;
        // Box2D holds floats: the analytic pose in its frame (origin at the
        // workspace centre, here 0), rounded once, never an accumulation.
        const planner::VecX world = sc.obstacles[j].body.centroid() + exact;
        for (int i = 0; i < 2; ++i) {
          const double held = v.box2d_offsets[j][i] + sc.obstacles[j].body.centroid()[i];
          EXPECT_EQ(static_cast<float>(held), static_cast<float>(world[i])) << "t " << v.t << " obstacle " << j;
          worst_box2d = std::max(worst_box2d, std::abs(held - world[i]) / std::max(1.0, std::abs(world[i])));
        }
      }
    });
    EXPECT_LE(worst, 1e-9) << "cull " << cull;
    EXPECT_LE(worst_box2d, std::ldexp(1.0, -24)) << "cull " << cull;  // half a float ulp
    EXPECT_EQ(steps, r.steps);
    if (!cull) { EXPECT_EQ(in_world, steps * 3); }
    if (cull) { EXPECT_LT(in_world, steps * 3); }
    // Every waypoint and motion switch inside the replay is a step time.
    for (double t : {0.3333333, 0.3333333 + 2.71828, 0.3333333 + 2.71828 + 1e-4, 1.23456, 1.23456 + 3.1, 7.77, 20.0}) {
      EXPECT_TRUE(step_times.count(t) || step_times.count(std::nextafter(t, 0.0)) ||
                  step_times.count(std::nextafter(t, 1e9)))
          << t;
    }
    // No step is longer than dt.
    double prev = -1.0;
    for (double t : step_times) {
      if (prev >= 0.0) { EXPECT_LE(t - prev, opt.dt * (1.0 + 1e-9)); }
      prev = t;
    }
  }
}

TEST(ReplayPose, CullingChangesNoEvent) {
  // Random fields with random robot paths: contacts, near misses, rests.
  std::mt19937_64 rng(7);
  std::size_t events = 0;
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int trial = 0; trial < 20; ++trial) {
    std::string obstacles = "[";
    for (int j = 0; j < 12; ++j) {
      obstacles += (j ? "," : "") + std::string(R"({"shape": {"type": "box", "center": [)") +
                   std::to_string(u(-8, 8)) + ", " + std::to_string(u(-8, 8)) + R"(], "half_extents": [)" +
                   std::to_string(u(0.1, 1)) + ", " + std::to_string(u(0.1, 1)) + R"(]}, "motion": [{"duration": )" +
                   std::to_string(u(0.5, 5)) + R"(, "velocity": [)" + std::to_string(u(-3, 3)) + ", " +
                   std::to_string(u(-3, 3)) + "]}]}";
    }
    obstacles += "]";
    const planner::Scenario sc = io::parseScenario(scenario2d(obstacles, R"(, "radius": 0.2, "vmax": 5)", "[-9, -9]", "[9, 9]"));
    planner::Trajectory tr = traj({{0, -9, -9}});
    for (int i = 1; i <= 5; ++i) tr.push_back({i * 1.5, test::vec({u(-9, 9), u(-9, 9)})});
    tr.push_back({9.0, test::vec({9, 9})});
    sim::ReplayOptions all, culled;
    all.cull = false;
    const sim::ReplayReport a = sim::replayTrajectory(sc, tr, all);
    const sim::ReplayReport b = sim::replayTrajectory(sc, tr, culled);
    ASSERT_EQ(a.events.size(), b.events.size()) << "trial " << trial;
    for (std::size_t k = 0; k < a.events.size(); ++k) {
      EXPECT_EQ(a.events[k].t, b.events[k].t);
      EXPECT_EQ(a.events[k].obstacle, b.events[k].obstacle);
      EXPECT_EQ(a.events[k].begin, b.events[k].begin);
    }
    EXPECT_EQ(a.min_clearance, b.min_clearance);
    EXPECT_LT(b.obstacle_steps, a.obstacle_steps);
    events += a.events.size();
  }
  EXPECT_GT(events, 20u);  // the fields do touch the robot
}

}  // namespace
}  // namespace stplan::test
