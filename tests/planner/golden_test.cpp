// Golden scenarios: each arrival time pinned to 1e-6 s, with the reason it
// is right in the scenario's description.
#include <gtest/gtest.h>

#include <cmath>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/planner.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

constexpr double kMargin = 0.02;  // the scenarios' safety_margin (for the Box2D replay)
const double kSqrt2 = std::sqrt(2.0);

// Tests judge results, not speed (bench/ does that): a generous wall-clock
// limit keeps them independent of machine load and sanitizers.
constexpr double kTestTimeLimit = 600.0;

Plan planFile(const std::string& name, PlannerOptions options = {}) {
  const Scenario sc = io::readScenarioFile(test::sourcePath("scenarios/" + name + ".json"));
  options.time_limit_s = kTestTimeLimit;
  Plan p = plan(sc, options);
  if (p.status == PlanStatus::kSolved) {
    const CheckReport r = checkTrajectory(applyOverrides(sc, options), p.trajectory);
    EXPECT_TRUE(r.valid) << name << ": " << (r.problems.empty() ? "" : r.problems[0]);
    EXPECT_GE(r.min_clearance, sc.robot.safety_margin - 1e-9) << name;
  }
  return p;
}

TEST(Golden, WaitForAFasterObstacle) {
  // Hand computation in scenarios/wait.json: wait for the block's cut corner, run 6 + m.
  const Plan p = planFile("wait");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 11.25 + kMargin * (1.0 + (kSqrt2 - 1.0) / 4.0), 1e-6);
  // The robot really waits: some segment lasts longer than its travel needs.
  bool waited = false;
  for (std::size_t i = 1; i < p.trajectory.size(); ++i) {
    const double dt = p.trajectory[i].t - p.trajectory[i - 1].t;
    const double travel = (p.trajectory[i].x - p.trajectory[i - 1].x).cwiseAbs().maxCoeff();
    waited = waited || dt > travel + 0.1;
  }
  EXPECT_TRUE(waited);
}

TEST(Golden, StaticMaze) {
  // scenarios/maze.json: the optimum is 18 + 4 sqrt(2) m (hand computation,
  // proved by the K = 7 MILP); the cell search stalls at the wall ends and
  // lands 0.13 % above it. Pinned, with the certified optimum as a floor.
  const Plan p = planFile("maze");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  const double optimum = 18.0 + 4.0 * kSqrt2 * kMargin;
  EXPECT_GE(p.arrivalTime(), optimum - 1e-6);
  EXPECT_LE(p.arrivalTime(), optimum * 1.002);
  EXPECT_NEAR(p.arrivalTime(), 18.136569, 1e-6);
}

TEST(Golden, DiscRobotOverAWall) {
  // Climb 7 + r, cross 1 + 2 r (sqrt 2 - 1) between the corner cuts, descend 7 + r.
  const Plan p = planFile("disc");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  const double r = 0.5 + kMargin;
  EXPECT_NEAR(p.arrivalTime(), 15.0 + 2.0 * kSqrt2 * r, 1e-6);
}

TEST(Golden, InfeasibleWithinTheHorizon) {
  const Plan p = planFile("negative/infeasible");
  EXPECT_EQ(p.status, PlanStatus::kInfeasible);
  EXPECT_FALSE(p.reason.empty());
  // With a longer horizon the wall moves away at t = 25 and the robot gets through.
  Scenario sc = io::readScenarioFile(test::sourcePath("scenarios/negative/infeasible.json"));
  sc.horizon = 40.0;
  PlannerOptions o;
  o.time_limit_s = kTestTimeLimit;
  const Plan later = plan(sc, o);
  ASSERT_EQ(later.status, PlanStatus::kSolved) << later.reason;
  EXPECT_TRUE(checkTrajectory(sc, later.trajectory).valid);
  EXPECT_GT(later.arrivalTime(), 25.0);
}

