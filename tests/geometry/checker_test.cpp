// The exact checker on hand-computed cases.
#include <gtest/gtest.h>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using test::scenario2d;
using test::traj;

const char* kStaticSquare = R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 1]}}])";

TEST(Checker, StraightThroughStaticSquareCollides) {
  const Scenario sc = io::parseScenario(scenario2d(kStaticSquare));
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.collision_free);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_NEAR(r.contacts[0].t, 4.0, 1e-6);
  EXPECT_EQ(r.contacts[0].id, "S");
  EXPECT_NEAR(r.contacts[0].position[0], 4.0, 1e-6);
  EXPECT_NEAR(r.contacts[0].depth, 1.0, 1e-9);
  EXPECT_NEAR(r.min_clearance, -1.0, 1e-9);
}

TEST(Checker, GrazingACornerIsValidForAPoint) {
  // The square [4,6] x [-1,1]; the path rises to (4, 1), runs along the top
  // edge and comes back down: it touches the boundary but never the interior.
  const Scenario sc = io::parseScenario(scenario2d(kStaticSquare));
  const CheckReport ok = checkTrajectory(sc, traj({{0, 0, 0}, {4, 4, 1}, {6, 6, 1}, {10, 10, 0}}));
  EXPECT_TRUE(ok.valid) << (ok.problems.empty() ? "" : ok.problems[0]);
  EXPECT_NEAR(ok.min_clearance, 0.0, 1e-12);
  // Cutting the corner from (4, 1) straight to the goal enters the square.
  EXPECT_FALSE(checkTrajectory(sc, traj({{0, 0, 0}, {4, 4, 1}, {10, 10, 0}})).collision_free);
}

TEST(Checker, DiagonalThroughASingleCornerIsValid) {
  // The line y = 7 - x meets the square [4,6] x [-1,1] only at its corner (6, 1).
  const Scenario sc = io::parseScenario(scenario2d(kStaticSquare, "", "[3, 4]", "[9, -2]"));
  const CheckReport r = checkTrajectory(sc, traj({{0, 3, 4}, {6, 9, -2}}));
  EXPECT_TRUE(r.valid);
  EXPECT_NEAR(r.min_clearance, 0.0, 1e-9);
  EXPECT_NEAR(r.min_clearance_t, 3.0, 1e-6);
}

TEST(Checker, DiscRobotNeedsItsRadius) {
  const Scenario sc = io::parseScenario(scenario2d(kStaticSquare, R"(, "radius": 0.5)", "[0, 1.4]", "[10, 1.4]"));
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 1.4}, {10, 10, 1.4}}));
  EXPECT_FALSE(r.collision_free);
  EXPECT_NEAR(r.min_clearance, -0.1, 1e-9);
  const Scenario sc2 = io::parseScenario(scenario2d(kStaticSquare, R"(, "radius": 0.5)", "[0, 1.6]", "[10, 1.6]"));
  const CheckReport r2 = checkTrajectory(sc2, traj({{0, 0, 1.6}, {10, 10, 1.6}}));
  EXPECT_TRUE(r2.valid);
  EXPECT_NEAR(r2.min_clearance, 0.1, 1e-9);
}

TEST(Checker, CrossingBetweenSampleInstantsIsCaught) {
  // A 0.2 m square at 25 m/s crosses the robot's line y = 0 at t = 2.75,
  // when the robot is at x = 2.75; the waypoints at t = 2.5 and t = 3 both see
  // it more than 6 m away, so any check of the waypoints alone misses it.
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "F",
      "shape": {"type": "box", "center": [2.75, -68.75], "half_extents": [0.1, 0.1]},
      "motion": [{"duration": 10.0, "velocity": [0, 25.0]}]}])"));
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {2.5, 2.5, 0}, {3, 3, 0}, {10, 10, 0}}));
  EXPECT_FALSE(r.collision_free);
  ASSERT_EQ(r.contacts.size(), 1u);
  // The square's top edge reaches y = 0 at t = 2.75 - 0.1/25, when the robot
  // (x = t) is already within the square's x-range [2.65, 2.85].
  EXPECT_NEAR(r.contacts[0].t, 2.75 - 0.1 / 25.0, 1e-9);
  // Waiting at x = 2 during [2, 3] lets it pass.
  const CheckReport wait = checkTrajectory(sc, traj({{0, 0, 0}, {2, 2, 0}, {3, 2, 0}, {11, 10, 0}}));
  EXPECT_TRUE(wait.valid) << (wait.problems.empty() ? "" : wait.problems[0]);
}

