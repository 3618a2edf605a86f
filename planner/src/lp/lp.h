// A small linear program: solved by the dense dual simplex of dense_lp.h,
// with COIN-OR Clp as the fallback (numerical trouble, iteration limit or
// more than kMaxDenseColumns columns). The only code that includes Clp
// headers. Supports adding rows after a solve and re-solving from the
// previous basis (the lazy constraints of the cell LPs).
#pragma once

#include <memory>
#include <vector>

#include "lp/row_matrix.h"

namespace stplan::planner::internal {

class LinearProgram {
 public:
  enum class Status { kOptimal, kInfeasible, kUnbounded, kError };

  LinearProgram();
  ~LinearProgram();
  LinearProgram(const LinearProgram&) = delete;
  LinearProgram& operator=(const LinearProgram&) = delete;

  /// Adds a variable lo <= x <= hi with objective coefficient `cost`
  /// (minimised). Only before the first solve.
  int addColumn(double lo, double hi, double cost);
  /// Adds lo <= sum vals[i] * x[cols[i]] <= hi (use +-kInf for one side).
  void addRow(const std::vector<int>& cols, const std::vector<double>& vals, double lo, double hi);
  /// Adds every row of `rows`, in order.
  void addRows(const RowMatrix& rows);

  Status solve();
  const std::vector<double>& solution() const { return solution_; }
  double objective() const { return objective_; }
  int rows() const;

  /// Tests and measurements: solve with Clp only. Before the first solve.
  void useClpOnly();
  /// Whether Clp solved (or will solve) this program.
  bool usesClp() const;

  static constexpr double kInf = RowMatrix::kInf;
  /// Beyond this many columns the O(n^2) pivots lose to Clp's sparse ones.
  static constexpr int kMaxDenseColumns = 400;

 private:
  struct Impl;
  static std::vector<std::unique_ptr<Impl>>& pool();
  Status solveClp();

  std::unique_ptr<Impl> impl_;
  std::vector<double> solution_;
  double objective_ = 0.0;
};

}  // namespace stplan::planner::internal
