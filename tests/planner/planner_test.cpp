// Planner behaviour on small hand-made cases and on seeded random fields.
#include <gtest/gtest.h>

#include <cstdint>

#include <cmath>

#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using fields::FieldOptions;
using fields::generateField;

using test::scenario2d;

TEST(Planner, FreeSpaceIsAStraightLineAtFullSpeed) {
  const Scenario sc = io::parseScenario(scenario2d("[]", "", "[0, 0]", "[10, 4]"));
  const Plan p = plan(sc);
  ASSERT_EQ(p.status, PlanStatus::kSolved);
  EXPECT_NEAR(p.arrivalTime(), 10.0, 1e-9);  // per-axis limit: max(|dx|, |dy|) / vmax
  EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime());
  EXPECT_NEAR(p.stats.at("lower_bound"), p.arrivalTime(), 1e-6);
  EXPECT_EQ(p.trajectory.size(), 2u);
}

// Where the plan runs at full speed along the free-space path, the LP's
// arrival may round below start + distance / vmax: the bound must not.
TEST(Planner, LowerBoundNeverAboveTheArrivalEvenByRounding) {
  int at_speed = 0;
  for (std::uint64_t seed = 5000; seed < 5010; ++seed) {
    FieldOptions f;
    f.seed = seed;
    f.obstacles = 20;
    f.max_pieces = 4;
    f.polygons = true;
    f.speed_ratio = 2.0;
    f.workspace = 20.0;
    const Plan p = plan(generateField(f));
    ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
    EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime()) << "seed " << seed;
    EXPECT_GE(p.stats.at("optimality_gap"), 0.0) << "seed " << seed;
    at_speed += p.arrivalTime() - p.stats.at("lower_bound") < 1e-5;
  }
  EXPECT_GE(at_speed, 5);  // the case that matters is common in these fields
}

TEST(Planner, EuclideanLimitIsNeverExceeded) {
  const Scenario sc = io::parseScenario(scenario2d("[]", R"(, "speed_norm": "2")", "[0, 0]", "[10, 4]"));
  const Plan p = plan(sc);
  ASSERT_EQ(p.status, PlanStatus::kSolved);
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).speed_ok);
  // The 32-gon inscribed in the speed circle loses at most 1 - cos(pi/32).
  const double exact = std::hypot(10.0, 4.0);
  EXPECT_GE(p.arrivalTime(), exact - 1e-9);
  EXPECT_LE(p.arrivalTime(), exact / std::cos(M_PI / 32) + 1e-9);
}

TEST(Planner, StartInsideAnObstacleIsInfeasibleWithAReason) {
  const Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "S", "shape": {"type": "box", "center": [0, 0], "half_extents": [1, 1]}}])"));
  const Plan p = plan(sc);
  EXPECT_EQ(p.status, PlanStatus::kInfeasible);
  EXPECT_NE(p.reason.find("start"), std::string::npos) << p.reason;
}

TEST(Planner, GoalCoveredForEverIsInfeasible) {
  const Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "G", "shape": {"type": "box", "center": [10, 0], "half_extents": [1, 1]}}])"));
  const Plan p = plan(sc);
  EXPECT_EQ(p.status, PlanStatus::kInfeasible);
  EXPECT_NE(p.reason.find("goal"), std::string::npos) << p.reason;
}

TEST(Planner, ArrivesOnlyAfterTheLastObstacleLeavesTheGoal) {
  // The box sweeps over the goal (10, 0) during t in (19, 21).
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "G",
      "shape": {"type": "box", "center": [10, -20], "half_extents": [1, 1]},
      "motion": [{"duration": 40, "velocity": [0, 1]}]}])"));
  const Plan p = plan(sc);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 21.0, 1e-6);
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).valid);
}

TEST(Planner, SafetyMarginIsKept) {
  const Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 3]}}])",
      R"(, "safety_margin": 0.25)"));
  const Plan p = plan(sc);
  ASSERT_EQ(p.status, PlanStatus::kSolved);
  const CheckReport r = checkTrajectory(sc, p.trajectory);
  EXPECT_TRUE(r.valid);
  EXPECT_GE(r.min_clearance, 0.25 - 1e-9);
}

TEST(Planner, TimeAndNodeLimitsGiveFailed) {
  FieldOptions f;
  f.seed = 7;
  f.obstacles = 40;
  PlannerOptions o;
  o.node_limit = 1;
  const Plan p = plan(generateField(f), o);
  if (p.status != PlanStatus::kSolved) {
    EXPECT_EQ(p.status, PlanStatus::kFailed);
    EXPECT_NE(p.reason.find("limit"), std::string::npos);
  }
  PlannerOptions stop;
  stop.should_stop = [] { return true; };
  const Plan q = plan(generateField(f), stop);
  EXPECT_TRUE(q.status == PlanStatus::kFailed || q.status == PlanStatus::kSolved);
}

TEST(Planner, FixedTimeArrivesExactlyThen) {
  const Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 1]}}])"));
  PlannerOptions o;
  o.objective = ObjectiveType::kFixedTime;
  o.final_time = 15.0;
  const Plan p = plan(sc, o);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_NEAR(p.arrivalTime(), 15.0, 1e-9);
  EXPECT_TRUE(checkTrajectory(applyOverrides(sc, o), p.trajectory).valid);
  // Too early to be possible:
  o.final_time = 5.0;
  EXPECT_EQ(plan(sc, o).status, PlanStatus::kInfeasible);
}

