// The replay catches contacts: with the robot's sensor against kinematic
// obstacles, between steps, and while resting at the goal.
#include <gtest/gtest.h>

#include <cmath>

#include "stplan/planner/checker.h"
#include "stplan/sim/replay.h"
#include "test_util.h"

namespace stplan::test {
namespace {

using sim::ContactSource;
using sim::ReplayOptions;
using sim::replayTrajectory;

const std::string kBox = R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 1]}}])";

TEST(ReplayContact, DeliberatelyCollidingTrajectoryIsCaughtBySensor) {
  // Straight through a static box: the robot body must be dynamic for
  // Box2D to create the contact at all.
  const planner::Scenario sc = io::parseScenario(scenario2d(kBox, R"(, "radius": 0.25)"));
  const planner::Trajectory tr = traj({{0, 0, 0}, {10, 10, 0}});
  ReplayOptions opt;
  opt.sweep = false;  // the sensor alone must see it
  const sim::ReplayReport r = replayTrajectory(sc, tr, opt);
  EXPECT_FALSE(r.collision_free);
  EXPECT_FALSE(r.valid);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_EQ(r.contacts[0].id, "S");
  EXPECT_EQ(r.contacts[0].source, ContactSource::kSensor);
  // The sensor touches the skin 0.01 m before the disc touches the box.
  const double t_touch = 4.0 - 0.25 - sim::kPolygonSkin;
  EXPECT_GE(r.contacts[0].t, t_touch - 1e-6);
  EXPECT_LE(r.contacts[0].t, t_touch + opt.dt + 1e-9);
  EXPECT_NEAR(r.contacts[0].position[0], r.contacts[0].t, 1e-9);
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_FALSE(r.events[1].begin);
  EXPECT_NEAR(r.events[1].t, 6.0 + 0.25 + sim::kPolygonSkin, opt.dt + 1e-6);
  EXPECT_NEAR(r.min_clearance, -1.25, 1e-5);  // robot centre on the box centre
  EXPECT_NEAR(r.min_clearance_t, 5.0, 1e-9);
}

TEST(ReplayContact, MovingKinematicObstacleHitsRestingRobot) {
  // The obstacle does the moving: kinematic against the dynamic robot.
  const planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "M", "shape": {"type": "box", "center": [5, 8], "half_extents": [0.5, 0.5]},
           "motion": [{"duration": 10, "velocity": [0, -1]}]}])",
      "", "[5, 0]", "[5, 0]"));
  const planner::Trajectory tr = traj({{0, 5, 0}});
  ReplayOptions opt;
  opt.sweep = false;
  const sim::ReplayReport r = replayTrajectory(sc, tr, opt);
  ASSERT_FALSE(r.contacts.empty());
  EXPECT_EQ(r.contacts[0].source, ContactSource::kSensor);
  EXPECT_NEAR(r.contacts[0].t, 7.5 - sim::kPolygonSkin - sim::kPointRobotSensorRadius, opt.dt + 1e-6);
  EXPECT_FALSE(r.safe_at_goal);
  EXPECT_NEAR(r.t_end, 10.0, 1e-12);  // the obstacle rests from t = 10 on
}

TEST(ReplayContact, CleanTrajectoryAroundTheBox) {
  const planner::Scenario sc = io::parseScenario(scenario2d(kBox, R"(, "radius": 0.25)"));
  const planner::Trajectory tr = traj({{0, 0, 0}, {4, 4, 1.5}, {6, 6, 1.5}, {10, 10, 0}});
  const sim::ReplayReport r = replayTrajectory(sc, tr);
  EXPECT_TRUE(r.collision_free);
  EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems[0]);
  EXPECT_NEAR(r.min_clearance, planner::checkTrajectory(sc, tr).min_clearance, 1e-5);
  EXPECT_EQ(r.steps, 10001);
  EXPECT_EQ(r.sweep_contacts, 0);
}

// A 0.2 m box at 50 m/s crosses a point robot resting at the origin. At
// dt = 1/60 s it moves 0.83 m per step, so the sensor sees it only when a
// step happens to land on the 0.2 m crossing.
planner::Scenario fastCrossing(double y_start) {
  return io::parseScenario(scenario2d(
      R"([{"id": "F", "shape": {"type": "box", "center": [-15, )" + std::to_string(y_start) +
          R"(], "half_extents": [0.1, 0.1]}, "motion": [{"velocity": [50, 0]}]}])",
      "", "[0, 0]", "[0, 0]"));
}

