// The property of the sequence LP that lets the cell search skip the LP of
// a move at a transition point (cell_search.cpp, extended()): when the new
// face keeps the parent's last waypoint z_k off too, the child's LP has
// the parent's value, and z_(k+1) = z_k attains it.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "problem.h"
#include "sequence_lp.h"
#include "stplan/planner/field_generator.h"

namespace stplan::planner {
namespace {

using internal::Cell;

// The face of piece j that z is farthest outside of.
std::uint16_t locatedFace(const internal::Problem& p, int j, const VecX& z) {
  int best = 0;
  for (int f = 1; f < static_cast<int>(p.pieces[j].faces.size()); ++f) {
    if (internal::faceValue(p, j, f, z) > internal::faceValue(p, j, best, z)) best = f;
  }
  return static_cast<std::uint16_t>(best);
}

internal::SequenceLp solve(const internal::Problem& p, const std::vector<Cell>& cells) {
  std::vector<const Cell*> ptrs;
  for (const Cell& c : cells) ptrs.push_back(&c);
  return internal::solveSequenceLp(p, p.start, ptrs, {}, false);
}

void expectMovesAtTransitionPointsKeepTheValue(ObjectiveType objective, SpeedNorm norm) {
  int checked = 0;
  std::mt19937 rng(7);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    FieldOptions o;
    o.seed = seed;
    o.obstacles = 12;
    Scenario sc = generateField(o);
    sc.objective.type = objective;
    if (objective == ObjectiveType::kFixedTime) sc.objective.final_time = 40.0;
    sc.robot.speed_norm = norm;
    std::string why;
    const internal::Problem p = internal::buildProblem(sc, 0.0, why);
    ASSERT_TRUE(why.empty()) << why;
    const int n = static_cast<int>(p.pieces.size());
    Cell root(n);
    for (int j = 0; j < n; ++j) root[j] = locatedFace(p, j, p.start);
    std::vector<Cell> cells{root};
    internal::SequenceLp parent = solve(p, cells);
    ASSERT_TRUE(parent.feasible) << "seed " << seed;
    // A random walk of moves; at each step every move at the transition point.
    for (int depth = 0; depth < 6; ++depth) {
      const int k = static_cast<int>(cells.size()) - 1;
      const VecX zk = k == 0 ? p.start : parent.points[k - 1];
      std::vector<std::vector<Cell>> feasible_children;
      std::vector<internal::SequenceLp> their_lps;
      for (int j = 0; j < n; ++j) {
        for (int f = 0; f < static_cast<int>(p.pieces[j].faces.size()); ++f) {
          if (f == cells.back()[j]) continue;
          std::vector<Cell> child = cells;
          child.push_back(cells.back());
          child.back()[j] = static_cast<std::uint16_t>(f);
          const internal::SequenceLp lp = solve(p, child);
          if (internal::faceValue(p, j, f, zk) >= 0.0) {
            ASSERT_TRUE(lp.feasible) << "seed " << seed << " depth " << depth;
            EXPECT_NEAR(lp.value, parent.value, 1e-9 * std::max(1.0, parent.value))
                << "seed " << seed << " depth " << depth << " piece " << j << " face " << f;
            ++checked;
          }
          if (lp.feasible) {
            feasible_children.push_back(std::move(child));
            their_lps.push_back(lp);
          }
        }
      }
      if (feasible_children.empty()) break;
      const std::size_t pick = rng() % feasible_children.size();
      cells = feasible_children[pick];
      parent = their_lps[pick];
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(SequenceLp, MovesAtTransitionPointsKeepTheMinimumTime) {
  expectMovesAtTransitionPointsKeepTheValue(ObjectiveType::kMinTime, SpeedNorm::kInf);
}

TEST(SequenceLp, MovesAtTransitionPointsKeepTheValueOfEveryObjectiveAndNorm) {
  expectMovesAtTransitionPointsKeepTheValue(ObjectiveType::kMinDistance, SpeedNorm::kTwo);
  expectMovesAtTransitionPointsKeepTheValue(ObjectiveType::kFixedTime, SpeedNorm::kInf);
}

}  // namespace
}  // namespace stplan::planner
