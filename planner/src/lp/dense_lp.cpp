#include "lp/dense_lp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stplan::planner::internal {

namespace {

// Primal feasibility, relative to the size of the terms of g.x - h
// (|h| + sum |g| * max |x|): a few hundred ulps, so that coordinates of
// 10 m are met to ~1e-11 m (the caller re-checks face rows at 1e-10 m)
// and coordinates of 1e6 m are not held to less than their rounding.
constexpr double kPrimalTol = 1e-12;
// Harris' dual slack, relative to max |cost|: multipliers may go this far
// below zero in a pivot (it lets the ratio test pick a large pivot among
// near-ties); the optimum is certified with twice this.
constexpr double kDualTol = 1e-9;
// Pivots below this times max |alpha| are treated as zero.
constexpr double kPivotTol = 1e-9;
// A basis worse conditioned than this is numerical trouble (Clp takes over).
constexpr double kMinRcond = 1e-13;
// Product-form updates between refactorisations: error growth stays far
// below the tolerances, and the O(n^3) refactorisation stays a small share.
constexpr int kRefactorEvery = 50;
// Artificial bound for a column whose cost needs a bound it lacks, as a
// multiple of the largest finite bound or rhs.
constexpr double kArtificialScale = 1e6;
// Steps without dual progress (beyond n) before Bland's rule takes over.
constexpr int kStallPivots = 50;

bool finite(double v) { return std::fabs(v) < DenseLp::kInf; }

}  // namespace

int DenseLp::addColumn(double lo, double hi, double cost) {
  col_lo_.push_back(lo);
  col_hi_.push_back(hi);
  cost_.push_back(cost);
  return static_cast<int>(col_lo_.size()) - 1;
}

void DenseLp::clear() {
  col_lo_.clear();
  col_hi_.clear();
  cost_.clear();
  rows_.clear();
  row_abs_.clear();
  weight_.clear();
  state_.clear();
  act_.clear();
  if (n_ > 64) {
    // Do not keep large matrices in a recycled object.
    W_.resize(0, 0);
    M_.resize(0, 0);
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>();
  }
  initialized_ = false;
  failed_ = false;
  n_ = 0;
  objective_ = 0.0;
  iterations_ = 0;
  error_ = "";
}

void DenseLp::addRow(const int* cols, const double* vals, int nnz, double lo, double hi) {
  rows_.addRow(cols, vals, nnz, lo, hi);
  double sum_abs = 0.0;
  for (int i = 0; i < nnz; ++i) sum_abs += std::fabs(vals[i]);
  row_abs_.push_back(sum_abs);
}

// The start: every column at the bound its cost favours, so y = |cost| >= 0;
// a zero cost takes the lower bound (as Clp's slack basis does). A missing
// bound gets an artificial one, far out; certifyOptimal() and the
// infeasibility proof refuse (kError) any result that leans on it.
void DenseLp::initBasis() {
  n_ = numCols();
  double scale = 1.0;
  for (int j = 0; j < n_; ++j) {
    if (finite(col_lo_[j])) scale = std::max(scale, std::fabs(col_lo_[j]));
    if (finite(col_hi_[j])) scale = std::max(scale, std::fabs(col_hi_[j]));
  }
  for (int i = 0; i < numRows(); ++i) {
    if (finite(rows_.lo[i])) scale = std::max(scale, std::fabs(rows_.lo[i]));
    if (finite(rows_.hi[i])) scale = std::max(scale, std::fabs(rows_.hi[i]));
  }
  const double big = kArtificialScale * scale;
  lo_ = col_lo_;
  hi_ = col_hi_;
  artificial_.assign(n_, 0);
  basis_.resize(n_);
  W_.setZero(n_, n_);
  x_.resize(n_);
  y_.resize(n_);
  hB_.resize(n_);
  c_.resize(n_);
  alpha_.resize(n_);
  d_.resize(n_);
  tmp_.resize(n_);
  dx_.setZero(n_);
  cmax_ = 0.0;
  for (int j = 0; j < n_; ++j) {
    const double c = cost_[j];
    cmax_ = std::max(cmax_, std::fabs(c));
    c_[j] = c;
    int side;
    if (c > 0.0 || (c == 0.0 && (finite(lo_[j]) || !finite(hi_[j])))) {
      side = 0;
      if (!finite(lo_[j])) {
        lo_[j] = -big;
        artificial_[j] |= 1;
      }
    } else {
      side = 1;
      if (!finite(hi_[j])) {
        hi_[j] = big;
        artificial_[j] |= 2;
      }
    }
    basis_[j] = 2 * j + side;
    const double sigma = side == 0 ? 1.0 : -1.0;
    W_(j, j) = sigma;
    hB_[j] = side == 0 ? lo_[j] : -hi_[j];
    x_[j] = side == 0 ? lo_[j] : hi_[j];
    y_[j] = sigma * c;
  }
  state_.assign(n_, 0);
  weight_.assign(n_, 0.0);  // no rows in the basis yet
  u_.resize(n_);
  for (int j = 0; j < n_; ++j) {
    state_[j] = static_cast<std::int8_t>(basis_[j] & 1);
  }
  since_refactor_ = 0;
  clean_ = true;
}

