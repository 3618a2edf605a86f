// The static shortest-path bound: the path round the obstacles that never
// move, in the robot's speed norm, as a lower bound on every valid plan's
// arrival (stats.lower_bound for min_time).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "search/static_bound.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"
#include "planner/static_fields.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using internal::staticArrivalBound;
using internal::staticPathLength;
using test::staticField;
using test::scenario2d;
using test::vec;

// The wall x in [4, 6], y in [-4, 4] between start (3, 0) and goal (7, 0)
// (as in exact_test.cpp).
const char* kWall = R"([{"id": "W", "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 4]}}])";

Scenario wall(const std::string& robot_extra = "") {
  return io::parseScenario(scenario2d(kWall, robot_extra, "[3, 0]", "[7, 0]"));
}

// The checker's allowances make the bound this much below the true path
// (the band's 2e-6 m at every corner and end, the 1e-7 relative slack on the
// speed), never above it.
constexpr double kAllowance = 3e-5;

TEST(StaticBound, WallPerAxisNormIsTheHandComputedPath) {
  // Up to the corner (4, 4): max(1, 4) = 4 s; across the top: 2 s; down: 4 s.
  const std::optional<double> b = staticArrivalBound(wall());
  ASSERT_TRUE(b);
  EXPECT_LE(*b, 10.0);
  EXPECT_GE(*b, 10.0 - kAllowance);
}

TEST(StaticBound, WallEuclideanAndStartTime) {
  // sqrt(17) up, 2 across, sqrt(17) down, from start_time 2.5 s at 2 m/s.
  const Scenario sc = wall(R"(, "speed_norm": "2", "start_time": 2.5, "vmax": 2.0)");
  const double expected = 2.5 + (2.0 * std::sqrt(17.0) + 2.0) / 2.0;
  const std::optional<double> b = staticArrivalBound(sc);
  ASSERT_TRUE(b);
  EXPECT_LE(*b, expected);
  EXPECT_GE(*b, expected - kAllowance);
}

TEST(StaticBound, WallWithADiscRobotGoesRoundTheRoundedCorners) {
  // Radius 0.5: tangent from the start to the circle round (4, 4), the arc
  // to its top (4, 4.5), 2 m across, and the mirror image down.
  const double r = 0.5, d = std::sqrt(17.0);
  const double tangent_angle = std::atan2(-4.0, -1.0) + 2.0 * std::numbers::pi - std::acos(r / d);
  const double arc = tangent_angle - std::numbers::pi / 2;
  const double expected = 2.0 * (std::sqrt(d * d - r * r) + r * arc) + 2.0;
  const std::optional<double> b = staticArrivalBound(wall(R"(, "speed_norm": "2", "radius": 0.5)"));
  ASSERT_TRUE(b);
  EXPECT_LE(*b, expected);
  // The inscribed 32-gon cuts each arc by at most r * arc * (pi / 32)^2 / 6.
  EXPECT_GE(*b, expected - 2.0 * r * arc * std::pow(std::numbers::pi / 32, 2) / 6 - kAllowance);
}

TEST(StaticBound, TheWorkspaceKeepsThePathInside) {
  // The wall reaches below the workspace's floor: the way under it (14 s)
  // is outside, the way over it takes 7 + 2 + 7 s.
  Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "W", "shape": {"type": "box", "center": [5, 1.5], "half_extents": [1, 6.5]}}])", "", "[1, 1]",
      "[9, 1]"));
  sc.workspace.min = vec({0, 0});
  sc.workspace.max = vec({10, 10});
  const std::optional<double> b = staticArrivalBound(sc);
  ASSERT_TRUE(b);
  EXPECT_LE(*b, 16.0);
  EXPECT_GE(*b, 16.0 - kAllowance);
}

TEST(StaticBound, OnlyObstaclesThatNeverMoveCount) {
  // Zero velocity in every piece: static. Any motion at all: not used.
  const Scenario still = io::parseScenario(scenario2d(R"([{"id": "W",
      "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 4]},
      "motion": [{"duration": 3, "velocity": [0, 0]}, {"duration": 2, "velocity": [0, 0]}]}])", "", "[3, 0]",
      "[7, 0]"));
  ASSERT_TRUE(staticArrivalBound(still));
  EXPECT_GE(*staticArrivalBound(still), 10.0 - kAllowance);
  const Scenario moving = io::parseScenario(scenario2d(R"([{"id": "W",
      "shape": {"type": "box", "center": [5, 0], "half_extents": [1, 4]},
      "motion": [{"duration": 300, "velocity": [0, 0]}, {"duration": 1, "velocity": [0, 1e-3]}]}])", "",
      "[3, 0]", "[7, 0]"));
  EXPECT_FALSE(staticArrivalBound(moving));
}

TEST(StaticBound, NothingIn3d) {
  const Scenario sc = io::parseScenario(R"({"format": "stplan-scenario/1", "name": "t",
    "workspace": {"min": [-20, -20, -20], "max": [20, 20, 20]},
    "robot": {"start": [3, 0, 0], "goal": [7, 0, 0], "vmax": 1.0},
    "obstacles": [{"id": "W", "shape": {"type": "box", "center": [5, 0, 0], "half_extents": [1, 4, 4]}}]})");
  EXPECT_FALSE(staticArrivalBound(sc));
}

