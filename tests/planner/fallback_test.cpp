// The planner's fallbacks for fields where the cell search stalls: the
// space-time lattice (a first plan) and the reachable-set bound (a proof
// that no motion exists), and the cells along a given path.
#include <gtest/gtest.h>

#include "lattice_search.h"
#include "path_cells.h"
#include "problem.h"
#include "reachable_set.h"
#include "sequence_lp.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/field_generator.h"
#include "stplan/planner/planner.h"
#include "test_util.h"

namespace stplan::planner {
namespace {

using test::scenario2d;

// A wall as high as the workspace sweeps left at 3 m/s from x = 2 and
// pushes the robot (at x = 0.5, 1 m/s) against the workspace's left side:
// by t = 2/3 s nothing is left. With `gap_top`, the wall spans y in [1, 9]
// only, and a robot at y = 8.7 slips over its top in 0.3 s.
Scenario sweepingWall(bool gap_top) {
  const std::string half_height = gap_top ? "4" : "6";
  const std::string start = gap_top ? "[0.5, 8.7]" : "[0.5, 5]";
  std::string text = scenario2d(R"([{"id": "W", "shape": {"type": "box", "center": [3, 5], "half_extents": [1, )" +
                                    half_height + R"(]}, "motion": [{"duration": 10, "velocity": [-3, 0]}]}])",
                                "", start, "[9, 9.5]");
  const std::string wide = R"("min": [-20, -20], "max": [20, 20])";
  text.replace(text.find(wide), wide.size(), R"("min": [0, 0], "max": [10, 10])");
  return io::parseScenario(text);
}

internal::Problem problemOf(const Scenario& sc) {
  std::string why;
  internal::Problem p = internal::buildProblem(sc, sc.robot.radius + sc.robot.safety_margin, why);
  EXPECT_TRUE(why.empty()) << why;
  return p;
}

internal::LatticeLimits unlimited() {
  internal::LatticeLimits l;
  l.deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  return l;
}

Trajectory toTrajectory(const std::vector<VecX>& points) {
  Trajectory t;
  for (const VecX& z : points) t.push_back({z[2], z.head(2)});
  return t;
}

TEST(ReachableSet, EmptiesWhenAWallPushesTheRobotIntoTheSide) {
  const internal::Problem p = problemOf(sweepingWall(false));
  const internal::ReachResult r = internal::reachableSetEmpties(p, 0.05, 1.0, 50'000'000);
  ASSERT_TRUE(r.empties);
  // The wall's left face reaches x = 0 at 2/3 s; the grid's cells lag by a step or two.
  EXPECT_GE(r.time, 2.0 / 3.0);
  EXPECT_LE(r.time, 2.0 / 3.0 + 0.2);
}

TEST(ReachableSet, StaysOpenWhereTheRobotCanSlipPast) {
  const internal::Problem p = problemOf(sweepingWall(true));
  EXPECT_FALSE(internal::reachableSetEmpties(p, 0.05, 1.0, 5'000'000).empties);
}

// Sound: wherever a plan exists, the bound never claims there is none.
TEST(ReachableSet, NeverEmptiesWhereAPlanExists) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    FieldOptions f;
    f.seed = seed;
    f.obstacles = 30;
    f.speed_ratio = 2.0;
    f.polygons = true;
    const Scenario sc = generateField(f);
    PlannerOptions o;
    o.time_limit_s = 60.0;
    if (plan(sc, o).status != PlanStatus::kSolved) continue;
    ++solved;
    const internal::Problem p = problemOf(sc);
    EXPECT_FALSE(internal::reachableSetEmpties(p, 10.0 / 400, 1.0, 2'000'000).empties) << sc.name;
  }
  EXPECT_GE(solved, 25);
}

TEST(Lattice, SlipsPastTheWallAndTheCellsAlongItImproveThePath) {
  const Scenario sc = sweepingWall(true);
  const internal::Problem p = problemOf(sc);
  internal::LatticePath path = internal::latticePath(p, 0.1, unlimited());
  ASSERT_FALSE(path.points.empty());
  EXPECT_TRUE(checkTrajectory(sc, toTrajectory(path.points)).valid);
  const double lattice_arrival = path.points.back()[2];

  const internal::PathCells along = internal::cellsAlong(p, path.points);
  ASSERT_FALSE(along.cells.empty());
  ASSERT_EQ(along.cells.size() + 1, path.points.size());
  EXPECT_TRUE(checkTrajectory(sc, toTrajectory(path.points)).valid);  // merged, still valid
  std::vector<const internal::Cell*> cells;
  for (const internal::Cell& c : along.cells) cells.push_back(&c);
  const internal::SequenceLp lp = internal::solveSequenceLp(p, p.start, cells, {}, true);
  ASSERT_TRUE(lp.feasible);
  EXPECT_LE(lp.value, lattice_arrival + 1e-9);
  std::vector<VecX> polished{p.start};
  polished.insert(polished.end(), lp.points.begin(), lp.points.end());
  EXPECT_TRUE(checkTrajectory(sc, toTrajectory(polished)).valid);
}

TEST(Lattice, FindsNothingWhereTheWallLeavesNoWay) {
  const internal::Problem p = problemOf(sweepingWall(false));
  const internal::LatticePath path = internal::latticePath(p, 0.1, unlimited());
  EXPECT_TRUE(path.points.empty());
  EXPECT_GT(path.states, 0);
}

// The bench's 200-obstacle fields (bench/planner_bench.cpp --suite scaling).
Scenario scalingField(std::uint64_t seed) {
  FieldOptions f;
  f.seed = seed;
  f.obstacles = 200;
  f.max_pieces = 4;
  f.polygons = true;
  f.speed_ratio = 2.0;
  f.workspace = 20.0;
  return generateField(f);
}

// Seed 5002 squeezes the robot between two obstacles at the start: the cell
// search spent 30 s among thousands of cells at three space-time points
// near the start; the lattice slips through.
TEST(Planner, LatticeFindsTheWayOutOfASqueezeAtTheStart) {
  const Scenario sc = scalingField(5002);
  PlannerOptions o;
  o.time_limit_s = 60.0;
  const Plan p = plan(sc, o);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_GT(p.stats.at("lattice_states"), 0.0);
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).valid);
}

// Seed 5026 crushes the robot within 0.2 s of the start: no cell search
// proves that in 60 s; the reachable-set bound does at once.
TEST(Planner, ProvesACrushAtTheStartInfeasible) {
  const Scenario sc = scalingField(5026);
  PlannerOptions o;
  o.time_limit_s = 60.0;
  const Plan p = plan(sc, o);
  EXPECT_EQ(p.status, PlanStatus::kInfeasible) << p.reason;
  EXPECT_NE(p.reason.find("every position the robot can reach"), std::string::npos) << p.reason;
}

}  // namespace
}  // namespace stplan::planner
