// A dense dual simplex for the planner's small LPs (up to a few hundred
// columns, rows with a handful of nonzeros), where Clp spends most of its
// time on setup. It keeps the n x n basis inverse explicitly: O(n^2) work
// per pivot plus one pass over the rows, no allocation once the buffers
// have grown.
//
// Inequality form: every finite side of a column bound or a row is a
// half-space g.x >= h; a basis is n linearly independent active half-spaces
// (its size is the number of columns, whatever the number of rows), with
// x = A_B^-1 h_B and multipliers y = A_B^-T c >= 0 (dual feasible). A pivot
// brings in the violated half-space of largest dual steepest-edge score
// (Clp's rule), with a long-step (bound flipping) Harris ratio test; a long
// run of pivots without dual progress switches to Bland's rule until
// progress resumes. Rank-1 updates of the inverse, refactorised every 50
// pivots. Rows added after a solve leave the basis dual feasible, so the
// next solve continues from it (the lazy face rows of sequence_lp.cpp).
//
// Columns start at the bound their cost favours. A column lacking that
// bound (cost > 0 and lo = -inf, cost < 0 and hi = +inf, cost 0 and no
// bound) gets an artificial one 1e6 times beyond the largest finite bound or
// rhs; a result whose certificate uses it is refused with kError (so an
// unbounded program is left to Clp, which says kUnbounded).
//
// Results are certified before kOptimal / kInfeasible is returned (x and y
// refined on the final basis, every half-space re-checked, multipliers
// >= 0); anything doubtful (iteration limit 50 + 10 (n + m), ill-conditioned
// basis, inaccurate solution) returns kError, and the caller falls back to
// Clp. Primal tolerance 1e-12 relative to the size of the terms of g.x - h.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "lp/row_matrix.h"

namespace stplan::planner::internal {

class DenseLp {
 public:
  enum class Status { kOptimal, kInfeasible, kError };

  static constexpr double kInf = RowMatrix::kInf;  ///< |bound| >= kInf: no bound

  /// lo <= x <= hi, objective coefficient `cost` (minimised). Only before
  /// the first solve.
  int addColumn(double lo, double hi, double cost);
  /// lo <= sum vals[i] * x[cols[i]] <= hi.
  void addRow(const int* cols, const double* vals, int nnz, double lo, double hi);

  Status solve();
  /// Back to an empty program, keeping the buffers.
  void clear();
  const Eigen::VectorXd& solution() const { return x_; }
  double objective() const { return objective_; }
  /// Pivots of the last solve() (tests and measurements).
  int iterations() const { return iterations_; }
  /// Why the solve returned kError.
  const char* error() const { return error_; }

  // The stored problem (for the Clp fallback).
  int numCols() const { return static_cast<int>(col_lo_.size()); }
  int numRows() const { return rows_.rows(); }
  const std::vector<double>& colLo() const { return col_lo_; }
  const std::vector<double>& colHi() const { return col_hi_; }
  const std::vector<double>& cost() const { return cost_; }
  const RowMatrix& rows() const { return rows_; }

 private:
  // Half-space ids: 2 * k + side, k < n a column bound, else row k - n;
  // side 0: g.x >= lo, side 1: -g.x >= -hi.
  void initBasis();
  double rhs(int id) const;
  double rowActivity(int row) const;
  void recomputeActivities();
  double dotX(int id) const;  // g.x of half-space id
  double primalTol(int id, double xmax) const;
  void alphaOf(int id);  // alpha_ = W g: g in basis coordinates
  int price(double& violation);
  int firstViolated(double& violation, double xmax) const;
  double flipRange(int id) const;
  int ratioTest(int r, double& violation);
  void pivot(int r, int p, double violation);
  void updateWeights(int r, int p);
  double exactWeight(int k);
  bool refactor();
  bool refine();
  Status certifyOptimal();
  Status fail(const char* why);
  Status solveEmpty();

  // Problem.
  std::vector<double> col_lo_, col_hi_, cost_;
  RowMatrix rows_;
  std::vector<double> row_abs_;  // sum |g|

  // Solver state (kept between solves for the warm start).
  bool initialized_ = false;
  bool failed_ = false;  // a kError is final (the caller moves to Clp)
  int n_ = 0;
  std::vector<double> lo_, hi_;            // column bounds, artificial ones filled in
  std::vector<std::uint8_t> artificial_;   // bit 0: lo_ artificial, bit 1: hi_ artificial
  std::vector<int> basis_;                 // half-space id at each basis position
  std::vector<std::int8_t> state_;         // per column / row: -1 nonbasic, else basic side
  Eigen::MatrixXd W_;                      // (A_B^T)^{-1}: row i is B^{-1} e_i
  Eigen::MatrixXd M_;                      // scratch: A_B^T for refactorisation
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd x_, y_, hB_, c_, alpha_, d_, tmp_, u_;
  Eigen::VectorXd dx_;                     // x change of the current pivot (flips included)
  std::vector<double> act_;                // per row: g.x
  std::vector<double> weight_;             // per column / row: steepest-edge weight
  std::vector<std::pair<double, int>> cand_;  // ratio test: (ratio, position)
  std::vector<double> bound_;
  int stall_ = 0;      // pivots since the last one with dual progress
  bool bland_ = false;  // anti-cycling mode
  int since_refactor_ = 0;
  bool clean_ = true;  // x and y refined since the last pivot
  double cmax_ = 0.0;
  double objective_ = 0.0;
  int iterations_ = 0;
  const char* error_ = "";
};

}  // namespace stplan::planner::internal
