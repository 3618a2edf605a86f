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

Plan planFile(const std::string& name, const PlannerOptions& options = {}) {
  const Scenario sc = io::readScenarioFile(test::sourcePath("scenarios/" + name + ".json"));
  Plan p = plan(sc, options);
  if (p.status == PlanStatus::kSolved) {
    const CheckReport r = checkTrajectory(applyOverrides(sc, options), p.trajectory);
    EXPECT_TRUE(r.valid) << name << ": " << (r.problems.empty() ? "" : r.problems[0]);
    EXPECT_GE(r.min_clearance, sc.robot.safety_margin - 1e-9) << name;
  }
  return p;
}

TEST(Golden, WaitForAFasterObstacle) {
  // Hand computation in scenarios/wait.json: 5.25 s waiting point + 6 m.
  const Plan p = planFile("wait");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 11.25, 1e-6);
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
  // 16 m of x travel plus one second at each wall end (scenarios/maze.json).
  const Plan p = planFile("maze");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 18.0, 1e-6);
}

TEST(Golden, DiscRobotOverAWall) {
  // Climb 7.5 m, cross sqrt(2) m between the corner cuts, descend 7.5 m.
  const Plan p = planFile("disc");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 15.0 + std::sqrt(2.0), 1e-6);
}

TEST(Golden, InfeasibleWithinTheHorizon) {
  const Plan p = planFile("infeasible");
  EXPECT_EQ(p.status, PlanStatus::kInfeasible);
  EXPECT_FALSE(p.reason.empty());
  // With a longer horizon the wall moves away at t = 25 and the robot gets through.
  Scenario sc = io::readScenarioFile(test::sourcePath("scenarios/infeasible.json"));
  sc.horizon = 40.0;
  const Plan later = plan(sc);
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
  const double shortest = 2.0 * std::hypot(4.0, 1.0) + 2.0;
  EXPECT_GE(p.length(), shortest - 1e-6);
  EXPECT_LE(p.length(), shortest * 1.005);
}

TEST(Golden, MinDistanceWaitsForTheGate) {
  const Plan p = planFile("min_distance");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.length(), 10.0, 1e-6);
  EXPECT_GE(p.arrivalTime(), 7.0 + 5.5 - 1e-6);  // the gate opens at y = 0 at t = 7
  EXPECT_LE(p.arrivalTime(), 40.0);
}

TEST(Golden, EuclideanSpeedRoundASquare) {
  // Speeds of the inscribed 32-gon along the path's two directions.
  const double facet = std::cos(M_PI / 32.0);
  const double along_41 = facet / std::cos(std::atan2(1.0, 4.0) - 2.0 * M_PI / 32.0);
  const double expected = 2.0 * std::sqrt(17.0) / along_41 + 2.0 / facet;
  const Plan p = planFile("euclidean");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), expected, 1e-6);
  EXPECT_NEAR(expected, 10.285993, 1e-6);
}

TEST(Golden, ThreeDimensionalGapUnderARisingPlug) {
  const Plan p = planFile("space3d");
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 8.5 + 5.5, 1e-6);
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
      const Plan p = plan(sc, o);
      ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
      largest_change = std::max(largest_change, std::abs(p.arrivalTime() - duration));
    }
    EXPECT_GT(largest_change, 0.05) << "without obstacle " << full.obstacles[drop].id;
  }
}

}  // namespace
}  // namespace stplan::planner
