// The planner's fallbacks for fields where the cell search stalls: the
// space-time lattice (a first plan) and the reachable-set bound (a proof
// that no motion exists), and the cells along a given path.
#include <gtest/gtest.h>

#include "search/cell_search.h"
#include "search/lattice_search.h"
#include "search/path_cells.h"
#include "search/problem.h"
#include "search/reachable_set.h"
#include "search/sequence_lp.h"
#include "stplan/io/io.h"
#include "stplan/planner/checker.h"
#include "stplan/fields/generator.h"
#include "stplan/planner/planner.h"
#include "test_util.h"
#include "search/trajectory_of.h"

namespace stplan::planner {
namespace {

using fields::FieldOptions;
using fields::generateField;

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

internal::Budget inAMinute() {
  internal::Budget b;
  b.deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  return b;
}

internal::LatticeLimits unlimited() {
  internal::LatticeLimits l;
  l.budget.deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  return l;
}

// As the planner hands its candidates to the checker.
Trajectory toTrajectory(const std::vector<VecX>& points) {
  return internal::trajectoryOf(points, static_cast<int>(points.front().size()) - 1);
}

// The lattice path, then the LP over the cells along it: both valid, the
// LP no worse (`value_of_path`: the path's objective value).
void expectLatticePlan(const Scenario& sc, double spacing, double value_of_path(const std::vector<VecX>&)) {
  const internal::Problem p = problemOf(sc);
  internal::LatticePath path = internal::latticePath(p, spacing, unlimited());
  ASSERT_FALSE(path.points.empty()) << sc.name << " norm " << static_cast<int>(sc.robot.speed_norm)
                                    << " objective " << static_cast<int>(sc.objective.type) << " states " << path.states;
  EXPECT_TRUE(checkTrajectory(sc, toTrajectory(path.points)).valid) << sc.name;
  const double path_value = value_of_path(path.points);
  const internal::PathCells along = internal::cellsAlong(p, path.points);
  ASSERT_FALSE(along.cells.empty()) << sc.name;
  ASSERT_EQ(along.cells.size() + 1, path.points.size());
  EXPECT_TRUE(checkTrajectory(sc, toTrajectory(path.points)).valid) << sc.name;  // merged, still valid
  std::vector<const internal::Cell*> cells;
  for (const internal::Cell& c : along.cells) cells.push_back(&c);
  const internal::SequenceLp lp = internal::solveSequenceLp(p, p.start, cells, {}, true);
  ASSERT_TRUE(lp.feasible) << sc.name;
  EXPECT_LE(lp.value, path_value + 1e-9) << sc.name;
  std::vector<VecX> polished{p.start};
  polished.insert(polished.end(), lp.points.begin(), lp.points.end());
  EXPECT_TRUE(checkTrajectory(sc, toTrajectory(polished)).valid) << sc.name;
}

double arrivalOf(const std::vector<VecX>& points) { return points.back()[points.back().size() - 1]; }

// A 10 m field of `obstacles` moving up to twice the robot's speed.
Scenario fastField(std::uint64_t seed, int obstacles, bool polygons, double radius) {
  FieldOptions f;
  f.seed = seed;
  f.obstacles = obstacles;
  f.speed_ratio = 2.0;
  f.polygons = polygons;
  f.radius = radius;
  return generateField(f);
}

TEST(ReachableSet, EmptiesWhenAWallPushesTheRobotIntoTheSide) {
  const internal::Problem p = problemOf(sweepingWall(false));
  const internal::ReachResult r = internal::reachableSetEmpties(p, 0.05, 1.0, 50'000'000, inAMinute());
  ASSERT_TRUE(r.empties);
  // The wall's left face reaches x = 0 at 2/3 s; the grid's cells lag by a step or two.
  EXPECT_GE(r.time, 2.0 / 3.0);
  EXPECT_LE(r.time, 2.0 / 3.0 + 0.2);
}

TEST(ReachableSet, EmptiesWhenAWallPushesTheRobotIntoTheSideIn3D) {
  const Scenario sc = io::parseScenario(R"({"format": "stplan-scenario/1", "name": "wall3d",
    "workspace": {"min": [0, 0, 0], "max": [10, 10, 10]},
    "robot": {"start": [0.5, 5, 5], "goal": [9, 9, 9], "vmax": 1.0},
    "obstacles": [{"id": "W", "shape": {"type": "box", "center": [3, 5, 5], "half_extents": [1, 6, 6]},
                   "motion": [{"duration": 10, "velocity": [-3, 0, 0]}]}]})");
  const internal::Problem p = problemOf(sc);
  const internal::ReachResult r = internal::reachableSetEmpties(p, 0.1, 1.0, 50'000'000, inAMinute());
  ASSERT_TRUE(r.empties);
  EXPECT_GE(r.time, 2.0 / 3.0);
  EXPECT_LE(r.time, 2.0 / 3.0 + 0.3);
}

// Two walls close on the robot from both sides and stop overlapping by
// 2 cm inside the grid cell that holds the start (cells centred on it):
// neither holds that cell alone; its halves, one each, do.
TEST(ReachableSet, EmptiesWhenTwoObstaclesCloseAGapInsideOneCell) {
  std::string text = scenario2d(R"([
      {"id": "L", "shape": {"type": "box", "center": [3, 5], "half_extents": [1, 6]},
       "motion": [{"duration": 0.505, "velocity": [2, 0]}]},
      {"id": "R", "shape": {"type": "box", "center": [7, 5], "half_extents": [1, 6]},
       "motion": [{"duration": 0.505, "velocity": [-2, 0]}]}])",
                                "", "[5, 5]", "[9, 9]");
  const std::string wide = R"("min": [-20, -20], "max": [20, 20])";
  text.replace(text.find(wide), wide.size(), R"("min": [0, 0], "max": [10, 10])");
  const internal::Problem p = problemOf(io::parseScenario(text));
  const internal::ReachResult r = internal::reachableSetEmpties(p, 0.05, 1.0, 50'000'000, inAMinute());
  ASSERT_TRUE(r.empties);
  EXPECT_GE(r.time, 0.5);
  EXPECT_LE(r.time, 0.6);
}