TEST(Checker, WaitingInPlaceWhileAnObstaclePasses) {
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "P",
      "shape": {"type": "box", "center": [5, -5], "half_extents": [1, 1]},
      "motion": [{"duration": 20, "velocity": [0, 1]}]}])"));
  // The box covers x in [4, 6] and passes y = 0 during t in (4, 6): the robot
  // waits at x = 3 (clearance 1) until t = 7, then crosses.
  const CheckReport wait = checkTrajectory(sc, traj({{0, 0, 0}, {3, 3, 0}, {7, 3, 0}, {14, 10, 0}}));
  EXPECT_TRUE(wait.valid) << (wait.problems.empty() ? "" : wait.problems[0]);
  const CheckReport rush = checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(rush.collision_free);
}

TEST(Checker, SpeedViolation) {
  const Scenario sc = io::parseScenario(scenario2d("[]"));
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {5, 10, 0}}));
  EXPECT_FALSE(r.speed_ok);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.collision_free);
  // Per-axis limit: a diagonal at 1 m/s per axis is fine, a Euclidean limit is not.
  const Scenario diag = io::parseScenario(scenario2d("[]", "", "[0, 0]", "[10, 10]"));
  EXPECT_TRUE(checkTrajectory(diag, traj({{0, 0, 0}, {10, 10, 10}})).speed_ok);
  const Scenario euclid = io::parseScenario(scenario2d("[]", R"(, "speed_norm": "2")", "[0, 0]", "[10, 10]"));
  EXPECT_FALSE(checkTrajectory(euclid, traj({{0, 0, 0}, {10, 10, 10}})).speed_ok);
  EXPECT_TRUE(checkTrajectory(euclid, traj({{0, 0, 0}, {14.15, 10, 10}})).speed_ok);
}

TEST(Checker, TimeRunningBackwardsIsInvalid) {
  const Scenario sc = io::parseScenario(scenario2d("[]"));
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {6, 5, 0}, {5, 5, 0}, {12, 10, 0}}));
  EXPECT_FALSE(r.time_ok);
  EXPECT_FALSE(r.valid);
}

TEST(Checker, WrongEndpoints) {
  const Scenario sc = io::parseScenario(scenario2d("[]"));
  const CheckReport start = checkTrajectory(sc, traj({{0, 1, 0}, {10, 10, 0}}));
  EXPECT_FALSE(start.starts_at_start);
  EXPECT_FALSE(start.valid);
  const CheckReport goal = checkTrajectory(sc, traj({{0, 0, 0}, {10, 9, 0}}));
  EXPECT_FALSE(goal.reaches_goal);
  EXPECT_FALSE(goal.valid);
  const CheckReport late = checkTrajectory(sc, traj({{1, 0, 0}, {11, 10, 0}}));
  EXPECT_FALSE(late.time_ok);
}