double DenseLp::rhs(int id) const {
  const int k = id >> 1;
  if (k < n_) return (id & 1) ? -hi_[k] : lo_[k];
  return (id & 1) ? -rows_.hi[k - n_] : rows_.lo[k - n_];
}

double DenseLp::rowActivity(int i) const {
  double a = 0.0;
  for (int q = rows_.start[i]; q < rows_.start[i + 1]; ++q) a += rows_.vals[q] * x_[rows_.cols[q]];
  return a;
}

// Row activities at x (kept up to date through the pivots, recomputed
// whenever x is).
void DenseLp::recomputeActivities() {
  act_.resize(numRows());
  for (int i = 0; i < numRows(); ++i) act_[i] = rowActivity(i);
}

double DenseLp::dotX(int id) const {
  const int k = id >> 1;
  const double v = k < n_ ? x_[k] : rowActivity(k - n_);
  return (id & 1) ? -v : v;
}

// Primal tolerance of half-space `id` at the current x (see kPrimalTol).
double DenseLp::primalTol(int id, double xmax) const {
  const int k = id >> 1;
  const double g_abs = k < n_ ? 1.0 : row_abs_[k - n_];
  return kPrimalTol * (std::fabs(rhs(id)) + g_abs * xmax);
}

void DenseLp::alphaOf(int id) {
  const int k = id >> 1;
  const double sigma = (id & 1) ? -1.0 : 1.0;
  if (k < n_) {
    alpha_.noalias() = sigma * W_.col(k);
    return;
  }
  alpha_.setZero();
  const int i = k - n_;
  for (int q = rows_.start[i]; q < rows_.start[i + 1]; ++q) {
    alpha_.noalias() += (sigma * rows_.vals[q]) * W_.col(rows_.cols[q]);
  }
}

// The violated nonbasic half-space of largest violation^2 / weight (dual
// steepest edge, Clp's default). Which of several optimal vertices comes out
// depends on this rule, and the cell search (golden tests) on that vertex:
// see updateWeights().
int DenseLp::price(double& violation) {
  const double xmax = std::max(1.0, x_.cwiseAbs().maxCoeff());
  if (bland_) return firstViolated(violation, xmax);
  double best = 0.0;
  int r = -1;
  auto consider = [&](int id, double v, double tol) {
    if (v <= tol) return;
    const double score = v * v / std::max(weight_[id >> 1], 1e-300);
    if (score > best) {
      best = score;
      r = id;
      violation = v;
    }
  };
  // Most bounds and rows hold: their tolerance (> 0) is not needed.
  for (int j = 0; j < n_; ++j) {
    const int st = state_[j];
    if (lo_[j] - x_[j] > 0.0 && st != 0 && lo_[j] > -kInf) {
      consider(2 * j, lo_[j] - x_[j], kPrimalTol * (std::fabs(lo_[j]) + xmax));
    }
    if (x_[j] - hi_[j] > 0.0 && st != 1 && hi_[j] < kInf) {
      consider(2 * j + 1, x_[j] - hi_[j], kPrimalTol * (std::fabs(hi_[j]) + xmax));
    }
  }
  const int m = numRows();
  for (int i = 0; i < m; ++i) {
    const double lo = rows_.lo[i], hi = rows_.hi[i], a = act_[i];
    const int st = state_[n_ + i];
    const int id = 2 * (n_ + i);
    if (lo - a > 0.0 && st != 0 && lo > -kInf) {
      consider(id, lo - a, kPrimalTol * (std::fabs(lo) + row_abs_[i] * xmax));
    }
    if (a - hi > 0.0 && st != 1 && hi < kInf) {
      consider(id + 1, a - hi, kPrimalTol * (std::fabs(hi) + row_abs_[i] * xmax));
    }
  }
  return r;
}

