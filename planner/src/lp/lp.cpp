#include "lp/lp.h"

#include <coin/ClpSimplex.hpp>
#include <coin/CoinPackedMatrix.hpp>

#include "lp/dense_lp.h"

namespace stplan::planner::internal {

// The dense solver holds the problem; Clp is built from it only when needed
// (constructing a ClpSimplex alone costs more than most dense solves).
struct LinearProgram::Impl {
  DenseLp dense;
  std::unique_ptr<ClpSimplex> clp;
  bool use_clp = false;
  int clp_rows = 0;  // rows of `dense` already in `clp`
  std::vector<double> lo, hi;  // scratch: bounds with COIN_DBL_MAX for no bound

  void clear() {
    dense.clear();
    clp.reset();
    use_clp = false;
    clp_rows = 0;
  }
};

// The planner makes and drops thousands of programs: their solver objects
// are recycled (per thread), so that their buffers keep their capacity.
std::vector<std::unique_ptr<LinearProgram::Impl>>& LinearProgram::pool() {
  thread_local std::vector<std::unique_ptr<Impl>> recycled;
  return recycled;
}

namespace {

double coinBound(double v) {
  if (v <= -LinearProgram::kInf) return -COIN_DBL_MAX;
  if (v >= LinearProgram::kInf) return COIN_DBL_MAX;
  return v;
}

}  // namespace

LinearProgram::LinearProgram() {
  auto& recycled = pool();
  if (recycled.empty()) {
    impl_ = std::make_unique<Impl>();
  } else {
    impl_ = std::move(recycled.back());
    recycled.pop_back();
  }
}

LinearProgram::~LinearProgram() {
  constexpr std::size_t kKept = 16;  // programs alive at once are few
  auto& recycled = pool();
  if (recycled.size() < kKept) {
    impl_->clear();
    recycled.push_back(std::move(impl_));
  }
}

int LinearProgram::addColumn(double lo, double hi, double cost) { return impl_->dense.addColumn(lo, hi, cost); }

void LinearProgram::addRow(const std::vector<int>& cols, const std::vector<double>& vals, double lo,
                           double hi) {
  impl_->dense.addRow(cols.data(), vals.data(), static_cast<int>(cols.size()), lo, hi);
}

void LinearProgram::addRows(const RowMatrix& rows) {
  for (int r = 0; r < rows.rows(); ++r) {
    const int begin = rows.start[r];
    impl_->dense.addRow(rows.cols.data() + begin, rows.vals.data() + begin, rows.start[r + 1] - begin, rows.lo[r],
                        rows.hi[r]);
  }
}

int LinearProgram::rows() const { return impl_->dense.numRows(); }

void LinearProgram::useClpOnly() { impl_->use_clp = true; }

bool LinearProgram::usesClp() const { return impl_->use_clp; }

LinearProgram::Status LinearProgram::solve() {
  DenseLp& d = impl_->dense;
  if (d.numCols() > kMaxDenseColumns) impl_->use_clp = true;
  if (!impl_->use_clp) {
    switch (d.solve()) {
      case DenseLp::Status::kOptimal:
        solution_.assign(d.solution().data(), d.solution().data() + d.solution().size());
        objective_ = d.objective();
        return Status::kOptimal;
      case DenseLp::Status::kInfeasible: return Status::kInfeasible;
      case DenseLp::Status::kError: impl_->use_clp = true; break;  // Clp from here on
    }
  }
  return solveClp();
}

LinearProgram::Status LinearProgram::solveClp() {
  Impl& im = *impl_;
  const DenseLp& d = im.dense;
  const int first = im.clp_rows, pending = d.numRows() - first;
  im.lo.resize(pending);
  im.hi.resize(pending);
  for (int i = 0; i < pending; ++i) {
    im.lo[i] = coinBound(d.rows().lo[first + i]);
    im.hi[i] = coinBound(d.rows().hi[first + i]);
  }
  if (!im.clp) {
    im.clp = std::make_unique<ClpSimplex>();
    ClpSimplex& m = *im.clp;
    m.setLogLevel(0);
    // Measured: scaling costs more than it saves on these small, well-scaled models.
    m.scaling(0);
    const int n = d.numCols();
    std::vector<double> col_lo(n), col_hi(n);
    for (int j = 0; j < n; ++j) {
      col_lo[j] = coinBound(d.colLo()[j]);
      col_hi[j] = coinBound(d.colHi()[j]);
    }
    const CoinPackedMatrix matrix(false, n, pending, d.rows().start.back(), d.rows().vals.data(), d.rows().cols.data(),
                                  d.rows().start.data(), nullptr);
    m.loadProblem(matrix, col_lo.data(), col_hi.data(), d.cost().data(), im.lo.data(), im.hi.data());
    m.dual();
  } else if (pending > 0) {
    // Row starts relative to the first pending row.
    std::vector<int> starts(d.rows().start.begin() + first, d.rows().start.end());
    const int base = starts.front();
    for (int& s : starts) s -= base;
    im.clp->addRows(pending, im.lo.data(), im.hi.data(), starts.data(), d.rows().cols.data() + base,
                    d.rows().vals.data() + base);
    im.clp->dual();  // starts from the basis of the previous solve
  }
  im.clp_rows = d.numRows();
  ClpSimplex& m = *im.clp;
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