TEST(StaticBound, ASeamThinnerThanTheCheckersBandIsOpen) {
  // Two boxes overlap by 1.8e-6 m across y = 0: a point on the seam is
  // 0.9e-6 m deep in each, inside the checker's 1e-6 m band, so the straight
  // plan through it is valid (4 s). Bodies not eroded by the band would
  // close the seam and claim 10 s.
  const Scenario sc = io::parseScenario(scenario2d(R"([
      {"id": "A", "shape": {"type": "box", "center": [5, -2.0000009], "half_extents": [1, 2.0000018]}},
      {"id": "B", "shape": {"type": "box", "center": [5, 2.0000009], "half_extents": [1, 2.0000018]}}])", "",
      "[3, 0]", "[7, 0]"));
  const Trajectory straight = test::traj({{0, 3, 0}, {4, 7, 0}});
  ASSERT_TRUE(checkTrajectory(sc, straight).valid);
  const std::optional<double> b = staticArrivalBound(sc);
  ASSERT_TRUE(b);
  EXPECT_LE(*b, 4.0);
}

TEST(StaticBound, ADiscSqueezedIntoTheBandStaysBelowTheValidPlan) {
  // A gap 2 r - 1.8e-6 wide between two boxes: the disc overlaps each by
  // 0.9e-6 m going straight through, which the checker accepts.
  const Scenario sc = io::parseScenario(scenario2d(R"([
      {"id": "A", "shape": {"type": "box", "center": [5, -4.2999991], "half_extents": [1, 4]}},
      {"id": "B", "shape": {"type": "box", "center": [5, 4.2999991], "half_extents": [1, 4]}}])",
      R"(, "radius": 0.3)", "[3, 0]", "[7, 0]"));
  const Trajectory straight = test::traj({{0, 3, 0}, {4, 7, 0}});
  ASSERT_TRUE(checkTrajectory(sc, straight).valid);
  const std::optional<double> b = staticArrivalBound(sc);
  ASSERT_TRUE(b);
  EXPECT_LE(*b, 4.0);
}

// The disc of radius 1 round the corner (1, 1) of the box [-1, 1]^2: from
// (0, 2) along the top, round the quarter circle, down to (2, 0).
// `segments` straight pieces circumscribe the arc (valid: they touch the
// disc's path from outside).
Trajectory roundTheCorner(int segments) {
  Trajectory t{{0.0, vec({0, 2})}, {1.0, vec({1, 2})}};
  const double step = std::numbers::pi / 2 / segments;
  auto add = [&](const VecX& x) { t.push_back({t.back().t + (x - t.back().x).norm() * (1 + 1e-12), x}); };
  for (int k = 0; k < segments; ++k) {
    const double a = std::numbers::pi / 2 - (k + 0.5) * step;
    add(vec({1 + std::cos(a) / std::cos(step / 2), 1 + std::sin(a) / std::cos(step / 2)}));
  }
  add(vec({2, 1}));
  add(vec({2, 0}));
  return t;
}

TEST(StaticBound, InnerApproximationStaysBelowAPlanThatCutsTheCorner) {
  const Scenario sc = io::parseScenario(scenario2d(
      R"([{"id": "C", "shape": {"type": "box", "center": [0, 0], "half_extents": [1, 1]}}])",
      R"(, "speed_norm": "2", "radius": 1.0)", "[0, 2]", "[2, 0]"));
  const Trajectory t = roundTheCorner(16);
  const CheckReport report = checkTrajectory(sc, t);
  ASSERT_TRUE(report.valid) << (report.problems.empty() ? "" : report.problems[0]);
  const double arrival = t.back().t;  // 2 + 32 tan(pi / 128) = 3.5721 s
  const std::optional<double> b = staticArrivalBound(sc);
  ASSERT_TRUE(b);
  EXPECT_LE(*b, arrival);
  // The quarter circle, less the inscribed 32-gon's cut (as above).
  EXPECT_GE(*b, 2.0 + std::numbers::pi / 2 * (1 - std::pow(std::numbers::pi / 32, 2) / 6) - kAllowance);
  // Even the tightest outer approximation of the disc (the circumscribed
  // 32-gon; the planner's corner-cut bodies are larger) gives a path longer
  // than this valid plan: a bound from it would be wrong.
  const std::optional<double> outer = staticPathLength(sc, 1.0, true);
  ASSERT_TRUE(outer);
  EXPECT_GT(*outer, arrival + 1e-3);
}