// Bland's rule: the violated half-space of smallest id.
int DenseLp::firstViolated(double& violation, double xmax) const {
  for (int j = 0; j < n_; ++j) {
    const int st = state_[j];
    if (st != 0 && lo_[j] > -kInf && lo_[j] - x_[j] > kPrimalTol * (std::fabs(lo_[j]) + xmax)) {
      violation = lo_[j] - x_[j];
      return 2 * j;
    }
    if (st != 1 && hi_[j] < kInf && x_[j] - hi_[j] > kPrimalTol * (std::fabs(hi_[j]) + xmax)) {
      violation = x_[j] - hi_[j];
      return 2 * j + 1;
    }
  }
  for (int i = 0; i < numRows(); ++i) {
    const double lo = rows_.lo[i], hi = rows_.hi[i];
    if (lo <= -kInf && hi >= kInf) continue;
    const int st = state_[n_ + i];
    const double a = act_[i], scale = row_abs_[i] * xmax;
    if (st != 0 && lo > -kInf && lo - a > kPrimalTol * (std::fabs(lo) + scale)) {
      violation = lo - a;
      return 2 * (n_ + i);
    }
    if (st != 1 && hi < kInf && a - hi > kPrimalTol * (std::fabs(hi) + scale)) {
      violation = a - hi;
      return 2 * (n_ + i) + 1;
    }
  }
  return -1;
}

// Dual steepest-edge weights, as Clp defines them: for a nonbasic column or
// row k (a basic variable of Clp's standard form), w_k = [k is a row] + sum
// over the basis positions i that hold rows of alpha_ki^2, alpha_k = W g_k:
// the squared norm of its row of Clp's basis inverse. (Clp's rule, rather
// than plain distance, because the planner's LPs have many optimal vertices
// and the cell search was tuned on the ones Clp picks: with distance
// pricing the search found worse plans on most benchmark fields.) Exact update for the pivot that
// brings r into position p (alpha_ = alpha_r, d_ = B^{-1} e_p, W not yet
// updated): with beta = alpha_kp / alpha_rp and m the row positions but p,
//   w_k' = w_k - [old p is a row] alpha_kp^2 - 2 beta alpha_k.(m alpha_r)
//          + beta^2 (|m alpha_r|^2 + [r is a row]).
void DenseLp::updateWeights(int r, int p) {
  const double ap = alpha_[p];
  const bool old_row = (basis_[p] >> 1) >= n_, new_row = (r >> 1) >= n_;
  double ma2 = 0.0;
  for (int i = 0; i < n_; ++i) {
    const bool row = i != p && (basis_[i] >> 1) >= n_;
    tmp_[i] = row ? alpha_[i] : 0.0;
    ma2 += tmp_[i] * tmp_[i];
  }
  u_.noalias() = W_.transpose() * tmp_;
  const double tail = ma2 + (new_row ? 1.0 : 0.0);
  auto update = [&](int k, double akp, double dot) {
    const double beta = akp / ap;
    double w = weight_[k] - (old_row ? akp * akp : 0.0) - 2.0 * beta * dot + beta * beta * tail;
    weight_[k] = std::max(w, (k >= n_ ? 1.0 : 0.0) + (new_row ? beta * beta : 0.0));
  };
  for (int j = 0; j < n_; ++j) {
    if (state_[j] < 0) update(j, d_[j], u_[j]);
  }
  // One pass over the rows: weights, and the activities for the step dx_.
  const int m = numRows();
  for (int i = 0; i < m; ++i) {
    const int begin = rows_.start[i], end = rows_.start[i + 1];
    double move = 0.0;
    for (int q = begin; q < end; ++q) move += rows_.vals[q] * dx_[rows_.cols[q]];
    act_[i] += move;
    if (state_[n_ + i] >= 0) continue;
    double akp = 0.0, dot = 0.0;
    for (int q = begin; q < end; ++q) {
      const double v = rows_.vals[q];
      const int c = rows_.cols[q];
      akp += v * d_[c];
      dot += v * u_[c];
    }
    update(n_ + i, akp, dot);
  }
  dx_.setZero();
  // The leaving one: alpha = (e_p - alpha_r) / alpha_rp but at p, 1 / alpha_rp.
  weight_[basis_[p] >> 1] = (old_row ? 1.0 : 0.0) + tail / (ap * ap);
}

