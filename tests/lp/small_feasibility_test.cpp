// smallFeasible() (planner/src/lp/small_feasibility.h) against Clp on seeded
// random regions of 2 to 4 dimensions: random ones, slabs of zero width,
// regions that touch in a point, and duplicate half-spaces. Every clear
// answer must agree; "unsure" is allowed only near the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "lp/lp.h"
#include "lp/small_feasibility.h"

namespace stplan::planner::internal {
namespace {

using Vec = std::array<double, kMaxSmallDim>;

struct Region {
  int dim = 3;
  Vec lo{}, hi{};
  std::vector<HalfSpace> hs;
};

bool clpFeasible(const Region& r) {
  LinearProgram lp;
  lp.useClpOnly();
  for (int c = 0; c < r.dim; ++c) lp.addColumn(r.lo[c], r.hi[c], 0.0);
  std::vector<int> cols(r.dim);
  std::vector<double> vals(r.dim);
  for (int c = 0; c < r.dim; ++c) cols[c] = c;
  for (const HalfSpace& h : r.hs) {
    for (int c = 0; c < r.dim; ++c) vals[c] = h.a[c];
    lp.addRow(cols, vals, h.b, LinearProgram::kInf);
  }
  const LinearProgram::Status s = lp.solve();
  EXPECT_TRUE(s == LinearProgram::Status::kOptimal || s == LinearProgram::Status::kInfeasible);
  return s == LinearProgram::Status::kOptimal;
}

// Half-spaces through random points of the box with random normals, some
// facing the box's centre and some away: about half the regions are empty.
Region randomRegion(std::mt19937& rng, int dim, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Region r;
  r.dim = dim;
  for (int c = 0; c < dim; ++c) {
    r.lo[c] = -10.0 * (1.0 + std::fabs(u(rng)));
    r.hi[c] = 10.0 * (1.0 + std::fabs(u(rng)));
  }
  for (int i = 0; i < count; ++i) {
    HalfSpace h;
    Vec at{};
    for (int c = 0; c < dim; ++c) {
      h.a[c] = u(rng);
      at[c] = 8.0 * u(rng);
    }
    for (int c = 0; c < dim; ++c) h.b += h.a[c] * at[c];
    r.hs.push_back(h);
  }
  return r;
}

void expectAgreement(const Region& r, int& unsure, const char* what, int i) {
  const Feasibility f = smallFeasible(r.dim, r.lo, r.hi, r.hs);
  if (f == Feasibility::kUnsure) {
    ++unsure;
    return;
  }
  EXPECT_EQ(f == Feasibility::kFeasible, clpFeasible(r)) << what << " " << i << " dim " << r.dim;
}

TEST(SmallFeasibility, RandomRegionsAgreeWithClp) {
  std::mt19937 rng(11);
  int unsure = 0, feasible = 0, total = 0;
  for (int i = 0; i < 3000; ++i) {
    const int dim = 2 + i % 3;
    const Region r = randomRegion(rng, dim, 1 + static_cast<int>(rng() % 16));
    expectAgreement(r, unsure, "random", i);
    feasible += smallFeasible(r.dim, r.lo, r.hi, r.hs) == Feasibility::kFeasible ? 1 : 0;
    ++total;
  }
  EXPECT_GT(feasible, total / 5);
  EXPECT_LT(feasible, total * 4 / 5);
  EXPECT_EQ(unsure, 0);
}

TEST(SmallFeasibility, DegenerateRegionsAgreeWithClp) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int unsure = 0;
  for (int i = 0; i < 1500; ++i) {
    const int dim = 2 + i % 3;
    Region r = randomRegion(rng, dim, 2 + static_cast<int>(rng() % 12));
    const HalfSpace& h = r.hs[0];
    switch (i % 3) {
      case 0: {  // a slab of width 0 (h and its opposite), or a hair beyond
        HalfSpace opposite;
        for (int c = 0; c < dim; ++c) opposite.a[c] = -h.a[c];
        opposite.b = -h.b + (i % 2 ? 0.0 : 1e-6);
        r.hs.push_back(opposite);
        break;
      }
      case 1: {  // every half-space through one point: they meet there at least
        Vec at{};
        for (int c = 0; c < dim; ++c) at[c] = 5.0 * u(rng);
        for (HalfSpace& g : r.hs) {
          g.b = 0.0;
          for (int c = 0; c < dim; ++c) g.b += g.a[c] * at[c];
        }
        break;
      }
      default:  // duplicates
        r.hs.push_back(h);
        r.hs.push_back(r.hs[1]);
        break;
    }
    expectAgreement(r, unsure, "degenerate", i);
    if (i % 3 == 1) { EXPECT_NE(smallFeasible(r.dim, r.lo, r.hi, r.hs), Feasibility::kInfeasible) << i; }
  }
  EXPECT_LT(unsure, 150);
}

TEST(SmallFeasibility, BoxesAloneAndEmptyBoxes) {
  Region r;
  r.dim = 4;
  r.lo = {0, 0, 0, 0};
  r.hi = {1, 1, 1, 1};
  EXPECT_EQ(smallFeasible(r.dim, r.lo, r.hi, r.hs), Feasibility::kFeasible);
  HalfSpace beyond;  // x0 + x1 + x2 + x3 >= 4.5: outside the unit box
  beyond.a = {1, 1, 1, 1};
  beyond.b = 4.5;
  r.hs.push_back(beyond);
  EXPECT_EQ(smallFeasible(r.dim, r.lo, r.hi, r.hs), Feasibility::kInfeasible);
  r.hs[0].b = 4.0;  // only the corner (1, 1, 1, 1)
  EXPECT_EQ(smallFeasible(r.dim, r.lo, r.hi, r.hs), Feasibility::kFeasible);
}

}  // namespace
}  // namespace stplan::planner::internal
