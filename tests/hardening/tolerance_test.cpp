// Property tests at the checker's tolerance (CheckOptions::tolerance, the
// band [-tol, 0] of docs/checker.md): seeded random convex
// obstacles, moving or not, passed by point and disc robots whose relative
// motion runs parallel to an edge at a chosen signed clearance d. Moving
// the pass by +-2 tol away from or towards the obstacle flips the verdict
// only where d crosses -tol: d >= -tol + eps is valid, d <= -tol - eps
// collides, and the reported clearance is d.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

struct Case {
  Scenario scenario;
  VecX edge_mid, edge_dir, outward;  // at t = 0, in the obstacle's frame
  VecX obstacle_velocity;
  double edge_length = 0.0;
};

Case randomCase(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int k = 3 + static_cast<int>(u(rng) * 6);  // 3..8 vertices
  const double r = 1.0 + 2.0 * u(rng), phase = 2.0 * M_PI * u(rng);
  const double cx = -5.0 + 10.0 * u(rng), cy = -5.0 + 10.0 * u(rng);
  const double vx = -2.0 + 4.0 * u(rng), vy = -2.0 + 4.0 * u(rng);
  const double radius = u(rng) < 0.5 ? 0.0 : 0.5 * u(rng);
  std::string vs;
  std::vector<VecX> pts;
  for (int i = 0; i < k; ++i) {
    const double a = phase + 2.0 * M_PI * i / k;
    pts.push_back(test::vec({cx + r * std::cos(a), cy + r * std::sin(a)}));
    vs += (i ? "," : "") + std::string("[") + std::to_string(pts.back()[0]) + "," + std::to_string(pts.back()[1]) + "]";
  }
  // Written as text and read back, the vertices are what the file holds.
  Case c;
  c.scenario = io::parseScenario(R"({"format": "stplan-scenario/1",
      "workspace": {"min": [-1000, -1000], "max": [1000, 1000]},
      "robot": {"start": [0, 0], "goal": [0, 0], "vmax": 100, "radius": )" + std::to_string(radius) + R"(},
      "obstacles": [{"id": "P", "shape": {"type": "polygon", "vertices": [)" + vs + R"(]},
        "motion": [{"duration": 4, "velocity": [)" + std::to_string(vx) + "," + std::to_string(vy) + "]}]}]}");
  const auto& body = c.scenario.obstacles[0].body;
  const Face& f = body.faces()[static_cast<std::size_t>(u(rng) * k) % body.faces().size()];
  const VecX& a = body.vertices()[f.loop[0]];
  const VecX& b = body.vertices()[f.loop[1]];
  c.edge_mid = (a + b) / 2;
  c.edge_length = (b - a).norm();
  c.edge_dir = (b - a) / c.edge_length;
  c.outward = f.normal;
  c.obstacle_velocity = c.scenario.obstacles[0].motion[0].velocity;
  return c;
}

/// A robot trajectory whose motion relative to the obstacle runs along the
/// edge, at signed distance radius + d from its line, over the middle half
/// of the edge, during t in [1, 3]; then it leaves 50 m along the outward
/// normal by t = 4, when the obstacle stops, and rests there out of reach.
Trajectory pass(const Case& c, double d) {
  const double radius = c.scenario.robot.radius;
  const VecX base = c.edge_mid + c.outward * (radius + d);
  auto at = [&](double t, double s) -> VecX { return base + c.edge_dir * s + c.obstacle_velocity * t; };
  const double half = c.edge_length / 4;
  Trajectory tr;
  tr.push_back({1.0, at(1.0, -half)});
  tr.push_back({3.0, at(3.0, half)});
  // Leave along the normal, faster than the obstacle: clearance only grows.
  tr.push_back({4.0, at(4.0, half) + c.outward * 50.0});
  return tr;
}

/// The checker's verdict on collisions only (start and goal are not this test's business).
CheckReport verdict(Case c, const Trajectory& tr) {
  c.scenario.robot.start = tr.front().x;
  c.scenario.robot.goal = tr.back().x;
  c.scenario.robot.start_time = tr.front().t;
  return checkTrajectory(c.scenario, tr);
}

TEST(TolerancePropertyTest, VerdictFlipsOnlyInsideTheBand) {
  const double tol = CheckOptions{}.tolerance;
  const double eps = 0.05 * tol;  // rounding of positions of size ~10 m is ~1e-14 m
  std::mt19937_64 rng(20240601);
  for (int trial = 0; trial < 300; ++trial) {
    const Case c = randomCase(rng);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // A clearance d anywhere in [-3 tol, 3 tol], then moved by +-2 tol.
    const double d = (-3.0 + 6.0 * u(rng)) * tol;
    for (double moved : {d, d - 2 * tol, d + 2 * tol}) {
      const CheckReport r = verdict(c, pass(c, moved));
      SCOPED_TRACE("trial " + std::to_string(trial) + ", d = " + std::to_string(moved / tol) + " tol");
      EXPECT_TRUE(r.speed_ok && r.time_ok && r.workspace_ok);
      if (moved >= -tol + eps) { EXPECT_TRUE(r.collision_free) << "flagged outside the band"; }
      if (moved <= -tol - eps) { EXPECT_FALSE(r.collision_free) << "missed a collision deeper than the band"; }
      // The minimum clearance is the pass's clearance, to rounding.
      EXPECT_NEAR(r.min_clearance, moved, eps);
    }
  }
}

TEST(TolerancePropertyTest, MovingTowardsNeverHelpsAwayNeverHurts) {
  // Monotonicity along a sweep of d: once valid, every farther pass is valid.
  const double tol = CheckOptions{}.tolerance;
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const Case c = randomCase(rng);
    bool seen_valid = false;
    for (int i = -30; i <= 30; ++i) {
      const double d = i * 0.1 * tol;
      const bool ok = verdict(c, pass(c, d)).collision_free;
      EXPECT_FALSE(seen_valid && !ok) << "trial " << trial << ": collides at d = " << i * 0.1
                                      << " tol after a closer pass was valid";
      seen_valid = seen_valid || ok;
    }
    EXPECT_TRUE(seen_valid);
  }
}

}  // namespace
}  // namespace stplan::planner