TEST(ReplayContact, FastObstacleIsNeverMissed) {
  int seen_by_sensor_alone = 0;
  const int trials = 100;
  for (int i = 0; i < trials; ++i) {
    // Different phases of the crossing against the step grid.
    planner::Scenario sc = fastCrossing(0.0);
    const double shift = i * (50.0 / 60.0) / trials;
    sc.obstacles[0].body = sc.obstacles[0].body.translated(test::vec({shift, 0.0}));
    // Waits at the goal until t = 1, so the steps are exactly k / 60 s.
    const planner::Trajectory tr = traj({{0, 0, 0}, {1, 0, 0}});
    ReplayOptions opt;
    opt.dt = 1.0 / 60.0;
    const sim::ReplayReport r = replayTrajectory(sc, tr, opt);
    ASSERT_FALSE(r.collision_free) << "trial " << i;
    ASSERT_EQ(r.contacts.size(), 1u);
    // Enters the skin 0.1 + 0.01 + 1e-4 m before its centre reaches x = 0.
    const double t_centre = (15.0 - shift) / 50.0;
    const double t_enter = t_centre - (0.1 + sim::kPolygonSkin + sim::kPointRobotSensorRadius) / 50.0;
    if (r.contacts[0].source == ContactSource::kSweep) {
      EXPECT_NEAR(r.contacts[0].t, t_enter, 1e-6);
      EXPECT_NEAR(r.events[1].t, t_enter + (0.2 + 2 * (sim::kPolygonSkin + sim::kPointRobotSensorRadius)) / 50.0, 1e-6);
    }
    opt.sweep = false;
    if (!replayTrajectory(sc, tr, opt).collision_free) ++seen_by_sensor_alone;
  }
  // Without the sweep most crossings go unseen: 0.2 m of 0.83 m per step.
  EXPECT_GT(seen_by_sensor_alone, 10);
  EXPECT_LT(seen_by_sensor_alone, 50);
}

TEST(ReplayContact, FastObstacleCrossingAMovingDiscRobot) {
  // Obstacle faster than the robot, disc robot, fine and coarse steps agree.
  const planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "F", "shape": {"type": "box", "center": [2, -10], "half_extents": [0.1, 0.1]},
           "motion": [{"velocity": [0, 50]}]}])",
      R"(, "radius": 0.05)", "[1.8, 0]", "[5.8, 0]"));
  const planner::Trajectory tr = traj({{0, 1.8, 0}, {4, 5.8, 0}});
  const double t_enter = (10.0 - 0.1 - 0.05 - sim::kPolygonSkin) / 50.0;
  for (double dt : {1e-3, 1.0 / 60.0, 0.5}) {
    ReplayOptions opt;
    opt.dt = dt;
    const sim::ReplayReport r = replayTrajectory(sc, tr, opt);
    ASSERT_FALSE(r.collision_free) << "dt " << dt;
    ASSERT_EQ(r.contacts.size(), 1u);
    EXPECT_GE(r.contacts[0].t, t_enter - 1e-6) << "dt " << dt;
    EXPECT_LE(r.contacts[0].t, t_enter + dt) << "dt " << dt;
    EXPECT_LT(planner::checkTrajectory(sc, tr).min_clearance, 0.0);
  }
}

TEST(ReplayContact, ObstaclePassingOverTheGoalAfterArrival) {
  // Arrives at t = 10; a box moving for ever passes over the goal at t = 30.
  const planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "L", "shape": {"type": "box", "center": [10, -19], "half_extents": [0.5, 0.5]},
           "motion": [{"velocity": [0, 0.633333333]}]}])"));
  const planner::Trajectory tr = traj({{0, 0, 0}, {10, 10, 0}});
  const sim::ReplayReport r = replayTrajectory(sc, tr);
  ASSERT_FALSE(r.collision_free);
  EXPECT_FALSE(r.safe_at_goal);
  EXPECT_GT(r.contacts[0].t, 28.0);
  // It stops once the box has passed and is out of reach of the goal.
  const double reach = 0.5 * std::sqrt(2.0) + sim::kPointRobotSensorRadius + sim::kPolygonSkin + sim::kReachMargin;
  EXPECT_NEAR(r.t_end, (19.0 + reach) / 0.633333333, 1e-6);
  EXPECT_FALSE(planner::checkTrajectory(sc, tr).safe_at_goal);
}

