// The dense dual simplex (planner/src/lp/dense_lp.h) against Clp
// (LinearProgram::useClpOnly) on seeded random LPs of the planner's shapes:
// random feasible and infeasible ones, degenerate vertices, free columns,
// the lazy pattern (rows added in rounds, warm re-solves), the sequence-LP
// structure, and large coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "lp/dense_lp.h"
#include "lp/lp.h"

namespace stplan::planner::internal {
namespace {

constexpr double kInf = LinearProgram::kInf;

struct Row {
  std::vector<int> cols;
  std::vector<double> vals;
  double lo = -kInf, hi = kInf;
};

struct Lp {
  std::vector<double> lo, hi, cost;
  std::vector<Row> rows;
  int n() const { return static_cast<int>(lo.size()); }
};

double activity(const Row& r, const std::vector<double>& x) {
  double a = 0.0;
  for (std::size_t q = 0; q < r.cols.size(); ++q) a += r.vals[q] * x[r.cols[q]];
  return a;
}

// Largest violation of any bound or row, relative to the size of its terms.
double worstViolation(const Lp& lp, const std::vector<double>& x) {
  double xmax = 1.0;
  for (double v : x) xmax = std::max(xmax, std::fabs(v));
  double worst = 0.0;
  for (int j = 0; j < lp.n(); ++j) {
    if (lp.lo[j] > -kInf) worst = std::max(worst, (lp.lo[j] - x[j]) / (std::fabs(lp.lo[j]) + xmax));
    if (lp.hi[j] < kInf) worst = std::max(worst, (x[j] - lp.hi[j]) / (std::fabs(lp.hi[j]) + xmax));
  }
  for (const Row& r : lp.rows) {
    double g = 0.0;
    for (double v : r.vals) g += std::fabs(v);
    const double a = activity(r, x);
    if (r.lo > -kInf) worst = std::max(worst, (r.lo - a) / (std::fabs(r.lo) + g * xmax));
    if (r.hi < kInf) worst = std::max(worst, (a - r.hi) / (std::fabs(r.hi) + g * xmax));
  }
  return worst;
}

void load(const Lp& lp, LinearProgram& out, std::size_t first_row = 0) {
  if (first_row == 0) {
    for (int j = 0; j < lp.n(); ++j) out.addColumn(lp.lo[j], lp.hi[j], lp.cost[j]);
  }
  for (std::size_t i = first_row; i < lp.rows.size(); ++i) {
    out.addRow(lp.rows[i].cols, lp.rows[i].vals, lp.rows[i].lo, lp.rows[i].hi);
  }
}

void load(const Lp& lp, DenseLp& out, std::size_t first_row = 0) {
  if (first_row == 0) {
    for (int j = 0; j < lp.n(); ++j) out.addColumn(lp.lo[j], lp.hi[j], lp.cost[j]);
  }
  for (std::size_t i = first_row; i < lp.rows.size(); ++i) {
    const Row& r = lp.rows[i];
    out.addRow(r.cols.data(), r.vals.data(), static_cast<int>(r.cols.size()), r.lo, r.hi);
  }
}

struct Reference {
  LinearProgram::Status status;
  double objective = 0.0;
};

Reference clpFromScratch(const Lp& lp) {
  LinearProgram clp;
  clp.useClpOnly();
  load(lp, clp);
  Reference r{clp.solve()};
  r.objective = clp.objective();
  return r;
}

LinearProgram::Status asLp(DenseLp::Status s) {
  switch (s) {
    case DenseLp::Status::kOptimal: return LinearProgram::Status::kOptimal;
    case DenseLp::Status::kInfeasible: return LinearProgram::Status::kInfeasible;
    default: return LinearProgram::Status::kError;
  }
}

// Tallies over a test, printed at its end.
struct Tally {
  int optimal = 0, infeasible = 0, errors = 0;
  long pivots = 0;
  void print(const char* what) const {
    std::printf("[ %s ] dense: %d optimal, %d infeasible, %d kError (Clp fallback), %ld pivots\n", what, optimal,
                infeasible, errors, pivots);
  }
};

// Compares the dense result with Clp from scratch; `dense_status` may be
// kError only if `allow_error` (the caller's Clp fallback then answers).
void expectAgrees(const Lp& lp, DenseLp::Status dense_status, const DenseLp& dense, Tally& tally,
                  const std::string& what, bool allow_error = false, double rel_tol = 1e-7) {
  const Reference ref = clpFromScratch(lp);
  tally.pivots += dense.iterations();
  if (dense_status == DenseLp::Status::kError) {
    ++tally.errors;
    EXPECT_TRUE(allow_error) << what << ": dense kError: " << dense.error();
    return;
  }
  ASSERT_EQ(asLp(dense_status), ref.status) << what;
  if (dense_status == DenseLp::Status::kInfeasible) {
    ++tally.infeasible;
    return;
  }
  ++tally.optimal;
  const std::vector<double> x(dense.solution().data(), dense.solution().data() + dense.solution().size());
  EXPECT_LE(worstViolation(lp, x), 1e-9) << what;
  EXPECT_NEAR(dense.objective(), ref.objective, rel_tol * std::max(1.0, std::fabs(ref.objective))) << what;
  double cx = 0.0;
  for (int j = 0; j < lp.n(); ++j) cx += lp.cost[j] * x[j];
  EXPECT_NEAR(cx, dense.objective(), 1e-9 * std::max(1.0, std::fabs(cx))) << what;
}

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  bool chance(double p) { return uni(0.0, 1.0) < p; }