TEST(ReachableSet, StaysOpenWhereTheRobotCanSlipPast) {
  const internal::Problem p = problemOf(sweepingWall(true));
  EXPECT_FALSE(internal::reachableSetEmpties(p, 0.05, 1.0, 5'000'000, inAMinute()).empties);
}

// Sound: wherever a plan exists, the bound never claims there is none.
TEST(ReachableSet, NeverEmptiesWhereAPlanExists) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const Scenario sc = fastField(seed, 30, true, seed % 2 ? 0.2 : 0.0);  // disc: grown pieces with corner cuts
    PlannerOptions o;
    o.time_limit_s = 60.0;
    if (plan(sc, o).status != PlanStatus::kSolved) continue;
    ++solved;
    const internal::Problem p = problemOf(sc);
    for (double spacing : {10.0 / 400, 10.0 / 1600}) {
      EXPECT_FALSE(internal::reachableSetEmpties(p, spacing, 1.0, 2'000'000, inAMinute()).empties) << sc.name;
    }
  }
  EXPECT_GE(solved, 25);
}

TEST(Lattice, SlipsPastTheWallAndTheCellsAlongItImproveThePath) {
  expectLatticePlan(sweepingWall(true), 0.1, arrivalOf);
}

// The same code for the other norms, objectives and 3D.
TEST(Lattice, PlansUnderTheEuclideanLimitWithAFixedArrivalAndIn3D) {
  Scenario euclid = sweepingWall(true);
  euclid.robot.speed_norm = SpeedNorm::kTwo;
  expectLatticePlan(euclid, 0.1, arrivalOf);

  Scenario fixed = sweepingWall(true);
  fixed.objective.type = ObjectiveType::kFixedTime;
  fixed.objective.final_time = 30.0;
  expectLatticePlan(fixed, 0.1, [](const std::vector<VecX>& z) {
    EXPECT_DOUBLE_EQ(arrivalOf(z), 30.0);
    return kForever;  // the LP minimises length here: the fixed arrival is what is checked
  });

  expectLatticePlan(io::readScenarioFile(test::sourcePath("scenarios/space3d.json")), 0.1, arrivalOf);
}

// Random fields moved away from the origin, the robot starting late and
// the disc and the Euclidean limit mixed in: whatever the lattice finds, and
// the LP along it, is a valid plan.
TEST(Lattice, PathsAreValidAnywhereAndAnytime) {
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    Scenario sc = fastField(seed, 15, seed % 2 == 0, seed % 3 == 0 ? 0.25 : 0.0);
    const VecX shift = test::vec({-37.5, 12.25});
    sc.workspace.min += shift;
    sc.workspace.max += shift;
    sc.robot.start += shift;
    sc.robot.goal += shift;
    for (Obstacle& o : sc.obstacles) o.body = o.body.translated(shift);
    sc.robot.start_time = 0.75;
    if (seed % 4 == 1) sc.robot.speed_norm = SpeedNorm::kTwo;
    std::string why;
    const internal::Problem p = internal::buildProblem(sc, sc.robot.radius + sc.robot.safety_margin, why);
    if (!why.empty()) continue;  // the start is covered at 0.75 s, or the goal for ever
    internal::LatticeLimits limits = unlimited();
    limits.max_states = 200'000;
    internal::LatticePath path = internal::latticePath(p, 0.1, limits);
    if (path.points.empty()) continue;
    ++found;
    EXPECT_DOUBLE_EQ(path.points.front()[2], 0.75);
    EXPECT_TRUE(checkTrajectory(sc, toTrajectory(path.points)).valid) << sc.name;
    const internal::PathCells along = internal::cellsAlong(p, path.points);
    if (along.cells.empty()) continue;
    std::vector<const internal::Cell*> cells;
    for (const internal::Cell& c : along.cells) cells.push_back(&c);
    const internal::SequenceLp lp = internal::solveSequenceLp(p, p.start, cells, {}, true);
    ASSERT_TRUE(lp.feasible) << sc.name;
    std::vector<VecX> polished{p.start};
    polished.insert(polished.end(), lp.points.begin(), lp.points.end());
    const CheckReport rep = checkTrajectory(sc, toTrajectory(polished));
    EXPECT_TRUE(rep.valid) << sc.name << ": " << (rep.problems.empty() ? "" : rep.problems[0]);
  }
  EXPECT_GE(found, 30);
}

