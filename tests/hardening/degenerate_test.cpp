// Degenerate but legal geometry: touching is not colliding, so
// every case here has a plan, and the planner's plan passes the exact
// checker; the two infeasible cases say why.
#include <gtest/gtest.h>

#include <string>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using test::scenario2d;
using test::traj;

PlannerOptions quick() {
  PlannerOptions o;
  o.time_limit_s = 20.0;  // node limit decides, not the clock (deterministic)
  o.node_limit = 20000;
  return o;
}

/// Plans and requires a solved plan that the exact checker accepts.
Plan solvedAndValid(const Scenario& sc) {
  const Plan p = plan(sc, quick());
  EXPECT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  if (p.status == PlanStatus::kSolved) {
    const CheckReport r = checkTrajectory(sc, p.trajectory);
    EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems[0]);
  }
  return p;
}

const char* kTouchingStart = R"([{"id": "T", "shape": {"type": "box", "center": [-1, 0], "half_extents": [1, 1]}}])";
const char* kTouchingGoal = R"([{"id": "T", "shape": {"type": "box", "center": [11, 0], "half_extents": [1, 1]}}])";

TEST(Degenerate, ObstacleTouchingTheStartOrGoalAtTimeZeroIsNoCollision) {
  // The box's right edge is x = 0, the start's x; the other box's left edge
  // is x = 10, the goal's x, and it stays there for ever.
  for (const char* obstacles : {kTouchingStart, kTouchingGoal}) {
    const Scenario sc = io::parseScenario(scenario2d(obstacles));
    const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
    EXPECT_TRUE(r.valid) << (r.problems.empty() ? "" : r.problems[0]);
    EXPECT_NEAR(r.min_clearance, 0.0, 1e-12);
  }
}

// Fixed bug (planner/src/problem.cpp, buildProblem): the planner inflates the
// obstacles by radius + safety_margin + 1e-8 (kPlanningSlack), so a start or
// goal that touches an obstacle with radius = safety_margin = 0 is "within
// radius + safety_margin" and the planner answers `infeasible` ("the start
// lies within radius + safety_margin of obstacle T at robot.start_time",
// "the goal lies within ... for ever"), although the straight line, which
// the exact checker accepts (test above), is a plan. Expected: solved, 10 s.
TEST(Degenerate, PlannerSolvesWhenAnObstacleTouchesTheStartOrGoal) {
  for (const char* obstacles : {kTouchingStart, kTouchingGoal}) {
    const Plan p = solvedAndValid(io::parseScenario(scenario2d(obstacles)));
    EXPECT_NEAR(p.arrivalTime(), 10.0, 1e-6) << p.reason;
  }
}

TEST(Degenerate, ObstaclesTouchingEachOther) {
  // Two boxes sharing the edge y = 0 for x in [4, 6]: the seam is on the
  // boundary of both, so a point robot may run along it; a disc may not.
  const std::string boxes = R"([
      {"id": "U", "shape": {"type": "box", "center": [5, 1], "half_extents": [1, 1]}},
      {"id": "D", "shape": {"type": "box", "center": [5, -1], "half_extents": [1, 1]}}])";
  const Scenario point = io::parseScenario(scenario2d(boxes));
  const CheckReport along = checkTrajectory(point, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_TRUE(along.valid) << (along.problems.empty() ? "" : along.problems[0]);
  EXPECT_NEAR(along.min_clearance, 0.0, 1e-12);
  const Scenario disc = io::parseScenario(scenario2d(boxes, R"(, "radius": 0.1)"));
  EXPECT_FALSE(checkTrajectory(disc, traj({{0, 0, 0}, {10, 10, 0}})).valid);
  solvedAndValid(disc);  // round the pair
}

TEST(Degenerate, ObstaclesTouchingTheWorkspaceBoundary) {
  // A wall from the workspace's bottom edge (y = -20) to y = 1 and a box
  // flush with the right edge around the goal's row: the way is over the wall.
  const Scenario sc = io::parseScenario(scenario2d(R"([
      {"id": "W", "shape": {"type": "box", "center": [5, -9.5], "half_extents": [0.5, 10.5]}},
      {"id": "R", "shape": {"type": "box", "center": [19, 5], "half_extents": [1, 3]}}])"));
  const Plan p = solvedAndValid(sc);
  double top = -1e9;
  for (const Waypoint& w : p.trajectory) top = std::max(top, w.x[1]);
  EXPECT_GE(top, 1.0 - 1e-6);  // went over the wall, not through it
}

