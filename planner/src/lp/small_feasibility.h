// Whether a few half-spaces a.z >= b in a box of at most 4 dimensions have
// a common point: Seidel's incremental algorithm. A point of the box meets
// the half-spaces one by one; when one is violated, a common point of it
// and those before exists only on its boundary (the segment from the
// current point to any common point crosses it), so the question recurses
// to one dimension less on that hyperplane. For the move tests of
// transition.cpp, where the dense simplex spends most of its time setting
// up a 3- or 4-column program.
//
// Only clear answers: a half-space is met within 1e-12 of the size of its
// terms (|b| + sum |a| max |z|), as the dense LP's rows are; "infeasible"
// needs the half-spaces to miss each other by more than 1e-9 of that (a
// proof, far beyond rounding), and "feasible" a witness that meets every
// half-space and the box within 1e-12. Anything between is kUnsure, for the
// caller's LP to decide.
#pragma once

#include <array>
#include <vector>

namespace stplan::planner::internal {

constexpr int kMaxSmallDim = 4;

struct HalfSpace {
  std::array<double, kMaxSmallDim> a{};  ///< a.z >= b
  double b = 0.0;
};

enum class Feasibility { kFeasible, kInfeasible, kUnsure };

/// Whether a point of the box lo <= z <= hi (the first `dim` coordinates,
/// lo <= hi, finite) lies in every half-space.
Feasibility smallFeasible(int dim, const std::array<double, kMaxSmallDim>& lo,
                          const std::array<double, kMaxSmallDim>& hi, const std::vector<HalfSpace>& halfspaces);

}  // namespace stplan::planner::internal
