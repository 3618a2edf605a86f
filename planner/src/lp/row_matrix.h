// Linear rows lo <= sum vals * x[cols] <= hi, stored one after the other:
// the form in which the LPs assemble their rows (the dense simplex behind
// the sequence LP, the exact MILP and its waypoint region for Cbc and Clp).
#pragma once

#include <vector>

namespace stplan::planner::internal {

struct RowMatrix {
  /// |bound| >= kInf: no bound on that side (DenseLp's and Clp's convention).
  static constexpr double kInf = 1e30;

  std::vector<int> start{0};  ///< row r holds entries start[r] .. start[r + 1] - 1
  std::vector<int> cols;
  std::vector<double> vals;
  std::vector<double> lo, hi;

  int rows() const { return static_cast<int>(lo.size()); }
  int entries() const { return static_cast<int>(cols.size()); }

  /// One row: an entry at a time, then its bounds.
  void add(int col, double val) {
    cols.push_back(col);
    vals.push_back(val);
  }
  void closeRow(double row_lo, double row_hi) {
    start.push_back(static_cast<int>(cols.size()));
    lo.push_back(row_lo);
    hi.push_back(row_hi);
  }
  /// A whole row.
  void addRow(const int* row_cols, const double* row_vals, int n, double row_lo, double row_hi) {
    cols.insert(cols.end(), row_cols, row_cols + n);
    vals.insert(vals.end(), row_vals, row_vals + n);
    closeRow(row_lo, row_hi);
  }
  void addRow(const std::vector<int>& row_cols, const std::vector<double>& row_vals, double row_lo,
              double row_hi) {
    addRow(row_cols.data(), row_vals.data(), static_cast<int>(row_cols.size()), row_lo, row_hi);
  }

  /// No rows, keeping the buffers.
  void clear() {
    start.assign(1, 0);
    cols.clear();
    vals.clear();
    lo.clear();
    hi.clear();
  }
};

}  // namespace stplan::planner::internal