TEST(ReplayContact, ObstacleMovingAwayForEverEndsTheReplaySoon) {
  const planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "A", "shape": {"type": "box", "center": [10, 3], "half_extents": [0.5, 0.5]},
           "motion": [{"velocity": [0, 1]}]}])"));
  const planner::Trajectory tr = traj({{0, 0, 0}, {10, 10, 0}});
  const sim::ReplayReport r = replayTrajectory(sc, tr);
  EXPECT_TRUE(r.collision_free);
  EXPECT_DOUBLE_EQ(r.t_end, 10.0);  // already out of reach at the arrival
}

TEST(ReplayContact, PolygonWithManyVerticesIsSplitIntoPieces) {
  // A regular 20-gon of circumradius 1 around (5, 0): more than Box2D's 8.
  std::string verts;
  for (int i = 0; i < 20; ++i) {
    const double a = 2.0 * M_PI * i / 20.0;
    verts += (i ? ", [" : "[") + std::to_string(5.0 + std::cos(a)) + ", " + std::to_string(std::sin(a)) + "]";
  }
  const planner::Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "P", "shape": {"type": "polygon", "vertices": [)" + verts + "]}}]", R"(, "radius": 0.1)"));
  // Passes below it at 0.05 m from the lowest edge (apothem cos(pi/20)).
  const double apothem = std::cos(M_PI / 20.0);
  const double y = -(apothem + 0.1 + 0.05);
  const planner::Trajectory tr = traj({{0, 0, 0}, {4, 4, y}, {6, 6, y}, {10, 10, 0}});
  const sim::ReplayReport clean = replayTrajectory(sc, tr);
  EXPECT_TRUE(clean.collision_free);
  EXPECT_NEAR(clean.min_clearance, planner::checkTrajectory(sc, tr).min_clearance, 1e-5);
  // Through it: caught, by the sensor, on whichever piece it enters first.
  const planner::Trajectory through = traj({{0, 0, 0}, {10, 10, 0}});
  ReplayOptions opt;
  opt.sweep = false;
  const sim::ReplayReport hit = replayTrajectory(sc, through, opt);
  ASSERT_EQ(hit.contacts.size(), 1u);  // one contact across all pieces
  EXPECT_NEAR(hit.contacts[0].t, 4.0 - 0.1 - sim::kPolygonSkin, 2e-3);
}

TEST(ReplayContact, RefusesWhatItCannotReplay) {
  const planner::Scenario sc = io::parseScenario(scenario2d(kBox));
  EXPECT_THROW(replayTrajectory(sc, {}), std::invalid_argument);
  ReplayOptions opt;
  opt.dt = 0.0;
  EXPECT_THROW(replayTrajectory(sc, traj({{0, 0, 0}}), opt), std::invalid_argument);
  opt.dt = 1e-9;
  opt.max_steps = 1000;
  EXPECT_THROW(replayTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}), opt), std::invalid_argument);
  const planner::Scenario sc3 = io::parseScenario(R"({"format": "stplan-scenario/1",
    "workspace": {"min": [0, 0, 0], "max": [1, 1, 1]},
    "robot": {"start": [0, 0, 0], "goal": [1, 1, 1], "vmax": 1}, "obstacles": []})");
  EXPECT_THROW(replayTrajectory(sc3, traj({{0, 0, 0, 0}})), std::invalid_argument);
}

TEST(ReplayContact, KinematicProblemsMakeItInvalid) {
  const planner::Scenario sc = io::parseScenario(scenario2d("[]"));
  const sim::ReplayReport fast = replayTrajectory(sc, traj({{0, 0, 0}, {5, 10, 0}}));
  EXPECT_TRUE(fast.collision_free);
  EXPECT_FALSE(fast.speed_ok);
  EXPECT_FALSE(fast.valid);
  const sim::ReplayReport short_of_goal = replayTrajectory(sc, traj({{0, 0, 0}, {5, 5, 0}}));
  EXPECT_FALSE(short_of_goal.reaches_goal);
  EXPECT_FALSE(short_of_goal.valid);
  planner::Scenario fixed = sc;
  fixed.objective = {planner::ObjectiveType::kFixedTime, 12.0};
  const sim::ReplayReport early = replayTrajectory(fixed, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(early.objective_ok);
  EXPECT_FALSE(early.valid);
  EXPECT_TRUE(replayTrajectory(fixed, traj({{0, 0, 0}, {12, 10, 0}})).valid);
  const sim::ReplayReport backwards = replayTrajectory(sc, traj({{0, 0, 0}, {5, 5, 0}, {4, 10, 0}}));
  EXPECT_FALSE(backwards.time_ok);
  EXPECT_FALSE(backwards.valid);
  EXPECT_EQ(backwards.steps, 0);
}

}  // namespace
}  // namespace stplan::test
