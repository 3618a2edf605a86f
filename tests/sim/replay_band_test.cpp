// Both sides of the clearance band: Box2D's polygons carry a 0.01 m skin,
// so the replay reports a contact when the exact clearance falls below the
// band's threshold (0.01 m for a disc robot), and agrees with the exact
// checker everywhere outside [band.lower, band.upper].
#include <gtest/gtest.h>

#include <cmath>

#include "stplan/planner/checker.h"
#include "stplan/sim/replay.h"
#include "test_util.h"

namespace stplan::test {
namespace {

struct Verdicts {
  double exact_clearance;
  bool exact_collision_free;
  bool replay_collision_free;
  sim::ClearanceBand band;
};

// A box [4, 6] x [-1, 1]; the robot passes along its top edge at gap `gap`
// (kind 0), diagonally past its corner (6, 1) at gap `gap` (kind 1), or
// rests while the box slides past it at 3 m/s at gap `gap` (kind 2).
Verdicts pass(double radius, double gap, int kind) {
  const std::string r = ", \"radius\": " + std::to_string(radius) + ", \"vmax\": 4";
  const double y = 1.0 + radius + gap;
  if (kind == 2) {
    const std::string sc_json = scenario2d(
        R"([{"id": "S", "shape": {"type": "box", "center": [-5, 0], "half_extents": [1, 1]},
             "motion": [{"duration": 4, "velocity": [3, 0]}]}])",
        r, "[0, 0]", "[0, 0]");
    planner::Scenario sc = io::parseScenario(sc_json);
    sc.robot.start = sc.robot.goal = vec({2, y});
    const planner::Trajectory tr = traj({{0, 2, y}, {5, 2, y}});
    const planner::CheckReport exact = planner::checkTrajectory(sc, tr);
    const sim::ReplayReport replay = sim::replayTrajectory(sc, tr);
    return {exact.min_clearance, exact.collision_free, replay.collision_free, replay.band};
  }
  planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 1]}}])", r));
  planner::Trajectory tr;
  if (kind == 0) {
    tr = traj({{0, 0, 0}, {2, 2, y}, {10, 10, y}, {12, 10, 0}});
  } else {
    const double k = (radius + gap) / std::sqrt(2.0);  // closest point on the corner's diagonal
    const double cx = 6.0 + k, cy = 1.0 + k;
    tr = traj({{0, 0, 0}, {4, cx - 2, cy + 2}, {8, cx + 2, cy - 2}, {12, 10, 0}});
  }
  sc.robot.goal = tr.back().x;
  const planner::CheckReport exact = planner::checkTrajectory(sc, tr);
  const sim::ReplayReport replay = sim::replayTrajectory(sc, tr);
  EXPECT_TRUE(replay.speed_ok && exact.speed_ok);
  return {exact.min_clearance, exact.collision_free, replay.collision_free, replay.band};
}

TEST(ReplayBand, BandOfADiscRobot) {
  const sim::ClearanceBand band = sim::clearanceBand(0.3, 30.0);
  EXPECT_DOUBLE_EQ(band.threshold, sim::kPolygonSkin);
  EXPECT_LT(band.slack, 1e-4);
  EXPECT_DOUBLE_EQ(band.lower, -1e-6);
  EXPECT_DOUBLE_EQ(band.upper, band.threshold + band.slack);
  const sim::ClearanceBand point = sim::clearanceBand(0.0, 30.0);
  EXPECT_DOUBLE_EQ(point.threshold, sim::kPolygonSkin + sim::kPointRobotSensorRadius);
}

class BandSides : public ::testing::TestWithParam<std::tuple<double, int>> {};

TEST_P(BandSides, VerdictsOnBothSides) {
  const auto [radius, kind] = GetParam();
  const sim::ClearanceBand band = pass(radius, 0.05, kind).band;
  ASSERT_GT(band.slack, 0.0);

  // Above the band: both clean.
  const Verdicts above = pass(radius, band.threshold + 3.0 * band.slack, kind);
  EXPECT_GT(above.exact_clearance, band.upper);
  EXPECT_TRUE(above.exact_collision_free);
  EXPECT_TRUE(above.replay_collision_free);

  // Inside the band, under the skin: the exact checker passes it, the replay
  // reports the contact with the skin.
  for (double gap : {band.threshold - 3.0 * band.slack, 0.5 * band.threshold, 0.0, -0.5e-6}) {
    const Verdicts in = pass(radius, gap, kind);
    EXPECT_GE(in.exact_clearance, band.lower) << gap;
    EXPECT_LT(in.exact_clearance, band.upper) << gap;
    EXPECT_TRUE(in.exact_collision_free) << gap;
    EXPECT_FALSE(in.replay_collision_free) << gap;
  }

  // Below the band: both report the collision.
  for (double gap : {-3e-6, -1e-3, -0.05}) {
    const Verdicts below = pass(radius, gap, kind);
    EXPECT_LT(below.exact_clearance, band.lower) << gap;
    EXPECT_FALSE(below.exact_collision_free) << gap;
    EXPECT_FALSE(below.replay_collision_free) << gap;
  }
}

INSTANTIATE_TEST_SUITE_P(DiscAndPoint, BandSides,
                         ::testing::Combine(::testing::Values(0.3, 0.0), ::testing::Values(0, 1, 2)));

TEST(ReplayBand, PlansKeepingASafetyMarginAboveTheSkinComeOutClean) {
  // formats.md: a margin larger than the skin is how plans pass the replay.
  const Verdicts v = pass(0.2, 0.02, 0);
  EXPECT_TRUE(v.exact_collision_free);
  EXPECT_TRUE(v.replay_collision_free);
}

}  // namespace
}  // namespace stplan::test
