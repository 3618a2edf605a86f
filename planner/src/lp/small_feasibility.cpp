#include "lp/small_feasibility.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace stplan::planner::internal {

namespace {

constexpr double kMetTol = 1e-12;    // a half-space is met within this (relative)
constexpr double kProofTol = 1e-9;   // "infeasible" needs a miss beyond this (relative)

using Vec = std::array<double, kMaxSmallDim>;

// A half-space in the variables of one level, with the size of the terms it
// was derived from (its tolerances are relative to that, not to its own
// coefficients, which cancellation may have made small).
struct Row {
  Vec a{};
  double b = 0.0;
  double size = 0.0;
};

struct Box {
  Vec lo{}, hi{};
  double zmax = 1.0;  // max |z| over the box: the size of a coordinate
};

double dot(const Row& r, const Vec& x, int dim) {  // a.x
  double s = 0.0;
  for (int j = 0; j < dim; ++j) s += r.a[j] * x[j];
  return s;
}

// Three outcomes, as Feasibility; `x` gets the point of the box and the rows
// (met within kMetTol) that minimises c.x, when feasible. The objective
// only keeps the expected number of recursions small (Seidel's analysis:
// the optimum of the first i rows rests on at most dim of them, so row i
// is violated with probability at most dim / i, the rows being in random
// order); any common point would answer the question.
Feasibility solve(int dim, const Box& box, const std::vector<Row>& rows, const Vec& c, Vec& x) {
  if (dim == 1) {
    // An interval: the bounds each row puts on the one variable, exact (L, U)
    // and relaxed by kProofTol (L2, U2). The point takes the exact ones, so
    // that it meets the rows to rounding; when they cross, only a crossing of
    // the relaxed ones is a proof.
    double L = box.lo[0], U = box.hi[0], L2 = L, U2 = U;
    bool unsure = false;
    for (const Row& r : rows) {
      const double a = r.a[0];
      if (std::fabs(a) * 1e12 <= r.size) {  // no real dependence on the variable: 0 >= b
        if (r.b > kProofTol * r.size) return Feasibility::kInfeasible;
        if (r.b > kMetTol * r.size) unsure = true;
        continue;
      }
      const double exact = r.b / a, relaxed = (r.b - kProofTol * r.size) / a;
      if (a > 0.0) {
        L = std::max(L, exact);
        L2 = std::max(L2, relaxed);
      } else {
        U = std::min(U, exact);
        U2 = std::min(U2, relaxed);
      }
    }
    if (L2 > U2) return Feasibility::kInfeasible;
    if (L > U || unsure) return Feasibility::kUnsure;
    x[0] = c[0] > 0.0 ? L : c[0] < 0.0 ? U : 0.5 * (L + U);
    return Feasibility::kFeasible;
  }
  for (int j = 0; j < dim; ++j) x[j] = c[j] > 0.0 ? box.lo[j] : c[j] < 0.0 ? box.hi[j] : 0.5 * (box.lo[j] + box.hi[j]);
  bool unsure = false;
  // The rows of the hyperplane's problem, one buffer per dimension (kept
  // between calls: no allocation once they have grown).
  thread_local std::array<std::vector<Row>, kMaxSmallDim> buffers;
  std::vector<Row>& sub = buffers[dim - 1];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& h = rows[i];
    if (dot(h, x, dim) >= h.b - kMetTol * h.size) continue;
    // On h's boundary: z_k = (b - sum_(j != k) a_j z_j) / a_k for its largest a_k.
    int k = 0;
    for (int j = 1; j < dim; ++j) {
      if (std::fabs(h.a[j]) > std::fabs(h.a[k])) k = j;
    }
    const double ak = h.a[k];
    if (std::fabs(ak) * 1e12 <= h.size) {  // 0 >= b, violated
      if (h.b > kProofTol * h.size) return Feasibility::kInfeasible;
      unsure = true;
      continue;
    }
    auto drop = [&](const Vec& from, Vec& to) {
      for (int j = 0, t = 0; j < dim; ++j) {
        if (j != k) to[t++] = from[j];
      }
    };
    // The rows before h, and z_k's box, on the hyperplane.
    sub.clear();
    auto add = [&](const Vec& a, double b, double size) {
      Row r;
      const double f = a[k] / ak;
      Vec full{};
      for (int j = 0; j < dim; ++j) full[j] = a[j] - f * h.a[j];
      drop(full, r.a);
      r.b = b - f * h.b;
      r.size = size + std::fabs(f) * h.size;
      sub.push_back(r);
    };
    for (std::size_t t = 0; t < i; ++t) add(rows[t].a, rows[t].b, rows[t].size);
    Vec unit{};
    unit[k] = 1.0;
    add(unit, box.lo[k], std::fabs(box.lo[k]) + box.zmax);  // z_k >= lo_k
    unit[k] = -1.0;
    add(unit, -box.hi[k], std::fabs(box.hi[k]) + box.zmax);  // -z_k >= -hi_k
    Box sub_box;
    sub_box.zmax = box.zmax;
    drop(box.lo, sub_box.lo);
    drop(box.hi, sub_box.hi);
    Vec sub_c{}, full_c{};
    for (int j = 0; j < dim; ++j) full_c[j] = c[j] - c[k] / ak * h.a[j];
    drop(full_c, sub_c);
    Vec y{};
    const Feasibility f = solve(dim - 1, sub_box, sub, sub_c, y);
    if (f != Feasibility::kFeasible) return f;
    double rest = h.b;
    for (int j = 0, t = 0; j < dim; ++j) {
      if (j == k) continue;
      x[j] = y[t++];
      rest -= h.a[j] * x[j];
    }
    x[k] = std::clamp(rest / ak, box.lo[k], box.hi[k]);
  }
  return unsure ? Feasibility::kUnsure : Feasibility::kFeasible;
}

}  // namespace

Feasibility smallFeasible(int dim, const Vec& lo, const Vec& hi, const std::vector<HalfSpace>& halfspaces) {
  Box box{lo, hi, 1.0};
  for (int j = 0; j < dim; ++j) box.zmax = std::max({box.zmax, std::fabs(lo[j]), std::fabs(hi[j])});
  const double zmax = box.zmax;
  thread_local std::vector<Row> rows;
  rows.clear();
  for (const HalfSpace& h : halfspaces) {
    Row r;
    r.a = h.a;
    r.b = h.b;
    r.size = std::fabs(h.b);
    for (int j = 0; j < dim; ++j) r.size += std::fabs(h.a[j]) * zmax;
    rows.push_back(r);
  }
  // Random order (a fixed seed: the same answer every time), and a generic
  // objective.
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  for (std::size_t i = rows.size(); i > 1; --i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    std::swap(rows[i - 1], rows[state % i]);
  }
  const Vec c{1.0, 0.618, 0.382, 0.236};
  Vec x{};
  const Feasibility f = solve(dim, box, rows, c, x);
  if (f != Feasibility::kFeasible) return f;
  // The witness, against the half-spaces as given.
  for (const Row& r : rows) {
    if (dot(r, x, dim) < r.b - kMetTol * r.size) return Feasibility::kUnsure;
  }
  return Feasibility::kFeasible;
}

}  // namespace stplan::planner::internal