TEST(Lattice, FindsNothingWhereTheWallLeavesNoWay) {
  const internal::Problem p = problemOf(sweepingWall(false));
  const internal::LatticePath path = internal::latticePath(p, 0.1, unlimited());
  EXPECT_TRUE(path.points.empty());
  EXPECT_GT(path.states, 0);
}

// The lattice plan is handed to the cell search as an incumbent: it returns
// a better plan, or none (kFound without points) when it finds none.
TEST(CellSearch, ImprovesOnAnIncumbentOrReturnsNoPlan) {
  Scenario sc = io::readScenarioFile(test::sourcePath("scenarios/figure4.json"));
  sc.robot.vmax = 1.5;  // the plan: 4.00 s
  const internal::Problem p = problemOf(sc);
  internal::SearchLimits limits;
  limits.budget.deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  internal::SearchStrategy strategy;
  auto accept = [&](const std::vector<VecX>& z) { return checkTrajectory(sc, toTrajectory(z)).valid; };

  strategy.incumbent = 4.5;
  const internal::SearchResult better = internal::searchCells(p, limits, strategy, accept);
  ASSERT_EQ(better.status, internal::SearchStatus::kFound);
  ASSERT_FALSE(better.points.empty());
  EXPECT_LT(better.value, 4.5);
  EXPECT_NEAR(better.points.back()[2], better.value, 1e-9);

  strategy.incumbent = 3.9;  // below the 4 s optimum (goal uncovered at t = 4 s)
  const internal::SearchResult none = internal::searchCells(p, limits, strategy, accept);
  EXPECT_EQ(none.status, internal::SearchStatus::kFound);
  EXPECT_TRUE(none.points.empty());
}

// The bench's 200-obstacle field `seed` (bench/planner_bench.cpp --suite
// scaling), planned with a minute's limit.
Plan planScalingField(std::uint64_t seed, Scenario& sc) {
  FieldOptions f;
  f.seed = seed;
  f.obstacles = 200;
  f.max_pieces = 4;
  f.polygons = true;
  f.speed_ratio = 2.0;
  f.workspace = 20.0;
  sc = generateField(f);
  PlannerOptions o;
  o.time_limit_s = 60.0;
  return plan(sc, o);
}

// Seed 5002 squeezes the robot between two obstacles at the start: the cell
// search spent 30 s among thousands of cells at three space-time points
// near the start; the lattice slips through.
TEST(Planner, LatticeFindsTheWayOutOfASqueezeAtTheStart) {
  Scenario sc;
  const Plan p = planScalingField(5002, sc);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_GT(p.stats.at("lattice_states"), 0.0);
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).valid);
}

// The paper suite's field-50-seed1036: the robot hides in a 5 cm strip
// along the wall while two boxes pass, around t = 1.2 s; only the finest
// lattice (1/800 of the side) has a path through (before: failed at 10 s).
TEST(Planner, FinestLatticeThreadsANarrowEscape) {
  FieldOptions f;
  f.seed = 1036;
  f.obstacles = 50;
  const Scenario sc = generateField(f);
  PlannerOptions o;
  o.time_limit_s = 60.0;
  const Plan p = plan(sc, o);
  ASSERT_EQ(p.status, PlanStatus::kSolved) << p.reason;
  EXPECT_TRUE(checkTrajectory(sc, p.trajectory).valid);
}

// Seed 5026 crushes the robot within 0.2 s of the start: no cell search
// proves that in 60 s; the reachable-set bound does at once.
TEST(Planner, ProvesACrushAtTheStartInfeasible) {
  Scenario sc;
  const Plan p = planScalingField(5026, sc);
  EXPECT_EQ(p.status, PlanStatus::kInfeasible) << p.reason;
  EXPECT_NE(p.reason.find("every position the robot can reach"), std::string::npos) << p.reason;
}

}  // namespace
}  // namespace stplan::planner
