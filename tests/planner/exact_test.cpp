// The certified optimum: `plan --exact K`, the K-segment MILP
// solved with Cbc, and the lower bound every min-time plan reports.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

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

// A wall x in [4, 6], y in [-4, 4] between start (3, 0) and goal (7, 0).
// Per-axis limit 1 m/s: while x is in (4, 6) the robot must be at |y| >= 4,
// so it climbs 4 m (4 s, the 1 m in x comes free), crosses 2 m (2 s) and
// descends 4 m (4 s): T = 10 s, with 3 segments; 2 segments cannot do it
// (the first must stay left of the wall, the second right of it).
const char* kWall = R"([{"id": "W", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 4]}}])";

Scenario wall() { return io::parseScenario(scenario2d(kWall, "", "[3, 0]", "[7, 0]")); }

PlannerOptions exact(int k, double time_limit = 20.0) {
  PlannerOptions o;
  o.exact_segments = k;
  o.time_limit_s = time_limit;
  return o;
}

void expectValid(const Scenario& sc, const Plan& p) {
  const CheckReport r = checkTrajectory(sc, p.trajectory);
  EXPECT_TRUE(r.valid) << sc.name << ": " << (r.problems.empty() ? "" : r.problems[0]);
}

TEST(Exact, GoesAroundTheWallInTheHandComputedOptimum) {
  const Scenario sc = wall();
  const Plan p = plan(sc, exact(3));
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  expectValid(sc, p);
  // The planner inflates by 1e-8 m (its LP slack): 10 s up to rounding.
  EXPECT_NEAR(p.arrivalTime(), 10.0, 1e-6);
  EXPECT_EQ(p.stats.at("exact_proved"), 1.0);
  EXPECT_LE(p.stats.at("mip_gap"), 1e-6);
  EXPECT_NEAR(p.stats.at("exact_lower_bound"), 10.0, 1e-6);
  EXPECT_LE(p.stats.at("exact_lower_bound"), p.arrivalTime() + 1e-9);
  // The bound for every plan is the static one (the wall never moves): the
  // 10 s round it, less the checker's allowances; the free-space one is 4 s.
  EXPECT_NEAR(p.stats.at("lower_bound"), 10.0, 3e-5);
  EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime() + 1e-9);
  EXPECT_NEAR(p.stats.at("optimality_gap"), 0.0, 3e-6);
  EXPECT_EQ(p.trajectory.size(), 4u);
  // Over the top or under the bottom, never through x in (4, 6) below |y| = 4.
  for (const Waypoint& w : p.trajectory) {
    if (w.x[0] > 4.0 + 1e-6 && w.x[0] < 6.0 - 1e-6) { EXPECT_GE(std::abs(w.x[1]), 4.0 - 1e-6); }
  }
}

TEST(Exact, TwoSegmentsCannotPassTheWall) {
  const Plan p = plan(wall(), exact(2));
  EXPECT_EQ(p.status, PlanStatus::kInfeasible) << p.reason;
}

TEST(Exact, MoreSegmentsThanNeededGiveTheSameOptimum) {
  const Scenario sc = wall();
  const Plan p = plan(sc, exact(5));
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  expectValid(sc, p);
  EXPECT_NEAR(p.arrivalTime(), 10.0, 1e-6);
  EXPECT_EQ(p.stats.at("exact_proved"), 1.0);
  EXPECT_LE(p.trajectory.size(), 6u);
}

TEST(Exact, NormalPlannerMatchesTheWallOptimum) {
  const Scenario sc = wall();
  const Plan normal = plan(sc);
  ASSERT_EQ(normal.status, PlanStatus::kSolved) << normal.reason;
  EXPECT_NEAR(normal.arrivalTime(), 10.0, 1e-6);
  EXPECT_LE(normal.stats.at("lower_bound"), 10.0);
}

TEST(Exact, WaitsUntilTheGoalIsFree) {
  // The box sweeps over the goal (10, 0) during t in (19, 21), so the robot
  // arrives at 21 s; the free-space bound knows it (to the checker's band).
  // One segment at constant speed runs into the box; three can (to the
  // side of the box's path, wait, then follow its bottom face up to the goal).
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "G",
      "shape": {"type": "box", "center": [10, -20], "half_extents": [1, 1]},
      "motion": [{"duration": 40, "velocity": [0, 1]}]}])"));
  EXPECT_EQ(plan(sc, exact(1)).status, PlanStatus::kInfeasible);
  const Plan p = plan(sc, exact(3));
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  expectValid(sc, p);
  EXPECT_NEAR(p.arrivalTime(), 21.0, 1e-6);
  EXPECT_EQ(p.stats.at("exact_proved"), 1.0);
  EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime());
  EXPECT_GE(p.stats.at("lower_bound"), 21.0 - 2e-6);
}

