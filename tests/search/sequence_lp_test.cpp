// The properties of the sequence LP that let the cell search do without
// the LP of a move at a transition point (cell_search.cpp, CellSearch::extendedCell()
// and pushSlid()): when the new face keeps the parent's last waypoint z_k
// off too, the child's LP has the parent's value, attained by z_(k+1) = z_k
// and by the farthest point of the parent's relaxed last segment inside
// both cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "search/problem.h"
#include "search/sequence_lp.h"
#include "stplan/fields/generator.h"

namespace stplan::planner {
namespace {

using fields::FieldOptions;
using fields::generateField;

using internal::Cell;

// The face of piece j that z is farthest outside of.
std::uint16_t locatedFace(const internal::Problem& p, int j, const VecX& z) {
  int best = 0;
  for (int f = 1; f < static_cast<int>(p.pieces[j].faces.size()); ++f) {
    if (internal::faceValue(p, j, f, z) > internal::faceValue(p, j, best, z)) best = f;
  }
  return static_cast<std::uint16_t>(best);
}

// Length of a -> b in the LP's polygonal norm.
double length(const internal::Problem& p, const VecX& a, const VecX& b) {
  double l = 0.0;
  for (const VecX& dir : p.length_dirs) l = std::max(l, dir.dot(b.head(p.dim) - a.head(p.dim)));
  return l;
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
            const double tol = 1e-9 * std::max(1.0, parent.value);
            EXPECT_NEAR(lp.value, parent.value, tol) << "seed " << seed << " depth " << depth << " piece " << j;
            // The slid point: in both cells, and the rest of the way from it costs nothing more.
            const VecX& g = parent.points.back();
            double s = 1.0;
            for (int i = 0; i < n; ++i) {
              for (const int face : {cells.back()[i], child.back()[i]}) {
                const double v0 = std::max(0.0, internal::faceValue(p, i, face, zk));
                const double v1 = internal::faceValue(p, i, face, g);
                if (v1 < 0.0) s = std::min(s, v0 / (v0 - v1));
              }
            }
            const VecX slid = zk + s * (g - zk);
            for (int i = 0; i < n; ++i) {
              EXPECT_GE(internal::faceValue(p, i, cells.back()[i], slid), -1e-9);
              EXPECT_GE(internal::faceValue(p, i, child.back()[i], slid), -1e-9);
            }
            // (For min_distance the value also holds 1e-6 T, which the rest from z' need not match.)
            if (objective != ObjectiveType::kMinDistance) {
              const Cell& last = child.back();
              const internal::SequenceLp rest = internal::solveSequenceLp(p, slid, {&last}, {}, false);
              ASSERT_TRUE(rest.feasible);
              double before = 0.0;  // the length up to z' (the distance objectives' value counts it)
              if (objective != ObjectiveType::kMinTime) {
                const VecX* a = &p.start;
                for (int i = 0; i < k; ++i) {
                  before += length(p, *a, parent.points[i]);
                  a = &parent.points[i];
                }
                before += length(p, zk, slid);
              }
              EXPECT_NEAR(before + rest.value, parent.value, tol) << "seed " << seed << " depth " << depth;
            }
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
