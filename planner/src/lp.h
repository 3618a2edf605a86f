// A small linear program, solved with COIN-OR Clp. The only code that
// includes solver headers. Supports adding rows after a solve and
// re-solving from the previous basis (the lazy constraints of the cell LPs).
#pragma once

#include <memory>
#include <vector>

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

  Status solve();
  const std::vector<double>& solution() const { return solution_; }
  double objective() const { return objective_; }
  int rows() const { return static_cast<int>(row_lo_.size()) + solved_rows_; }

  static constexpr double kInf = 1e30;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<double> col_lo_, col_hi_, cost_;
  // Rows not yet handed to the solver, in row-major form.
  std::vector<int> row_start_{0}, row_cols_;
  std::vector<double> row_vals_, row_lo_, row_hi_;
  int solved_rows_ = 0;
  std::vector<double> solution_;
  double objective_ = 0.0;
};

}  // namespace stplan::planner::internal