TEST(Checker, TouchingExactlyAtAVelocitySwitch) {
  // The box moves up until t = 5 (its top edge reaching y = 0 exactly then),
  // then back down. The robot passes x = 5 at t = 5: it touches the edge at
  // the switching instant only, which is valid; one centimetre more is not.
  const Scenario touch = io::parseScenario(scenario2d(R"([{"id": "W",
      "shape": {"type": "box", "center": [5, -6], "half_extents": [1, 1]},
      "motion": [{"duration": 5, "velocity": [0, 1]}, {"duration": 5, "velocity": [0, -1]}]}])"));
  const CheckReport r = checkTrajectory(touch, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems[0]);
  EXPECT_NEAR(r.min_clearance, 0.0, 1e-9);
  EXPECT_NEAR(r.min_clearance_t, 5.0, 1e-6);
  const Scenario deeper = io::parseScenario(scenario2d(R"([{"id": "W",
      "shape": {"type": "box", "center": [5, -5.99], "half_extents": [1, 1]},
      "motion": [{"duration": 5, "velocity": [0, 1]}, {"duration": 5, "velocity": [0, -1]}]}])"));
  const CheckReport r2 = checkTrajectory(deeper, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(r2.collision_free);
  ASSERT_EQ(r2.contacts.size(), 1u);  // one contact across the switch, not two
  EXPECT_NEAR(r2.contacts[0].depth, 0.01, 1e-9);
}

TEST(Checker, ObstaclePassingOverTheGoalAfterArrival) {
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "G",
      "shape": {"type": "box", "center": [10, -20], "half_extents": [1, 1]},
      "motion": [{"duration": 40, "velocity": [0, 1]}]}])"));
  // The box passes over the goal (10, 0) during t in (19, 21).
  const CheckReport early = checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(early.safe_at_goal);
  EXPECT_FALSE(early.valid);
  ASSERT_EQ(early.contacts.size(), 1u);
  EXPECT_NEAR(early.contacts[0].t, 19.0, 1e-6);
  const CheckReport late = checkTrajectory(sc, traj({{0, 0, 0}, {8, 8, 0}, {21.5, 8, 0}, {23.5, 10, 0}}));
  EXPECT_TRUE(late.valid) << (late.problems.empty() ? "" : late.problems[0]);
}

TEST(Checker, ObstacleMovingForEverPassesTheRestingRobot) {
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "R",
      "shape": {"type": "box", "center": [10, -100], "half_extents": [1, 1]},
      "motion": [{"velocity": [0, 1]}]}])"));
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(r.safe_at_goal);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_NEAR(r.contacts[0].t, 99.0, 1e-6);
}

TEST(Checker, ThreeDimensionalPointRobot) {
  const Scenario sc = io::parseScenario(R"({"format": "stplan-scenario/1",
    "workspace": {"min": [0, 0, 0], "max": [10, 10, 10]},
    "robot": {"start": [0, 5, 5], "goal": [10, 5, 5], "vmax": 1},
    "obstacles": [{"shape": {"type": "box", "center": [5, 5, 5], "half_extents": [1, 1, 1]}}]})");
  EXPECT_FALSE(checkTrajectory(sc, traj({{0, 0, 5, 5}, {10, 10, 5, 5}})).collision_free);
  const CheckReport over = checkTrajectory(sc, traj({{0, 0, 5, 5}, {4, 4, 5, 6}, {6, 6, 5, 6}, {10, 10, 5, 5}}));
  EXPECT_TRUE(over.valid) << (over.problems.empty() ? "" : over.problems[0]);
  EXPECT_NEAR(over.min_clearance, 0.0, 1e-9);
}

TEST(Checker, ToleranceBand) {
  // Running along the top edge of the square, pushed into it by half the
  // tolerance (touching) and by twice the tolerance (a collision).
  const double tol = CheckOptions{}.tolerance;
  auto along = [&](double y) {
    const std::string p = "[0, " + std::to_string(y) + "]";
    const std::string g = "[10, " + std::to_string(y) + "]";
    const Scenario sc = io::parseScenario(scenario2d(kStaticSquare, "", p, g));
    return checkTrajectory(sc, traj({{0, 0, y}, {10, 10, y}}));
  };
  EXPECT_TRUE(along(1.0 - tol / 2).collision_free);
  EXPECT_FALSE(along(1.0 - 2 * tol).collision_free);
  EXPECT_TRUE(along(1.0 + 2 * tol).collision_free);
}

}  // namespace
}  // namespace stplan::planner