TEST(Planner, MinDistanceFindsTheShorterWayRound) {
  // The square [4,6] x [-1,1]: around a corner, the shortest path has length
  // 2 * hypot(4, 1) + 2 (the polygonal length norm is within 0.5 %).
  const Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "S", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 1]}}])"));
  PlannerOptions o;
  o.objective = ObjectiveType::kMinDistance;
  const Plan p = plan(sc, o);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  const double best = 2.0 * std::hypot(4.0, 1.0) + 2.0;
  EXPECT_GE(p.length(), best - 1e-6);
  EXPECT_LE(p.length(), best * 1.005);
}

TEST(Planner, ThreeDimensionalDetour) {
  const Scenario sc = io::parseScenario(R"({"format": "stplan-scenario/1",
    "workspace": {"min": [0, 0, 0], "max": [10, 10, 10]},
    "robot": {"start": [0, 5, 5], "goal": [10, 5, 5], "vmax": 1},
    "obstacles": [{"id": "C", "shape": {"type": "box", "center": [5, 5, 5], "half_extents": [1, 5, 5]},
                   "motion": [{"duration": 4, "velocity": [0, 0, 0]}, {"duration": 10, "velocity": [0, 0, 2]}]}]})");
  // The slab fills the whole cross-section until t = 4, then rises at 2 m/s:
  // its bottom clears z = 0 ... the robot must wait under it.
  const Plan p = plan(sc);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).valid);
  EXPECT_GT(p.arrivalTime(), 10.0);
}

// Every solved plan passes the exact checker, over seeded random fields of
// moving boxes and polygons, some faster than the robot, point and disc robots.
TEST(Planner, RandomFieldsPlansAreValid) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    FieldOptions f;
    f.seed = seed;
    f.obstacles = 3 + static_cast<int>(seed % 8);
    f.max_pieces = 1 + static_cast<int>(seed % 3);
    f.polygons = seed % 2 == 0;
    f.speed_ratio = seed % 3 == 0 ? 2.0 : 0.8;
    f.radius = seed % 4 == 0 ? 0.2 : 0.0;
    f.safety_margin = seed % 5 == 0 ? 0.05 : 0.0;
    const Scenario sc = generateField(f);
    PlannerOptions o;
    o.time_limit_s = 600.0;  // results, not speed: independent of load and sanitizers
    const Plan p = plan(sc, o);
    EXPECT_NE(p.status, PlanStatus::kFailed) << sc.name << ": " << p.reason;
    if (p.status != PlanStatus::kSolved) continue;
    ++solved;
    const CheckReport r = checkTrajectory(sc, p.trajectory);
    EXPECT_TRUE(r.valid) << sc.name << ": " << (r.problems.empty() ? "" : r.problems[0]);
    EXPECT_GE(r.min_clearance, sc.robot.safety_margin - 1e-9) << sc.name;
    EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime() + 1e-9) << sc.name;
  }
  EXPECT_GE(solved, 25);
}

// The field `stplan stress` makes for `seed` (20 moving boxes, 0.02 m
// margin) is solved within `node_limit` expansions, and the plan is valid.
void expectSolvedWithin(std::uint64_t seed, long node_limit) {
  FieldOptions f;
  f.seed = seed;
  f.obstacles = 20;
  f.safety_margin = 0.02;
  const Scenario sc = generateField(f);
  PlannerOptions o;
  o.time_limit_s = 600.0;
  o.node_limit = node_limit;
  const Plan p = plan(sc, o);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << sc.name << ": " << p.reason;
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).valid) << sc.name;
}

// Fields where the robot meets crowds: with cells that kept whatever faces
// earlier moves left for the pieces in the way, the search enumerated their
// combinations at one space-time point and spent thousands of expansions
// without a plan (seed 131: 4815 in 2 s). Cells that depend on where they
// end (normalize() in cell_search.cpp) solve each in under 200.
TEST(Planner, CrowdedFieldsNeedNoEnumerationOfFaces) {
  for (std::uint64_t seed : {131, 541, 897, 945}) expectSolvedWithin(seed, 2000);
}

// Fields where a block comes at the robot (seed 52: it starts 0.17 m from a
// box moving at it at 0.8 m/s): the faces that keep the straight way to the
// goal open shut the way round the block, so the search found nothing in
// 40 000 expansions; the rounds with faces located at the waypoints
// (SearchLimits::located_faces) dodge it.
TEST(Planner, DodgesABlockComingAtTheRobot) {
  for (std::uint64_t seed : {52, 681, 875}) expectSolvedWithin(seed, 3000);
}

TEST(Planner, Deterministic) {
  FieldOptions f;
  f.seed = 11;
  f.obstacles = 8;
  const Scenario sc = generateField(f);
  Plan a = plan(sc), b = plan(sc);
  a.stats.erase("plan_seconds");
  b.stats.erase("plan_seconds");
  EXPECT_EQ(io::planToJson(a), io::planToJson(b));
}

}  // namespace
}  // namespace stplan::planner