TEST(StaticBound, ThroughAPointWhereTwoObstaclesTouch) {
  // Two triangles meet only at their apexes (0, 0); the shortest way from
  // (-1, -sqrt 3) to (2, 0) runs through that point (4 m). Its last edge
  // points straight out of the left triangle (not tangent to it), but is
  // tangent to the lower one, whose node keeps it.
  const Scenario sc = io::parseScenario(scenario2d(R"([
      {"id": "L", "shape": {"type": "polygon", "vertices": [[0, 0], [-3, 1.5], [-3, -1.5]]}},
      {"id": "D", "shape": {"type": "polygon",
                            "vertices": [[0, 0], [0.5209445, -2.9544233], [2.2981333, -1.9283628]]}}])",
      R"(, "speed_norm": "2")", "[-1, -1.7320508]", "[2, 0]"));
  const Trajectory through = test::traj({{0, -1, -1.7320508}, {2, 0, 0}, {4, 2, 0}});
  ASSERT_TRUE(checkTrajectory(sc, through).valid);
  const std::optional<double> b = staticArrivalBound(sc);
  ASSERT_TRUE(b);
  EXPECT_LE(*b, 4.0);
  // The bound erodes the bodies by the checker's band, which opens a gap
  // between them; the bodies as they are still touch, and the graph must
  // go through the point.
  const std::optional<double> touching = staticPathLength(sc, 0.0, false);
  ASSERT_TRUE(touching);
  EXPECT_NEAR(*touching, 4.0, 1e-7);  // the start is given to 7 decimals
}

TEST(StaticBound, NeverAboveASolvedPlan) {
  int solved = 0, raised = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    for (double radius : {0.0, 0.25}) {
      const SpeedNorm norm = seed % 2 ? SpeedNorm::kTwo : SpeedNorm::kInf;
      const Scenario sc = staticField(seed, 5 + static_cast<int>(seed % 4) * 5, radius, norm);
      const Plan p = plan(sc);
      if (p.status != PlanStatus::kSolved) continue;
      ++solved;
      const std::optional<double> b = staticArrivalBound(sc);
      if (!b) continue;
      EXPECT_LE(*b, p.arrivalTime() + 1e-9) << sc.name << " radius " << radius;
      EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime() + 1e-9) << sc.name;
      EXPECT_GE(p.stats.at("lower_bound"), *b);
      if (*b >= p.stats.at("lower_bound")) ++raised;
    }
  }
  EXPECT_GE(solved, 70);
  EXPECT_GE(raised, 10);  // the static bound decides on many fields
}

TEST(StaticBound, IsThePlannersLowerBoundForMinTime) {
  const Plan p = plan(wall());
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_GE(p.stats.at("lower_bound"), 10.0 - kAllowance);
  EXPECT_LE(p.stats.at("lower_bound"), p.arrivalTime() + 1e-9);
  EXPECT_NEAR(p.stats.at("optimality_gap"), (p.arrivalTime() - p.stats.at("lower_bound")) / p.arrivalTime(), 1e-12);
}

TEST(StaticBound, GivesUpOnAHugeGraphRatherThanTakingLong) {
  // 3000 static boxes and a disc robot: 36000 nodes, beyond the work the
  // bound may take after a plan; it claims nothing.
  Scenario sc = io::parseScenario(scenario2d("[]", R"(, "radius": 0.05)", "[0.25, 0.25]"));
  sc.robot.goal = vec({29.75, 24.75});
  sc.workspace.min = vec({0, 0});
  sc.workspace.max = vec({30, 25});
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 50; ++j) {
      sc.obstacles.push_back({"b" + std::to_string(i * 50 + j), ShapeKind::kBox,
                              ConvexPolytope::box(vec({0.5 * i + 0.5, 0.5 * j + 0.5}), vec({0.1, 0.1})), {}});
    }
  }
  EXPECT_FALSE(staticArrivalBound(sc));
  // A tenth of them is searched.
  sc.obstacles.erase(sc.obstacles.begin() + 300, sc.obstacles.end());
  EXPECT_TRUE(staticArrivalBound(sc));
}

TEST(StaticBound, FixedTimeBeforeTheWayRoundIsInfeasible) {
  // 25 moving obstacles and a static wall from the floor to y = 8 between
  // start and goal: final_time after the straight line but before the way
  // over the wall. Without the bound the search runs to its time limit
  // (status failed).
  fields::FieldOptions f;
  f.seed = 7;
  f.obstacles = 25;
  f.max_pieces = 3;
  f.speed_ratio = 1.5;
  Scenario sc = fields::generateField(f);
  sc.obstacles.push_back({"wall", ShapeKind::kBox, ConvexPolytope::box(vec({5, 4}), vec({0.2, 4})), {}});
  const std::optional<double> way_round = staticArrivalBound(sc);
  ASSERT_TRUE(way_round);
  const double straight = (sc.robot.goal - sc.robot.start).cwiseAbs().maxCoeff();
  ASSERT_LT(straight + 0.5, *way_round - 0.2);
  PlannerOptions o;
  o.objective = ObjectiveType::kFixedTime;
  o.final_time = *way_round - 0.2;
  o.time_limit_s = 3.0;
  const Plan p = plan(sc, o);
  EXPECT_EQ(p.status, PlanStatus::kInfeasible) << p.reason;
  EXPECT_NE(p.reason.find("final_time"), std::string::npos) << p.reason;
  // Late enough, the bound does not refuse it.
  o.final_time = *way_round + 5.0;
  EXPECT_EQ(plan(sc, o).reason.find("too early"), std::string::npos);
}

}  // namespace
}  // namespace stplan::planner