// Exact weight of column or row k (rows added after a solve).
double DenseLp::exactWeight(int k) {
  tmp_.setZero();
  if (k < n_) {
    tmp_ = W_.col(k);
  } else {
    for (int q = rows_.start[k - n_]; q < rows_.start[k - n_ + 1]; ++q) {
      tmp_.noalias() += rows_.vals[q] * W_.col(rows_.cols[q]);
    }
  }
  double w = k >= n_ ? 1.0 : 0.0;
  for (int i = 0; i < n_; ++i) {
    if ((basis_[i] >> 1) >= n_) w += tmp_[i] * tmp_[i];
  }
  return w;
}

// Half-space r (violated by `violation`) replaces basis position p.
void DenseLp::pivot(int r, int p, double violation) {
  const double ap = alpha_[p];
  // Dual: r enters with multiplier t, the others move along -alpha.
  const double t = std::max(0.0, y_[p] / ap);
  // A run of steps without dual progress may cycle: Bland's rule until progress.
  if (y_[p] > kDualTol * cmax_) {
    stall_ = 0;
    bland_ = false;
  } else if (++stall_ > kStallPivots + n_) {
    bland_ = true;
  }
  y_.noalias() -= t * alpha_;
  y_[p] = t;
  // Primal: along B^{-1} e_p until r is tight (p becomes slack).
  d_.noalias() = W_.row(p).transpose();
  x_.noalias() += (violation / ap) * d_;
  dx_.noalias() += (violation / ap) * d_;
  updateWeights(r, p);
  // Rank-1 update of W = (A_B^T)^{-1} for the new row p of A_B.
  d_ /= ap;
  alpha_[p] -= 1.0;
  W_.noalias() -= alpha_ * d_.transpose();
  const int old = basis_[p];
  state_[old >> 1] = -1;
  basis_[p] = r;
  state_[r >> 1] = static_cast<std::int8_t>(r & 1);
  hB_[p] = rhs(r);
  ++since_refactor_;
  clean_ = false;
}

// Width of the box a basic half-space belongs to (its opposite side is
// finite): moving to the opposite side keeps the basis. -1 if none.
double DenseLp::flipRange(int id) const {
  const int k = id >> 1;
  double lo, hi;
  if (k < n_) {
    if (artificial_[k]) return -1.0;
    lo = col_lo_[k];
    hi = col_hi_[k];
  } else {
    lo = rows_.lo[k - n_];
    hi = rows_.hi[k - n_];
  }
  return finite(lo) && finite(hi) && hi >= lo ? hi - lo : -1.0;
}