TEST(Exact, EuclideanDiscAroundAMovingBox) {
  const Scenario sc = io::parseScenario(scenario2d(R"([{"id": "M",
      "shape": {"type": "box", "center": [5, -3], "half_extents": [1, 1.5]},
      "motion": [{"duration": 6, "velocity": [0, 1]}]}])",
      R"(, "speed_norm": "2", "radius": 0.3)"));
  const Plan normal = plan(sc);
  ASSERT_EQ(normal.status, PlanStatus::kSolved) << normal.reason;
  const int k = static_cast<int>(normal.trajectory.size()) - 1 + 1;
  const Plan p = plan(sc, exact(k));
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  expectValid(sc, p);
  EXPECT_EQ(p.stats.at("exact_proved"), 1.0);
  EXPECT_EQ(p.stats.at("exact_warm_start"), 1.0);
  // The warm start fits into k segments, so the optimum is no later than it.
  EXPECT_LE(p.arrivalTime(), normal.arrivalTime() + 1e-6);
  // The Euclidean free-space bound (10 s) is below both; the polygon's is not used.
  EXPECT_NEAR(p.stats.at("lower_bound"), 10.0, 2e-6);
  EXPECT_LE(p.stats.at("lower_bound"), 10.0);
  EXPECT_LE(normal.stats.at("lower_bound"), p.arrivalTime());
}

TEST(Exact, RefusesOtherObjectives) {
  PlannerOptions o = exact(3);
  o.objective = ObjectiveType::kMinDistance;
  const Plan p = plan(wall(), o);
  EXPECT_EQ(p.status, PlanStatus::kFailed);
  EXPECT_NE(p.reason.find("min_time"), std::string::npos) << p.reason;
}

TEST(Exact, CommandLine) {
  const auto dir = test::tempDir("exact_cli");
  test::writeText(dir / "wall.json", scenario2d(kWall, "", "[3, 0]", "[7, 0]"));
  const auto r = test::runStplan("plan " + (dir / "wall.json").string() + " --exact 3 -o " +
                                 (dir / "plan.json").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("optimal (proved)"), std::string::npos) << r.output;
  const auto bad = test::runStplan("plan " + (dir / "wall.json").string() + " --exact 2");
  EXPECT_EQ(bad.status, 2) << bad.output;
  std::filesystem::remove_all(dir);
}

// The issue's comparison: on seeded random fields small enough for Cbc, the
// normal planner's arrival is within 2 % of the K-segment optimum
// (K = its own segment count + 2) on the median and within 10 % everywhere,
// and the lower bound never exceeds that optimum.
TEST(Exact, PlannerIsNearTheKSegmentOptimumOnRandomFields) {
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    FieldOptions f;
    f.seed = seed;
    f.obstacles = 2 + static_cast<int>(seed % 2);
    f.max_pieces = 1 + static_cast<int>(seed % 3 == 0);
    f.polygons = seed % 3 == 0;
    // A small workspace with large obstacles, so that they are in the way
    // (in the default 10 m field most straight lines are free).
    f.workspace = 5.0;
    f.min_size = 1.0;
    f.max_size = 2.2;
    Scenario sc = generateField(f);
    // The Euclidean limit makes every detour cost time; under the per-axis
    // limit sideways motion up to the forward speed is free, and the
    // straight-line bound is met on most fields.
    if (seed % 4 != 0) sc.robot.speed_norm = SpeedNorm::kTwo;
    const Plan normal = plan(sc);
    ASSERT_EQ(normal.status, PlanStatus::kSolved) << sc.name << ": " << normal.reason;
    const int k = static_cast<int>(normal.trajectory.size()) - 1 + 2;
    const auto t0 = std::chrono::steady_clock::now();
    const Plan best = plan(sc, exact(k, 3.0));
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(best.status, PlanStatus::kSolved) << sc.name << ": " << best.reason;
    expectValid(sc, best);
    const double ratio = normal.arrivalTime() / best.arrivalTime();
    std::cout << sc.name << ": K=" << k << " pieces=" << best.stats.at("exact_pieces_used") << "+"
              << best.stats.at("exact_pieces_pruned") << " binaries=" << best.stats.at("exact_binaries")
              << " planner " << normal.arrivalTime() << " s, optimum " << best.arrivalTime()
              << " s (proved " << best.stats.at("exact_proved") << ", gap " << best.stats.at("mip_gap")
              << ", warm " << best.stats.at("exact_warm_start") << ", nodes " << best.stats.at("exact_nodes")
              << "), ratio " << ratio << ", lower bound " << normal.stats.at("lower_bound") << ", "
              << secs << " s\n";
    EXPECT_LE(normal.stats.at("lower_bound"), best.arrivalTime() + 1e-9) << sc.name;
    EXPECT_LE(best.stats.at("lower_bound"), best.arrivalTime() + 1e-9) << sc.name;
    // Against the best K-segment plan found: the optimum where proved; where
    // not, it lies at or above the optimum, so this check is weaker there and
    // the certified bound is printed below.
    EXPECT_LE(ratio, 1.10) << sc.name;
    if (best.stats.at("exact_proved") == 1.0) {
      ratios.push_back(ratio);
    } else {
      // Not proved within the time limit (the machine may be loaded): the
      // certified bound caps how far the planner can be from the optimum.
      std::cout << "  not proved: planner within " << normal.arrivalTime() / best.stats.at("exact_lower_bound")
                << " x the certified K-segment bound\n";
    }
  }
  // Most instances are small enough for Cbc to prove the optimum (measured:
  // 9-10 of 12 within 3 s each on a loaded 2-core machine).
  EXPECT_GE(ratios.size(), 8u);
  ASSERT_FALSE(ratios.empty());
  std::sort(ratios.begin(), ratios.end());
  const double median = 0.5 * (ratios[(ratios.size() - 1) / 2] + ratios[ratios.size() / 2]);
  std::cout << "median planner / proved optimum over " << ratios.size() << " instances: " << median << "\n";
  EXPECT_LE(median, 1.02);
}

}  // namespace
}  // namespace stplan::planner
