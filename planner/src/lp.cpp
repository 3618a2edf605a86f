#include "lp.h"

#include <coin/ClpSimplex.hpp>
#include <coin/CoinPackedMatrix.hpp>

namespace stplan::planner::internal {

struct LinearProgram::Impl {
  ClpSimplex model;
  bool loaded = false;
};

LinearProgram::LinearProgram() : impl_(std::make_unique<Impl>()) {
  impl_->model.setLogLevel(0);
  // Measured: scaling costs more than it saves on these small, well-scaled models.
  impl_->model.scaling(0);
}

LinearProgram::~LinearProgram() = default;

int LinearProgram::addColumn(double lo, double hi, double cost) {
  col_lo_.push_back(lo);
  col_hi_.push_back(hi);
  cost_.push_back(cost);
  return static_cast<int>(col_lo_.size()) - 1;
}

void LinearProgram::addRow(const std::vector<int>& cols, const std::vector<double>& vals, double lo,
                           double hi) {
  row_cols_.insert(row_cols_.end(), cols.begin(), cols.end());
  row_vals_.insert(row_vals_.end(), vals.begin(), vals.end());
  row_start_.push_back(static_cast<int>(row_cols_.size()));
  row_lo_.push_back(lo <= -kInf ? -COIN_DBL_MAX : lo);
  row_hi_.push_back(hi >= kInf ? COIN_DBL_MAX : hi);
}

LinearProgram::Status LinearProgram::solve() {
  ClpSimplex& m = impl_->model;
  const int pending = static_cast<int>(row_lo_.size());
  if (!impl_->loaded) {
    const CoinPackedMatrix matrix(false, static_cast<int>(col_lo_.size()), pending, row_start_.back(),
                                  row_vals_.data(), row_cols_.data(), row_start_.data(), nullptr);
    m.loadProblem(matrix, col_lo_.data(), col_hi_.data(), cost_.data(), row_lo_.data(), row_hi_.data());
    impl_->loaded = true;
    m.dual();
  } else if (pending > 0) {
    m.addRows(pending, row_lo_.data(), row_hi_.data(), row_start_.data(), row_cols_.data(),
              row_vals_.data());
    m.dual();  // starts from the basis of the previous solve
  }
  solved_rows_ += pending;
  row_start_.assign(1, 0);
  row_cols_.clear();
  row_vals_.clear();
  row_lo_.clear();
  row_hi_.clear();
  switch (m.status()) {
    case 0: {
      const double* x = m.primalColumnSolution();
      solution_.assign(x, x + m.numberColumns());
      objective_ = m.objectiveValue();
      return Status::kOptimal;
    }
    case 1: return Status::kInfeasible;
    case 2: return Status::kUnbounded;
    default: return Status::kError;
  }
}

}  // namespace stplan::planner::internal