  // Columns with finite bounds around `scale`, and a point x0 inside them.
  void columns(Lp& lp, int n, double scale, std::vector<double>& x0) {
    x0.resize(n);
    for (int j = 0; j < n; ++j) {
      const double a = uni(-scale, scale), w = chance(0.05) ? 0.0 : uni(0.0, scale);
      lp.lo.push_back(a);
      lp.hi.push_back(a + w);
      x0[j] = a + uni(0.0, 1.0) * w;
      const double r = uni(0.0, 1.0);
      lp.cost.push_back(r < 0.3 ? 0.0 : (r < 0.4 ? integer(-2, 2) : uni(-1.0, 1.0)));
    }
  }

  Row sparseRow(int n, int max_nnz) {
    Row r;
    const int nnz = integer(1, std::min(n, max_nnz));
    while (static_cast<int>(r.cols.size()) < nnz) {
      const int c = integer(0, n - 1);
      if (std::find(r.cols.begin(), r.cols.end(), c) != r.cols.end()) continue;
      r.cols.push_back(c);
      r.vals.push_back(chance(0.3) ? static_cast<double>(integer(-3, 3) | 1) : uni(-2.0, 2.0));
    }
    return r;
  }

  // A row that x0 satisfies: one- or two-sided, sometimes an equality.
  Row feasibleRow(int n, const std::vector<double>& x0, double scale) {
    Row r = sparseRow(n, 8);
    const double a = activity(r, x0);
    const double kind = uni(0.0, 1.0);
    if (kind < 0.4) {
      r.lo = a - uni(0.0, 0.5) * scale;
    } else if (kind < 0.8) {
      r.hi = a + uni(0.0, 0.5) * scale;
    } else if (kind < 0.95) {
      r.lo = a - uni(0.0, 0.3) * scale;
      r.hi = a + uni(0.0, 0.3) * scale;
    } else {
      r.lo = r.hi = a;
    }
    return r;
  }
};

// Feasible by construction: every row holds at *x0 (inside the bounds).
Lp randomFeasible(Gen& g, int n, int m, double scale = 10.0, std::vector<double>* x0_out = nullptr) {
  Lp lp;
  std::vector<double> x0;
  g.columns(lp, n, scale, x0);
  if (x0_out) *x0_out = x0;
  for (int i = 0; i < m; ++i) lp.rows.push_back(g.feasibleRow(n, x0, scale));
  return lp;
}

TEST(DenseLp, RandomFeasibleAgreesWithClp) {
  Tally tally;
  for (int seed = 0; seed < 1500; ++seed) {
    Gen g(seed);
    const int n = g.integer(2, 60), m = g.integer(0, 300);
    Lp lp = randomFeasible(g, n, m);
    // Feasibility programs (transition.cpp): every pivot is dual degenerate.
    if (seed % 10 == 0) std::fill(lp.cost.begin(), lp.cost.end(), 0.0);
    DenseLp dense;
    load(lp, dense);
    const DenseLp::Status s = dense.solve();
    expectAgrees(lp, s, dense, tally, "seed " + std::to_string(seed));
    EXPECT_EQ(s, DenseLp::Status::kOptimal) << "seed " << seed;  // feasible by construction
  }
  tally.print("feasible");
}

TEST(DenseLp, RandomInfeasibleAgreesWithClp) {
  Tally tally;
  for (int seed = 0; seed < 1000; ++seed) {
    Gen g(10000 + seed);
    const int n = g.integer(2, 60), m = g.integer(1, 300);
    Lp lp = randomFeasible(g, n, m);
    // Two feasible rows, then their sum pushed beyond their combined range.
    Row a = g.feasibleRow(n, std::vector<double>(n, 0.0), 10.0);
    a.lo = -kInf;
    a.hi = g.uni(-5.0, 5.0);
    Row b = g.sparseRow(n, 4);
    b.lo = -kInf;
    b.hi = g.uni(-5.0, 5.0);
    Row sum;
    for (const Row* r : {&a, &b}) {
      for (std::size_t q = 0; q < r->cols.size(); ++q) {
        sum.cols.push_back(r->cols[q]);
        sum.vals.push_back(r->vals[q]);
      }
    }
    // Merge duplicate columns.
    Row merged;
    for (std::size_t q = 0; q < sum.cols.size(); ++q) {
      auto it = std::find(merged.cols.begin(), merged.cols.end(), sum.cols[q]);
      if (it == merged.cols.end()) {
        merged.cols.push_back(sum.cols[q]);
        merged.vals.push_back(sum.vals[q]);
      } else {
        merged.vals[it - merged.cols.begin()] += sum.vals[q];
      }
    }
    merged.lo = a.hi + b.hi + g.uni(0.01, 1.0);
    const int where = g.integer(0, static_cast<int>(lp.rows.size()));
    lp.rows.insert(lp.rows.begin() + where, merged);
    lp.rows.insert(lp.rows.begin() + g.integer(0, static_cast<int>(lp.rows.size())), a);
    lp.rows.insert(lp.rows.begin() + g.integer(0, static_cast<int>(lp.rows.size())), b);
    DenseLp dense;
    load(lp, dense);
    const DenseLp::Status s = dense.solve();
    expectAgrees(lp, s, dense, tally, "seed " + std::to_string(seed));
    EXPECT_EQ(s, DenseLp::Status::kInfeasible) << "seed " << seed;
  }
  tally.print("infeasible");
}

// Rows around random points with no common point guaranteed: either status.
TEST(DenseLp, RandomUnknownStatusAgreesWithClp) {
  Tally tally;
  for (int seed = 0; seed < 1000; ++seed) {
    Gen g(20000 + seed);
    const int n = g.integer(2, 30), m = g.integer(1, 200);
    Lp lp;
    std::vector<double> x0;
    g.columns(lp, n, 10.0, x0);
    for (int i = 0; i < m; ++i) {
      std::vector<double> xi(n);
      for (int j = 0; j < n; ++j) xi[j] = g.uni(lp.lo[j], lp.hi[j]);
      // Margins keep the status clear of tolerance questions.
      Row r = g.feasibleRow(n, xi, 1.0);
      if (r.lo > -kInf) r.lo += 0.05;
      if (r.hi < kInf) r.hi -= 0.05;
      if (r.lo > r.hi) std::swap(r.lo, r.hi);
      lp.rows.push_back(r);
    }
    DenseLp dense;
    load(lp, dense);
    expectAgrees(lp, dense.solve(), dense, tally, "seed " + std::to_string(seed));
  }
  tally.print("unknown status");
  EXPECT_GT(tally.optimal, 50);
  EXPECT_GT(tally.infeasible, 50);
}

// Many rows through one vertex, duplicated and parallel rows, a cost that
// makes the vertex optimal (or not).
TEST(DenseLp, DegenerateVertices) {
  Tally tally;
  for (int seed = 0; seed < 1000; ++seed) {
    Gen g(30000 + seed);
    const int n = g.integer(2, 40);
    Lp lp;
    std::vector<double> v;
    g.columns(lp, n, 10.0, v);
    for (int j = 0; j < n; ++j) {
      if (g.chance(0.3)) v[j] = g.chance(0.5) ? lp.lo[j] : lp.hi[j];  // vertex on some bounds
    }
    const int m = g.integer(n, 4 * n + 20);
    for (int i = 0; i < m; ++i) {
      Row r = g.sparseRow(n, 8);
      const double a = activity(r, v);
      if (g.chance(0.7)) {
        r.lo = a;  // through v
      } else {
        r.lo = a - g.uni(0.0, 1.0);
      }
      if (g.chance(0.1)) r.hi = a + (g.chance(0.5) ? 0.0 : g.uni(0.0, 1.0));
      lp.rows.push_back(r);
      if (g.chance(0.15)) lp.rows.push_back(r);  // duplicate
      if (g.chance(0.15)) {                      // parallel, scaled
        Row p = r;
        const double s = g.uni(0.1, 10.0);
        for (double& val : p.vals) val *= s;
        p.lo = r.lo > -kInf ? r.lo * s : -kInf;
        p.hi = r.hi < kInf ? r.hi * s : kInf;
        lp.rows.push_back(p);
      }
      if (g.chance(0.1)) {  // parallel, weaker
        Row p = r;
        p.lo -= g.uni(0.0, 0.1);
        p.hi = kInf;
        lp.rows.push_back(p);
      }
    }
    // Sometimes infeasible by a hair: a row through v reversed and moved.
    if (g.chance(0.15)) {
      Row r = lp.rows[g.integer(0, static_cast<int>(lp.rows.size()) - 1)];
      if (r.lo > -kInf) {
        r.hi = r.lo - 1e-6;
        r.lo = -kInf;
        lp.rows.insert(lp.rows.begin() + g.integer(0, static_cast<int>(lp.rows.size())), r);
      }
    }
    // Cost: a nonnegative combination of some rows through v (v optimal if
    // those are its active rows), or random.
    if (g.chance(0.6)) {
      std::fill(lp.cost.begin(), lp.cost.end(), 0.0);
      for (int q = 0; q < 3; ++q) {
        const Row& r = lp.rows[g.integer(0, static_cast<int>(lp.rows.size()) - 1)];
        const double w = g.chance(0.3) ? 1.0 : g.uni(0.0, 2.0);
        for (std::size_t k = 0; k < r.cols.size(); ++k) lp.cost[r.cols[k]] += w * r.vals[k];
      }
    }
    DenseLp dense;
    load(lp, dense);
    expectAgrees(lp, dense.solve(), dense, tally, "seed " + std::to_string(seed));
  }
  tally.print("degenerate");
}

// Columns without the bound their cost needs (free, or lo = -inf with a
// positive cost), bounded through rows; and truly unbounded programs, which
// the dense solver must hand to Clp (kError) rather than answer.
TEST(DenseLp, FreeColumnsAndUnbounded) {
  Tally tally;
  int unbounded = 0;
  for (int seed = 0; seed < 1000; ++seed) {
    Gen g(40000 + seed);
    const bool few_rows = g.chance(0.3);  // then often unbounded
    const int n = g.integer(2, 30), m = few_rows ? g.integer(0, n / 2) : g.integer(n, 150);
    Lp lp = randomFeasible(g, n, m);
    std::vector<double> x0(n);
    for (int j = 0; j < n; ++j) x0[j] = 0.5 * (lp.lo[j] + lp.hi[j]);
    const int n_free = g.integer(1, std::max(1, n / 3));
    for (int q = 0; q < n_free; ++q) {
      const int j = g.integer(0, n - 1);
      if (g.chance(0.5)) lp.lo[j] = -kInf;
      if (g.chance(0.5)) lp.hi[j] = kInf;
    }
    const bool bound_them = !few_rows && g.chance(0.6);
    if (bound_them) {
      // A box of rows around x0 on every column: bounded, feasible.
      for (int j = 0; j < n; ++j) {
        Row r;
        r.cols = {j, (j + 1) % n};
        r.vals = {1.0, 0.5};
        const double a = x0[j] + 0.5 * x0[(j + 1) % n];
        r.lo = a - 20.0;
        r.hi = a + 20.0;
        lp.rows.push_back(r);
      }
      // The rows above only bound x if the matrix is invertible: add plain ones.
      for (int j = 0; j < n; ++j) {
        Row r;
        r.cols = {j};
        r.vals = {g.uni(0.5, 2.0)};
        r.lo = r.vals[0] * (x0[j] - 30.0);
        r.hi = r.vals[0] * (x0[j] + 30.0);
        lp.rows.push_back(r);
      }
    }
    // Rows were made for a point x0 that may no longer satisfy them: fine,
    // the status is then whatever Clp says.
    DenseLp dense;
    load(lp, dense);
    const DenseLp::Status s = dense.solve();
    const Reference ref = clpFromScratch(lp);
    if (ref.status == LinearProgram::Status::kUnbounded) {
      ++unbounded;
      EXPECT_EQ(s, DenseLp::Status::kError) << "seed " << seed;
      LinearProgram auto_lp;
      load(lp, auto_lp);
      EXPECT_EQ(auto_lp.solve(), LinearProgram::Status::kUnbounded) << "seed " << seed;
      EXPECT_TRUE(auto_lp.usesClp());
      continue;
    }
    expectAgrees(lp, s, dense, tally, "seed " + std::to_string(seed), /*allow_error=*/!bound_them);
    if (bound_them) {
      EXPECT_NE(s, DenseLp::Status::kError) << "seed " << seed;
    }
  }
  tally.print("free columns");
  std::printf("[ free columns ] %d unbounded (Clp answered)\n", unbounded);
  EXPECT_GT(unbounded, 20);
}

// The lazy pattern: solve, add rows (most of them cutting off the current
// solution) in rounds, warm re-solve; every round against Clp from scratch.
TEST(DenseLp, LazyRoundsAgreeWithClp) {
  Tally tally;
  for (int seed = 0; seed < 600; ++seed) {
    Gen g(50000 + seed);
    const int n = g.integer(2, 60);
    std::vector<double> x0;
    Lp lp = randomFeasible(g, n, g.integer(0, 100), 10.0, &x0);
    const bool stay_feasible = g.chance(0.8);
    DenseLp dense;
    LinearProgram auto_lp;
    load(lp, dense);
    load(lp, auto_lp);
    std::size_t done = 0;
    for (int round = 0; round < 8; ++round) {
      const DenseLp::Status s = dense.solve();
      const LinearProgram::Status sa = auto_lp.solve();
      expectAgrees(lp, s, dense, tally, "seed " + std::to_string(seed) + " round " + std::to_string(round));
      EXPECT_EQ(sa, asLp(s));
      if (s != DenseLp::Status::kOptimal) break;
      done = lp.rows.size();
      const int add = g.integer(1, 12);
      for (int q = 0; q < add; ++q) {
        Row r = g.sparseRow(n, 8);
        const double at_x = activity(r, std::vector<double>(dense.solution().data(),
                                                            dense.solution().data() + n));
        const double at_x0 = activity(r, x0);
        if (stay_feasible) {
          // Through or beyond the solution, but x0 stays feasible.
          if (at_x0 >= at_x) {
            r.lo = g.chance(0.5) ? at_x0 : 0.5 * (at_x + at_x0);
          } else {
            r.hi = g.chance(0.5) ? at_x0 : 0.5 * (at_x + at_x0);
          }
        } else {
          r.lo = at_x + g.uni(0.0, 2.0);
        }
        lp.rows.push_back(r);
      }
      load(lp, dense, done);
      for (std::size_t i = done; i < lp.rows.size(); ++i) {
        auto_lp.addRow(lp.rows[i].cols, lp.rows[i].vals, lp.rows[i].lo, lp.rows[i].hi);
      }
    }
  }
  tally.print("lazy");
}

// The sequence LP of sequence_lp.cpp: waypoints (x, y[, z], t), arrival T,
// speed rows per segment (per-axis box or a 32 / 98-direction polytope),
// time order, optional length columns and rows, and random face rows added
// lazily where the solution violates them.
Lp sequenceLp(Gen& g, int d, int k, bool euclid, bool lengths, double ws, double horizon, std::vector<Row>& faces) {
  Lp lp;
  const int z = d + 1;
  std::vector<std::vector<double>> dirs;
  if (!euclid) {
    for (int c = 0; c < d; ++c) {
      for (double s : {1.0, -1.0}) {
        std::vector<double> v(d, 0.0);
        v[c] = s;
        dirs.push_back(v);
      }
    }
  } else if (d == 2) {
    for (int i = 0; i < 32; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 32;
      dirs.push_back({std::cos(a), std::sin(a)});
    }
  } else {
    for (int i = 0; i < 98; ++i) {
      const double zc = -1.0 + 2.0 * (i + 0.5) / 98, r = std::sqrt(1.0 - zc * zc), ph = 2.399963 * i;
      dirs.push_back({r * std::cos(ph), r * std::sin(ph), zc});
    }
  }
  const double cap = g.uni(0.5, 3.0);
  std::vector<double> start(z), goal(d);
  for (int c = 0; c < d; ++c) {
    start[c] = g.uni(-ws, ws);
    goal[c] = g.uni(-ws, ws);
  }
  start[d] = g.uni(0.0, 0.1 * horizon);
  for (int i = 1; i <= k; ++i) {
    for (int c = 0; c < d; ++c) {
      lp.lo.push_back(-ws);
      lp.hi.push_back(ws);
      lp.cost.push_back(0.0);
    }
    lp.lo.push_back(start[d]);
    lp.hi.push_back(horizon);
    lp.cost.push_back(0.0);
  }
  const int col_T = k * z;
  lp.lo.push_back(start[d]);
  lp.hi.push_back(horizon);
  lp.cost.push_back(lengths ? 1e-6 : 1.0);
  const int col_len = lp.n();
  if (lengths) {
    for (int i = 0; i <= k; ++i) {
      lp.lo.push_back(0.0);
      lp.hi.push_back(kInf);
      lp.cost.push_back(1.0);
    }
  }
  auto x_col = [&](int i, int c) { return (i - 1) * z + c; };
  auto t_col = [&](int i) { return i == k + 1 ? col_T : (i - 1) * z + d; };
  for (int i = 0; i <= k; ++i) {
    for (const auto& dir : dirs) {
      Row r;
      double rhs = 0.0;
      for (int c = 0; c < d; ++c) {
        if (dir[c] == 0.0) continue;
        if (i + 1 <= k) {
          r.cols.push_back(x_col(i + 1, c));
          r.vals.push_back(dir[c]);
        } else {
          rhs -= dir[c] * goal[c];
        }
        if (i >= 1) {
          r.cols.push_back(x_col(i, c));
          r.vals.push_back(-dir[c]);
        } else {
          rhs += dir[c] * start[c];
        }
      }
      r.cols.push_back(t_col(i + 1));
      r.vals.push_back(-cap);
      if (i >= 1) {
        r.cols.push_back(t_col(i));
        r.vals.push_back(cap);
      } else {
        rhs -= cap * start[d];
      }
      r.hi = rhs;
      lp.rows.push_back(r);
    }
    if (i >= 1) lp.rows.push_back(Row{{t_col(i + 1), t_col(i)}, {1.0, -1.0}, 0.0, kInf});
    if (lengths) {
      for (const auto& dir : dirs) {
        Row r{{col_len + i}, {1.0}, 0.0, kInf};
        double rhs = 0.0;
        for (int c = 0; c < d; ++c) {
          if (i + 1 <= k) {
            r.cols.push_back(x_col(i + 1, c));
            r.vals.push_back(-dir[c]);
          } else {
            rhs += dir[c] * goal[c];
          }
          if (i >= 1) {
            r.cols.push_back(x_col(i, c));
            r.vals.push_back(dir[c]);
          } else {
            rhs -= dir[c] * start[c];
          }
        }
        r.lo = rhs;
        lp.rows.push_back(r);
      }
    }
  }
  // Face rows a . z_i >= rhs of moving half-planes near the straight line.
  faces.clear();
  const int n_faces = g.integer(k, 6 * k + 4);
  for (int f = 0; f < n_faces; ++f) {
    const int i = g.integer(1, k);
    Row r;
    double norm = 0.0;
    std::vector<double> a(z);
    for (int c = 0; c < d; ++c) {
      a[c] = g.uni(-1.0, 1.0);
      norm += a[c] * a[c];
    }
    norm = std::sqrt(norm);
    for (int c = 0; c < d; ++c) a[c] /= norm;
    a[d] = g.chance(0.5) ? 0.0 : g.uni(-0.5 * cap, 0.5 * cap);
    double center = 0.0;
    for (int c = 0; c < d; ++c) {
      r.cols.push_back(x_col(i, c));
      r.vals.push_back(a[c]);
      const double s = static_cast<double>(i) / (k + 1);
      center += a[c] * ((1 - s) * start[c] + s * goal[c]);
    }
    if (a[d] != 0.0) {
      r.cols.push_back(t_col(i));
      r.vals.push_back(a[d]);
    }
    r.lo = center + g.uni(-0.3 * ws, 0.1 * ws);
    faces.push_back(r);
  }
  return lp;
}

TEST(DenseLp, SequenceLpsAgreeWithClp) {
  Tally tally;
  for (int seed = 0; seed < 400; ++seed) {
    Gen g(60000 + seed);
    const int d = g.chance(0.8) ? 2 : 3;
    const int k = g.integer(1, d == 2 ? 30 : 10);
    const bool euclid = g.chance(0.5), lengths = g.chance(0.3);
    const double ws = g.chance(0.2) ? 1e4 : 10.0, horizon = ws * g.uni(5.0, 100.0);
    std::vector<Row> faces;
    Lp lp = sequenceLp(g, d, k, euclid, lengths, ws, horizon, faces);
    DenseLp dense;
    load(lp, dense);
    std::vector<bool> used(faces.size(), false);
    for (int round = 0; round < 30; ++round) {
      const DenseLp::Status s = dense.solve();
      expectAgrees(lp, s, dense, tally, "seed " + std::to_string(seed) + " round " + std::to_string(round));
      if (s != DenseLp::Status::kOptimal) break;
      const std::vector<double> x(dense.solution().data(), dense.solution().data() + lp.n());
      const std::size_t before = lp.rows.size();
      for (std::size_t f = 0; f < faces.size(); ++f) {
        if (!used[f] && activity(faces[f], x) < faces[f].lo - 1e-10) {
          used[f] = true;
          lp.rows.push_back(faces[f]);
        }
      }
      if (lp.rows.size() == before) break;
      load(lp, dense, before);
    }
  }
  tally.print("sequence");
  EXPECT_EQ(tally.errors, 0);
}

// Coordinates up to 1e6 m and times up to 1e3 s.
TEST(DenseLp, LargeCoordinates) {
  Tally tally;
  for (int seed = 0; seed < 300; ++seed) {
    Gen g(70000 + seed);
    const int n = g.integer(2, 40), m = g.integer(0, 150);
    Lp lp = randomFeasible(g, n, m, 1e6);
    DenseLp dense;
    load(lp, dense);
    expectAgrees(lp, dense.solve(), dense, tally, "seed " + std::to_string(seed));
  }
  tally.print("large");
  EXPECT_EQ(tally.errors, 0);
}

TEST(DenseLp, SmallCases) {
  // No rows: every column at its best bound.
  {
    DenseLp lp;
    lp.addColumn(-1.0, 2.0, 1.0);
    lp.addColumn(-1.0, 2.0, -1.0);
    lp.addColumn(-1.0, 2.0, 0.0);
    ASSERT_EQ(lp.solve(), DenseLp::Status::kOptimal);
    EXPECT_DOUBLE_EQ(lp.solution()[0], -1.0);
    EXPECT_DOUBLE_EQ(lp.solution()[1], 2.0);
    EXPECT_DOUBLE_EQ(lp.objective(), -3.0);
  }
  // A bound pair that cannot hold; an empty row that cannot.
  {
    DenseLp lp;
    lp.addColumn(1.0, 0.0, 1.0);
    EXPECT_EQ(lp.solve(), DenseLp::Status::kInfeasible);
  }
  {
    DenseLp lp;
    lp.addColumn(0.0, 1.0, 1.0);
    lp.addRow(nullptr, nullptr, 0, 1.0, kInf);
    EXPECT_EQ(lp.solve(), DenseLp::Status::kInfeasible);
  }
  // x + y >= 1, x - y = 0, min x + 2y: (0.5, 0.5).
  {
    DenseLp lp;
    lp.addColumn(0.0, 10.0, 1.0);
    lp.addColumn(0.0, 10.0, 2.0);
    const int c[] = {0, 1};
    const double a[] = {1.0, 1.0}, b[] = {1.0, -1.0};
    lp.addRow(c, a, 2, 1.0, kInf);
    lp.addRow(c, b, 2, 0.0, 0.0);
    ASSERT_EQ(lp.solve(), DenseLp::Status::kOptimal);
    EXPECT_NEAR(lp.solution()[0], 0.5, 1e-12);
    EXPECT_NEAR(lp.solution()[1], 0.5, 1e-12);
    EXPECT_NEAR(lp.objective(), 1.5, 1e-12);
    // Warm start: x >= 0.8 moves it.
    const int c0[] = {0};
    const double one[] = {1.0};
    lp.addRow(c0, one, 1, 0.8, kInf);
    ASSERT_EQ(lp.solve(), DenseLp::Status::kOptimal);
    EXPECT_NEAR(lp.objective(), 2.4, 1e-12);
    EXPECT_LE(lp.iterations(), 2);
  }
  // No columns at all.
  {
    LinearProgram lp;
    lp.addRow({}, {}, -1.0, 1.0);
    EXPECT_EQ(lp.solve(), LinearProgram::Status::kOptimal);
    EXPECT_TRUE(lp.solution().empty());
  }
}

// LinearProgram: an unbounded program goes to Clp (kUnbounded), and its
// later rows too (Clp's warm start).
TEST(DenseLp, LinearProgramUnboundedThenRows) {
  LinearProgram lp;
  lp.addColumn(-kInf, kInf, 1.0);
  lp.addColumn(0.0, 1.0, -1.0);
  lp.addRow({0, 1}, {1.0, 1.0}, -kInf, 3.0);
  EXPECT_EQ(lp.solve(), LinearProgram::Status::kUnbounded);
  EXPECT_TRUE(lp.usesClp());
  lp.addRow({0}, {2.0}, -10.0, kInf);
  ASSERT_EQ(lp.solve(), LinearProgram::Status::kOptimal);
  EXPECT_NEAR(lp.objective(), -6.0, 1e-9);
  EXPECT_EQ(lp.rows(), 2);
}

// LinearProgram: the Clp fallback after dense solves (a program too wide for
// the dense solver goes to Clp, with its lazy rows).
TEST(DenseLp, LinearProgramWideGoesToClp) {
  Gen g(80000);
  const int n = LinearProgram::kMaxDenseColumns + 5;
  Lp lp = randomFeasible(g, n, 200);
  LinearProgram wide;
  load(lp, wide);
  ASSERT_EQ(wide.solve(), LinearProgram::Status::kOptimal);
  EXPECT_TRUE(wide.usesClp());
  const std::size_t before = lp.rows.size();
  for (int q = 0; q < 20; ++q) {
    Row r = g.sparseRow(n, 8);
    r.lo = activity(r, wide.solution()) + 0.1;
    lp.rows.push_back(r);
  }
  load(lp, wide, before);
  const LinearProgram::Status s = wide.solve();
  const Reference ref = clpFromScratch(lp);
  ASSERT_EQ(s, ref.status);
  EXPECT_EQ(wide.rows(), static_cast<int>(lp.rows.size()));
  if (s == LinearProgram::Status::kOptimal) {
    EXPECT_NEAR(wide.objective(), ref.objective, 1e-7 * std::max(1.0, std::fabs(ref.objective)));
  }
}

}  // namespace
}  // namespace stplan::planner::internal