TEST(Degenerate, ZeroVelocityPieces) {
  // Rests 3 s, moves down 4 m (covering y = 0 for t in [4.5, 5.5]), rests
  // 3 s with velocity 0, then for ever.
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "Z",
      "shape": {"type": "box", "center": [5, 2], "half_extents": [0.5, 0.5]},
      "motion": [{"duration": 3, "velocity": [0, 0]}, {"duration": 4, "velocity": [0, -1]},
                 {"duration": 3, "velocity": [0, 0]}]}])"));
  EXPECT_EQ(sc.obstacles[0].offsetAt(10.0), test::vec({0, -4}));
  // Straight at full speed is at x = 5 at t = 5, when the box covers y in [-0.5, 0.5].
  EXPECT_FALSE(checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}})).valid);
  solvedAndValid(sc);
}

TEST(Degenerate, PiecesOfVeryDifferentLengths) {
  // 1e-6 s at 1e6 m/s (a 1 m jump across the robot's waiting point) next to 1e3 s at rest.
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "J",
      "shape": {"type": "box", "center": [0, 0.75], "half_extents": [0.2, 0.2]},
      "motion": [{"duration": 1, "velocity": [0, 0]}, {"duration": 1e-6, "velocity": [0, -1e6]},
                 {"duration": 1e3, "velocity": [0, 0]}]}])"));
  // The box (y in [0.55, 0.95]) ends at y in [-0.45, -0.05]: a robot
  // waiting at the start is hit from t = 1 + 0.55e-6 to 1 + 0.95e-6.
  const CheckReport r = checkTrajectory(sc, traj({{0, 0, 0}, {5, 0, 0}, {15, 10, 0}}));
  ASSERT_FALSE(r.valid);
  ASSERT_FALSE(r.contacts.empty());
  EXPECT_NEAR(r.contacts[0].t, 1.0 + 0.55e-6, 1e-9);
  // Leaving at once is fine; the planner finds such a plan.
  EXPECT_TRUE(checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}})).valid);
  solvedAndValid(sc);
}

TEST(Degenerate, CoordinatesFarFromTheOrigin) {
  // The same wall as near the origin, 1e6 m away: same verdicts, same arrival.
  auto far = [](double o) {
    auto s = [&](double v) { return std::to_string(v + o); };
    return io::parseScenario(R"({"format": "stplan-scenario/1",
      "workspace": {"min": [)" + s(-20) + "," + s(-20) + R"(], "max": [)" + s(20) + "," + s(20) + R"(]},
      "robot": {"start": [)" + s(0) + "," + s(0) + R"(], "goal": [)" + s(10) + "," + s(0) + R"(], "vmax": 1},
      "obstacles": [{"id": "W", "shape": {"type": "box", "center": [)" + s(5) + "," + s(0) +
                             R"(], "half_extents": [0.5, 2]}}]})");
  };
  const Scenario near = far(0.0), away = far(1e6);
  const Plan pn = solvedAndValid(near), pa = solvedAndValid(away);
  EXPECT_NEAR(pa.arrivalTime(), pn.arrivalTime(), 1e-6);
  // A pass 1 mm above the wall's top is valid, one 1 mm into it is not.
  const double o = 1e6;
  EXPECT_TRUE(checkTrajectory(away, traj({{0, o, o}, {2.001, o + 2, o + 2.001}, {8.001, o + 8, o + 2.001},
                                          {10.002, o + 10, o}})).valid);
  EXPECT_FALSE(checkTrajectory(away, traj({{0, o, o}, {2, o + 2, o + 1.999}, {8, o + 8, o + 1.999},
                                           {10.001, o + 10, o}})).valid);
}

TEST(Degenerate, StartInsideAnObstacleIsInfeasibleWithTheReason) {
  // Legal input (the file is well formed; the obstacle leaves at t = 1), but
  // no motion is collision-free: the robot is inside it at t = 0. The
  // planner answers `infeasible` and names the start, not a bad-input error,
  // because whether the start is free depends on the obstacles' motion.
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "S",
      "shape": {"type": "box", "center": [0, 0], "half_extents": [1, 1]},
      "motion": [{"duration": 1, "velocity": [0, 5]}]}])"));
  const Plan p = plan(sc, quick());
  EXPECT_EQ(p.status, PlanStatus::kInfeasible);
  EXPECT_NE(p.reason.find("start"), std::string::npos) << p.reason;
  EXPECT_TRUE(p.trajectory.empty());
}

TEST(Degenerate, ObstacleThatCoversTheGoalForEver) {
  // Arrives over the goal at t = 5 and rests there: reaching the goal
  // earlier does not help, the robot would be hit while resting.
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "G",
      "shape": {"type": "box", "center": [10, 10], "half_extents": [1, 1]},
      "motion": [{"duration": 5, "velocity": [0, -2]}]}])"));
  const CheckReport early = checkTrajectory(sc, traj({{0, 0, 0}, {10, 10, 0}}));
  EXPECT_FALSE(early.valid);
  EXPECT_FALSE(early.safe_at_goal);
  const Plan p = plan(sc, quick());
  EXPECT_EQ(p.status, PlanStatus::kInfeasible);
  EXPECT_NE(p.reason.find("goal"), std::string::npos) << p.reason;
}

}  // namespace
}  // namespace stplan::planner