// The dual ratio test for entering half-space r, long-step: a boxed basic
// half-space whose multiplier reaches zero flips to its opposite side while
// r stays violated (the bound-flipping ratio test; the positions and times
// are boxed, so this saves many pivots). Among near-ties (Harris' tolerance)
// the largest pivot leaves. Returns the leaving position, or -1 when no x
// meets r and the basis (no flips are made then).
int DenseLp::ratioTest(int r, double& violation) {
  const double tol_piv = kPivotTol * alpha_.cwiseAbs().maxCoeff();
  const double tol_d = kDualTol * cmax_;
  cand_.clear();
  for (int i = 0; i < n_; ++i) {
    if (alpha_[i] > tol_piv) cand_.push_back({std::max(y_[i], 0.0) / alpha_[i], i});
  }
  if (cand_.empty()) return -1;
  if (bland_) {
    // Smallest ratio, ties to the smallest id; no flips.
    double t_min = std::numeric_limits<double>::infinity();
    for (const auto& c : cand_) t_min = std::min(t_min, c.first);
    int p = -1;
    for (const auto& c : cand_) {
      if (c.first <= t_min && (p < 0 || basis_[c.second] < basis_[p])) p = c.second;
    }
    return p;
  }
  std::sort(cand_.begin(), cand_.end());
  // Harris' bound on the step from each candidate on.
  const int nc = static_cast<int>(cand_.size());
  bound_.resize(nc);
  double tmax = std::numeric_limits<double>::infinity();
  for (int q = nc - 1; q >= 0; --q) {
    const int i = cand_[q].second;
    tmax = std::min(tmax, (std::max(y_[i], 0.0) + tol_d) / alpha_[i]);
    bound_[q] = tmax;
  }
  const double xmax = std::max(1.0, x_.cwiseAbs().maxCoeff());
  const double tol_r = primalTol(r, xmax);
  double delta = violation;
  int q = 0, flips = 0, p = -1;
  while (q < nc) {
    // The bucket of candidates within Harris' bound.
    int e = q, best = q;
    double capacity = 0.0;
    bool all_flip = true;
    for (; e < nc && cand_[e].first <= bound_[q]; ++e) {
      const int i = cand_[e].second;
      const double range = flipRange(basis_[i]);
      if (range < 0.0) {
        all_flip = false;
      } else {
        capacity += alpha_[i] * range;
      }
      if (alpha_[i] > alpha_[cand_[best].second]) best = e;
    }
    if (all_flip && delta - capacity > tol_r) {
      delta -= capacity;
      flips = e;
      q = e;
      continue;
    }
    p = cand_[best].second;
    break;
  }
  if (p < 0) return -1;  // flipping every candidate leaves r violated
  for (int f = 0; f < flips; ++f) {
    const int i = cand_[f].second;
    d_.noalias() = W_.row(i).transpose();
    x_.noalias() += flipRange(basis_[i]) * d_;
    dx_.noalias() += flipRange(basis_[i]) * d_;
    W_.row(i) *= -1.0;
    y_[i] = -y_[i];
    alpha_[i] = -alpha_[i];
    basis_[i] ^= 1;
    state_[basis_[i] >> 1] = static_cast<std::int8_t>(basis_[i] & 1);
    hB_[i] = rhs(basis_[i]);
  }
  if (flips > 0) violation = std::max(0.0, rhs(r) - dotX(r));
  return p;
}

bool DenseLp::refactor() {
  M_.setZero(n_, n_);
  for (int i = 0; i < n_; ++i) {
    const int id = basis_[i], k = id >> 1;
    const double sigma = (id & 1) ? -1.0 : 1.0;
    if (k < n_) {
      M_(k, i) = sigma;
    } else {
      for (int q = rows_.start[k - n_]; q < rows_.start[k - n_ + 1]; ++q) {
        M_(rows_.cols[q], i) += sigma * rows_.vals[q];
      }
    }
  }
  lu_.compute(M_);
  const double rc = lu_.rcond();
  if (!(rc >= kMinRcond)) return false;  // also NaN
  W_ = lu_.inverse();
  x_.noalias() = W_.transpose() * hB_;
  y_.noalias() = W_ * c_;
  recomputeActivities();
  since_refactor_ = 0;
  return true;
}