TEST(Golden, Figure4Durations) {
  // The paper's durations for the three robot speeds (reconstructed scene).
  for (const auto& [vmax, duration] : {std::pair{1.5, 4.0}, {1.0, 7.0}, {0.5, 14.0}}) {
    PlannerOptions o;
    o.vmax = vmax;
    const Plan p = planFile("figure4", o);
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    EXPECT_NEAR(p.arrivalTime(), duration, 0.05) << "vmax " << vmax;
  }
}

}  // namespace
}  // namespace stplan::planner

namespace stplan::planner {
namespace {

TEST(Golden, FixedTimeArrivesThenOnTheShortWayRound) {
  const Plan p = planFile("fixed_time");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 20.0, 1e-6);
  // Round the grown square's cut corners (the length norm is within 0.5 %).
  const double c = kMargin * (kSqrt2 - 1.0);
  const double shortest = 2.0 * std::hypot(4.0 - c, 1.0 + kMargin) + 2.0 + 2.0 * c;
  EXPECT_GE(p.length(), shortest - 1e-6);
  EXPECT_LE(p.length(), shortest * 1.005);
}

TEST(Golden, MinDistanceWaitsForTheGate) {
  const Plan p = planFile("min_distance");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.length(), 10.0, 1e-6);
  EXPECT_GE(p.arrivalTime(), 7.0 + 5.5 - 1e-6);  // the gate opens at y = 0 at t = 7 (+ m)
  EXPECT_LE(p.arrivalTime(), 40.0);
}

TEST(Golden, EuclideanSpeedRoundASquare) {
  // The taut path touches the grown square's cut corners (4 - c, 1 + m) and
  // (6 + c, 1 + m), c = m (sqrt 2 - 1); speeds of the inscribed 32-gon along
  // its two directions.
  const double c = kMargin * (kSqrt2 - 1.0);
  const double dx = 4.0 - c, dy = 1.0 + kMargin;
  const double facet = std::cos(M_PI / 32.0);
  const double along = facet / std::cos(std::atan2(dy, dx) - 2.0 * M_PI / 32.0);
  const double expected = 2.0 * std::hypot(dx, dy) / along + (2.0 + 2.0 * c) / facet;
  EXPECT_NEAR(expected, 10.294154, 1e-6);
  // The taut path's time is feasible: the plan may not be slower by more
  // than 0.01 %; the exact Euclidean time of the shortest path is a floor.
  // The cell search touches the lower cut corner too and lands 2.2e-5 s
  // above the taut path (pinned).
  const Plan p = planFile("euclidean");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_GE(p.arrivalTime(), 2.0 * std::hypot(dx, dy) + 2.0 + 2.0 * c - 1e-6);
  EXPECT_LE(p.arrivalTime(), expected * 1.0001);
  EXPECT_NEAR(p.arrivalTime(), 10.294380, 1e-6);
}

TEST(Golden, ThreeDimensionalGapUnderARisingPlug) {
  const Plan p = planFile("space3d");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 8.5 + kMargin / 2 + 5.5 + kMargin, 1e-6);
}

}  // namespace
}  // namespace stplan::planner

namespace stplan::planner {
namespace {

TEST(Golden, Figure4EveryObstacleMatters) {
  // Deleting any one obstacle changes at least one robot's duration: each
  // forces a detour or a wait.
  const Scenario full = io::readScenarioFile(test::sourcePath("scenarios/figure4.json"));
  ASSERT_EQ(full.obstacles.size(), 3u);
  for (std::size_t drop = 0; drop < full.obstacles.size(); ++drop) {
    Scenario sc = full;
    sc.obstacles.erase(sc.obstacles.begin() + static_cast<long>(drop));
    double largest_change = 0.0;
    for (const auto& [vmax, duration] : {std::pair{1.5, 4.0}, {1.0, 7.0}, {0.5, 14.0}}) {
      PlannerOptions o;
      o.vmax = vmax;
      o.time_limit_s = kTestTimeLimit;
      const Plan p = plan(sc, o);
      ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
      largest_change = std::max(largest_change, std::abs(p.arrivalTime() - duration));
    }
    EXPECT_GT(largest_change, 0.05) << "without obstacle " << full.obstacles[drop].id;
  }
}

}  // namespace
}  // namespace stplan::planner