// One step of iterative refinement of x (A_B x = h_B) and y (A_B^T y = c);
// returns whether the basic half-spaces then hold within tolerance.
bool DenseLp::refine() {
  for (int i = 0; i < n_; ++i) tmp_[i] = hB_[i] - dotX(basis_[i]);
  x_.noalias() += W_.transpose() * tmp_;
  tmp_ = c_;
  for (int i = 0; i < n_; ++i) {
    const int id = basis_[i], k = id >> 1;
    const double v = (id & 1) ? -y_[i] : y_[i];
    if (k < n_) {
      tmp_[k] -= v;
    } else {
      for (int q = rows_.start[k - n_]; q < rows_.start[k - n_ + 1]; ++q) {
        tmp_[rows_.cols[q]] -= v * rows_.vals[q];
      }
    }
  }
  y_.noalias() += W_ * tmp_;
  recomputeActivities();
  const double xmax = std::max(1.0, x_.cwiseAbs().maxCoeff());
  for (int i = 0; i < n_; ++i) {
    if (std::fabs(hB_[i] - dotX(basis_[i])) > primalTol(basis_[i], xmax)) return false;
  }
  return true;
}

// x is primal feasible: check the multipliers, and that no artificial bound
// carries weight in the dual certificate.
DenseLp::Status DenseLp::certifyOptimal() {
  const double tol_d = kDualTol * cmax_;
  for (int i = 0; i < n_; ++i) {
    if (y_[i] < -2.0 * tol_d) return fail("dual infeasible at the end");
    const int id = basis_[i], k = id >> 1;
    if (k < n_ && (artificial_[k] & (1 << (id & 1))) && y_[i] > tol_d) {
      return fail("an artificial bound is binding");
    }
  }
  objective_ = c_.dot(x_);
  return Status::kOptimal;
}

DenseLp::Status DenseLp::fail(const char* why) {
  failed_ = true;
  error_ = why;
  return Status::kError;
}

DenseLp::Status DenseLp::solveEmpty() {
  // No columns: every row is the constant 0.
  x_.resize(0);
  objective_ = 0.0;
  for (int i = 0; i < numRows(); ++i) {
    if (rows_.lo[i] > kPrimalTol * std::fabs(rows_.lo[i]) || rows_.hi[i] < -kPrimalTol * std::fabs(rows_.hi[i])) {
      return Status::kInfeasible;
    }
  }
  return Status::kOptimal;
}

DenseLp::Status DenseLp::solve() {
  iterations_ = 0;
  stall_ = 0;
  bland_ = false;
  if (failed_) return Status::kError;
  if (numCols() == 0) return solveEmpty();
  if (!initialized_) {
    initBasis();
    initialized_ = true;
  }
  state_.resize(n_ + numRows(), -1);
  // Rows new to the basis get their exact weights; on the starting basis (no
  // rows in it) that is 1 for every row, without the O(n nnz) products.
  const bool rows_in_basis = std::any_of(basis_.begin(), basis_.end(), [&](int id) { return (id >> 1) >= n_; });
  for (int k = static_cast<int>(weight_.size()); k < n_ + numRows(); ++k) {
    weight_.push_back(rows_in_basis ? exactWeight(k) : 1.0);
  }
  recomputeActivities();
  const long cap = 50 + 10L * (n_ + numRows());
  for (;;) {
    if (iterations_ > cap) return fail("iteration limit");
    if (since_refactor_ >= kRefactorEvery && !refactor()) return fail("ill-conditioned basis");
    double violation = 0.0;
    const int r = price(violation);
    if (r < 0) {
      if (clean_) return certifyOptimal();
      // Candidate optimum: clean x and y, then look again.
      if (!refine() && (!refactor() || !refine())) return fail("inaccurate basis solution");
      clean_ = true;
      continue;
    }
    alphaOf(r);
    const int p = ratioTest(r, violation);
    if (p < 0) {
      // g_r is a nonpositive combination of the basis: no x meets r and the
      // basis. Confirm with a fresh inverse, and refuse a proof that uses an
      // artificial bound.
      if (since_refactor_ > 0) {
        if (!refactor()) return fail("ill-conditioned basis");
        continue;
      }
      const double tol_piv = kPivotTol * alpha_.cwiseAbs().maxCoeff();
      for (int i = 0; i < n_; ++i) {
        const int id = basis_[i], k = id >> 1;
        if (k < n_ && (artificial_[k] & (1 << (id & 1))) && alpha_[i] < -tol_piv) {
          return fail("infeasibility proof uses an artificial bound");
        }
      }
      return Status::kInfeasible;
    }
    pivot(r, p, violation);
    ++iterations_;
  }
}

}  // namespace stplan::planner::internal
