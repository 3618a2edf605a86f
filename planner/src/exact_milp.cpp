#include "exact_milp.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <coin/CbcHeuristic.hpp>
#include <coin/CbcHeuristicFPump.hpp>
#include <coin/CbcModel.hpp>
#include <coin/CglClique.hpp>
#include <coin/CglFlowCover.hpp>
#include <coin/CglGomory.hpp>
#include <coin/CglKnapsackCover.hpp>
#include <coin/CglMixedIntegerRounding2.hpp>
#include <coin/CglProbing.hpp>
#include <coin/CoinPackedMatrix.hpp>
#include <coin/OsiClpSolverInterface.hpp>

#include "lower_bound.h"
#include "lp/row_matrix.h"
#include "search/speed_rows.h"
#include "stplan/planner/checker.h"

namespace stplan::planner::internal {

namespace {

// A face value >= -kOptionTolerance at a fixed point (the start, the goal
// line) or somewhere in the waypoint region keeps that face as a choice.
// Looser than the LP's rows, so no feasible choice is ever dropped; the rows
// themselves are exact (a.z + b >= 0).
constexpr double kOptionTolerance = 1e-7;
// Tolerance for splitting the warm-start plan into face-separated segments:
// the planner's points satisfy its rows to 1e-10, its simplified segments to
// rounding.
constexpr double kWarmTolerance = 1e-7;
// Slack on T <= (warm-start arrival): keeps the warm start feasible after
// rounding while the big-M region stays as small as the warm start allows.
constexpr double kWarmSlack = 1e-6;
// The warm-start run of the normal planner gets this share of the time limit.
constexpr double kWarmShare = 0.25;
// Relative gap (to max(1, T)) within which the optimum counts as proved:
// Cbc's own stopping gap plus the polishing LP's rounding.
constexpr double kProvedGap = 1e-6;
// Cbc always gets at least this long (s), even if the warm start used it all.
constexpr double kMinMilpSeconds = 0.05;

// RowMatrix's bound for Clp: +-kInf are Coin's infinities.
double coinBound(double v) {
  if (v <= -RowMatrix::kInf) return -COIN_DBL_MAX;
  if (v >= RowMatrix::kInf) return COIN_DBL_MAX;
  return v;
}

// The rows' bounds for Clp.
void coinBounds(const RowMatrix& rows, std::vector<double>& lo, std::vector<double>& hi) {
  lo.resize(rows.rows());
  hi.resize(rows.rows());
  for (int r = 0; r < rows.rows(); ++r) {
    lo[r] = coinBound(rows.lo[r]);
    hi[r] = coinBound(rows.hi[r]);
  }
}

// The rows as Coin's row-ordered matrix over n columns.
CoinPackedMatrix coinMatrix(const RowMatrix& rows, int n) {
  return CoinPackedMatrix(false, n, rows.rows(), rows.entries(), rows.vals.data(), rows.cols.data(),
                          rows.start.data(), nullptr);
}

// The MILP in row form, handed to Osi in one piece.
struct Milp {
  std::vector<double> col_lo, col_hi, cost;
  std::vector<char> integer;
  std::vector<std::string> names;
  RowMatrix row_matrix;

  int addCol(double lo, double hi, double c, bool is_int, std::string name) {
    col_lo.push_back(lo);
    col_hi.push_back(hi);
    cost.push_back(c);
    integer.push_back(is_int ? 1 : 0);
    names.push_back(std::move(name));
    return static_cast<int>(col_lo.size()) - 1;
  }
  void addRow(const std::vector<int>& cols, const std::vector<double>& vals, double lo, double hi) {
    row_matrix.addRow(cols, vals, lo, hi);
  }
  int rows() const { return row_matrix.rows(); }
  int cols() const { return static_cast<int>(col_lo.size()); }
};

// a . z + c with z one point of the plan: columns for the waypoints z_1..z_(K-1),
// constants for z_0 = start, the goal position and a column for T at z_K.
struct Affine {
  std::vector<int> cols;
  std::vector<double> vals;
  double c = 0.0;
};

// The region every waypoint of a plan arriving by T_ub lies in: the
// workspace box, t in [t_start, T_ub], reachable from the start and able to
// reach the goal by T_ub under the speed rows (sums of the per-segment rows,
// so valid for every point of every feasible plan). The big-M of a face row
// is the exact minimum of its face over this region: the tightest M valid
// for an arbitrary waypoint.
class Region {
 public:
  Region(const Problem& p, double t_ub) : d_(p.dim) {
    const int n = d_ + 1;
    std::vector<double> lo(n), hi(n), zero(n, 0.0);
    for (int c = 0; c < d_; ++c) {
      lo[c] = p.ws_min[c];
      hi[c] = p.ws_max[c];
    }
    lo[d_] = p.t_start;
    hi[d_] = t_ub;
    // For every direction: reachable from the start, dir . (x - start) <=
    // cap (t - t_start), and able to reach the goal by t_ub, dir . (goal - x)
    // <= cap (t_ub - t): the speed rows of start -> z and z -> (goal, t_ub).
    VecX goal_by_t_ub(n);
    goal_by_t_ub.head(d_) = p.goal;
    goal_by_t_ub[d_] = t_ub;
    const SegmentEnd z = SegmentEnd::columns(0, d_);
    RowMatrix rows;
    for (const VecX& dir : p.speed.dirs) {
      addSpeedRow(p.speed, dir, SegmentEnd::fixed(p.start), z, rows);
      addSpeedRow(p.speed, dir, z, SegmentEnd::fixed(goal_by_t_ub), rows);
    }
    std::vector<double> rlo, rhi;
    coinBounds(rows, rlo, rhi);
    lp_.messageHandler()->setLogLevel(0);
    lp_.loadProblem(coinMatrix(rows, n), lo.data(), hi.data(), zero.data(), rlo.data(), rhi.data());
    lp_.initialSolve();
    empty_ = !lp_.isProvenOptimal();
  }

  bool empty() const { return empty_; }

  // min (sense 1) or max (sense -1) of a . z + b over the region.
  double extreme(const SpaceTimeFace& f, double sense) {
    std::vector<double> obj(f.a.data(), f.a.data() + d_ + 1);
    lp_.setObjective(obj.data());
    lp_.setObjSense(sense);
    lp_.resolve();
    if (!lp_.isProvenOptimal()) lp_.initialSolve();
    return lp_.getObjValue() + f.b;
  }

 private:
  int d_;
  OsiClpSolverInterface lp_;
  bool empty_ = false;
};

// One obstacle piece in the MILP: the faces it can be passed by, with the
// minimum of each over the waypoint region (the big-M is its negative part).
struct PieceUse {
  int piece = 0;
  std::vector<int> faces;
  std::vector<double> region_min;
};

struct Formulation {
  std::vector<PieceUse> pieces;
  int pruned = 0;
  bool region_empty = false;
};

Formulation choosePieces(const Problem& p, double t_ub) {
  Formulation out;
  Region region(p, t_ub);
  if (region.empty()) {
    out.region_empty = true;
    return out;
  }
  for (int j = 0; j < static_cast<int>(p.pieces.size()); ++j) {
    const auto& faces = p.pieces[j].faces;
    PieceUse use{j, {}, {}};
    bool never_met = false;
    for (int f = 0; f < static_cast<int>(faces.size()) && !never_met; ++f) {
      const double lo = region.extreme(faces[f], 1.0);
      if (lo >= 0.0) never_met = true;  // the whole region is outside this face
      const double hi = region.extreme(faces[f], -1.0);
      if (hi < -kOptionTolerance) continue;  // no point of the region is outside it
      use.faces.push_back(f);
      use.region_min.push_back(lo);
    }
    if (never_met) {
      ++out.pruned;
      continue;
    }
    out.pieces.push_back(std::move(use));
  }
  return out;
}

// Splits the trajectory's segments where needed so that each one is outside
// every used piece by a single face (a simplified plan may merge segments
// of two cells). Greedy: from each point go as far as every piece still has
// a face that holds, which gives the fewest splits. Empty on failure.
std::vector<VecX> faceSeparated(const Problem& p, const Formulation& form, const Trajectory& tr) {
  const int d = p.dim;
  std::vector<VecX> pts;
  for (const Waypoint& w : tr) {
    VecX z(d + 1);
    z.head(d) = w.x;
    z[d] = w.t;
    pts.push_back(z);
  }
  std::vector<VecX> out{pts.front()};
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const VecX& a = pts[i];
    const VecX& b = pts[i + 1];
    double s = 0.0;
    while (s < 1.0) {
      double next = 1.0;
      for (const PieceUse& use : form.pieces) {
        double reach = -1.0;
        for (const SpaceTimeFace& f : p.pieces[use.piece].faces) {
          const double v0 = f.eval(a), v1 = f.eval(b);
          const double vs = v0 + s * (v1 - v0);
          if (vs < -kWarmTolerance) continue;
          reach = std::max(reach, v1 >= v0 ? 1.0 : std::min(1.0, (v0 + kWarmTolerance) / (v0 - v1)));
        }
        next = std::min(next, reach);
      }
      if (next <= s + 1e-12) return {};
      s = next;
      out.push_back(s >= 1.0 ? b : VecX(a + s * (b - a)));
    }
  }
  return out;
}

// The K-segment model: its matrix, the columns of every waypoint and of T,
// and the warm start's value of every binary (empty without a warm start).
struct Model {
  Milp m;
  std::vector<int> point_col;  // first column of z_i (x then t); -1 for z_0 and z_K
  int col_T = -1;
  std::vector<double> warm_values;
  int binaries = 0;
};

// Builds the MILP of exact_milp.h row by row: the columns, then the speed and
// time rows of every segment, then the face choices of every segment and
// piece (that order is the row order Cbc sees).
class ModelBuilder {
 public:
  ModelBuilder(const Scenario& sc, const Problem& p, const Formulation& form, const std::vector<VecX>& warm_points,
               int K, double t_lo, double t_ub)
      : sc_(sc), p_(p), form_(form), warm_points_(warm_points), K_(K), d_(p.dim), t_lo_(t_lo), t_ub_(t_ub) {}

  // The model, or nothing with the reason in `why_not`.
  std::optional<Model> build(std::string& why_not) {
    addColumns();
    addSegmentRows();
    for (int i = 0; i < K_; ++i) {
      for (const PieceUse& use : form_.pieces) {
        if (!addFaceChoice(i, use, why_not)) return std::nullopt;
      }
    }
    return std::move(model_);
  }

 private:
  // Columns: the waypoints z_1..z_(K-1), then T.
  void addColumns() {
    Milp& m = model_.m;
    model_.point_col.assign(K_ + 1, -1);
    for (int i = 1; i < K_; ++i) {
      model_.point_col[i] = m.cols();
      for (int c = 0; c < d_; ++c) {
        m.addCol(p_.ws_min[c], p_.ws_max[c], 0.0, false, "x" + std::to_string(i) + "_" + std::to_string(c));
      }
      m.addCol(p_.t_start, t_ub_, 0.0, false, "t" + std::to_string(i));
    }
    model_.col_T = m.addCol(t_lo_, t_ub_, 1.0, false, "T");
  }

  // a . z_i + b over the columns of point i.
  Affine expr(int i, const VecX& a, double b) const {
    Affine e;
    e.c = b;
    for (int c = 0; c <= d_; ++c) {
      if (a[c] == 0.0) continue;
      if (i == 0) {
        e.c += a[c] * p_.start[c];
      } else if (i == K_) {
        if (c < d_) {
          e.c += a[c] * p_.goal[c];
        } else {
          e.cols.push_back(model_.col_T);
          e.vals.push_back(a[c]);
        }
      } else {
        e.cols.push_back(model_.point_col[i] + c);
        e.vals.push_back(a[c]);
      }
    }
    return e;
  }

  // Point i of the plan as a segment end: the start, the waypoint's columns
  // or the goal at T.
  SegmentEnd end(int i) const {
    if (i == 0) return SegmentEnd::fixed(p_.start);
    if (i == K_) return SegmentEnd::at(p_.goal, model_.col_T);
    return SegmentEnd::columns(model_.point_col[i], model_.point_col[i] + d_);
  }

  // Speed rows (the planner's own, internal::speedLimit) and t non-decreasing
  // on every segment, as in the sequence LP.
  void addSegmentRows() {
    for (int i = 0; i < K_; ++i) internal::addSegmentRows(p_.speed, end(i), end(i + 1), model_.m.row_matrix);
  }

  // The faces of `use` segment i may use: those that can hold at its fixed
  // endpoints (the start; the goal at some T in [t_lo, t_ub]), as indices
  // into use.faces.
  std::vector<int> faceOptions(int i, const PieceUse& use) const {
    const auto& faces = p_.pieces[use.piece].faces;
    std::vector<int> options;
    for (int k = 0; k < static_cast<int>(use.faces.size()); ++k) {
      const SpaceTimeFace& f = faces[use.faces[k]];
      bool ok = true;
      if (i == 0) ok = ok && f.eval(p_.start) >= -kOptionTolerance;
      if (i + 1 == K_) {
        VecX zg(d_ + 1);
        zg.head(d_) = p_.goal;
        zg[d_] = f.a[d_] >= 0.0 ? t_ub_ : t_lo_;
        ok = ok && f.eval(zg) >= -kOptionTolerance;
      }
      if (ok) options.push_back(k);
    }
    return options;
  }

  // The row a . z + b + M (1 - y) >= 0 at each variable endpoint of segment
  // i, for face use.faces[k] and its binary y_col (-1: the only choice), M
  // the face's minimum over the endpoint's range (0: the row always holds).
  void addFaceRows(int i, const PieceUse& use, int k, int y_col) {
    const SpaceTimeFace& f = p_.pieces[use.piece].faces[use.faces[k]];
    for (int e : {i, i + 1}) {
      if (e == 0) continue;  // the start: checked by faceOptions
      Affine a = expr(e, f.a, f.b);
      if (a.cols.empty()) continue;  // constant (a static face at the goal): filtered by faceOptions
      double lo = use.region_min[k];
      if (e == K_) {
        VecX zg(d_ + 1);
        zg.head(d_) = p_.goal;
        zg[d_] = f.a[d_] >= 0.0 ? t_lo_ : t_ub_;
        lo = f.eval(zg);
      }
      const double M = y_col < 0 ? 0.0 : std::max(0.0, -lo);
      if (y_col >= 0 && M == 0.0) continue;  // holds everywhere this endpoint can be
      if (y_col >= 0) {
        a.cols.push_back(y_col);
        a.vals.push_back(-M);
      }
      model_.m.addRow(a.cols, a.vals, -a.c - M, RowMatrix::kInf);
    }
  }

  // Segment i passes piece `use` by one of its faces: a binary per face with
  // sum 1 (none where one face is the only choice). False when no face can.
  bool addFaceChoice(int i, const PieceUse& use, std::string& why_not) {
    const std::vector<int> options = faceOptions(i, use);
    if (options.empty()) {
      why_not = "no plan with " + std::to_string(K_) + " segments: segment " + std::to_string(i) +
                " can pass no face of obstacle " + sc_.obstacles[p_.pieces[use.piece].obstacle].id;
      return false;
    }
    if (options.size() == 1) {
      addFaceRows(i, use, options[0], -1);
      return true;
    }
    Milp& m = model_.m;
    std::vector<int> y_cols;
    int warm_pick = -1;
    double warm_best = -kForever;
    for (int k : options) {
      const int y = m.addCol(0.0, 1.0, 0.0, true,
                             "y" + std::to_string(i) + "_" + std::to_string(use.piece) + "_" +
                                 std::to_string(use.faces[k]));
      y_cols.push_back(y);
      ++model_.binaries;
      addFaceRows(i, use, k, y);
      if (!warm_points_.empty()) {
        // The warm start's pick: the face it is farthest outside of at both ends.
        const SpaceTimeFace& f = p_.pieces[use.piece].faces[use.faces[k]];
        const double v = std::min(f.eval(warm_points_[i]), f.eval(warm_points_[i + 1]));
        if (v > warm_best) {
          warm_best = v;
          warm_pick = y;
        }
      }
    }
    m.addRow(y_cols, std::vector<double>(y_cols.size(), 1.0), 1.0, 1.0);
    if (!warm_points_.empty()) {
      model_.warm_values.resize(m.cols(), 0.0);
      model_.warm_values[warm_pick] = 1.0;
    }
    return true;
  }

  const Scenario& sc_;
  const Problem& p_;
  const Formulation& form_;
  const std::vector<VecX>& warm_points_;
  const int K_, d_;
  const double t_lo_, t_ub_;
  Model model_;
};

// The pieces the model needs and the warm start's points (empty: none) on
// K + 1 points, with the t_ub they were chosen for.
struct WarmStart {
  Formulation form;
  std::vector<VecX> points;
  double t_ub = 0.0;
};

// With a warm start every better plan arrives by its arrival, which bounds
// every waypoint's time and so the big-Ms; without, the horizon does.
WarmStart prepareWarmStart(const Problem& p, const Plan& warm, int K) {
  WarmStart out;
  out.t_ub = p.horizon;
  const bool have_warm = warm.status == PlanStatus::kSolved && static_cast<int>(warm.trajectory.size()) - 1 <= K;
  if (have_warm) {
    out.t_ub = std::min(p.horizon, warm.arrivalTime() + kWarmSlack);
    out.form = choosePieces(p, out.t_ub);
    if (!out.form.region_empty) out.points = faceSeparated(p, out.form, warm.trajectory);
    if (out.points.empty() || static_cast<int>(out.points.size()) - 1 > K) {
      out.points.clear();
      out.t_ub = p.horizon;
    }
  }
  if (out.points.empty()) out.form = choosePieces(p, out.t_ub);
  return out;
}

// The model in Clp, with its integer columns and names.
void loadModel(const Milp& m, OsiClpSolverInterface& solver) {
  solver.messageHandler()->setLogLevel(0);
  std::vector<double> row_lo, row_hi;
  coinBounds(m.row_matrix, row_lo, row_hi);
  solver.loadProblem(coinMatrix(m.row_matrix, m.cols()), m.col_lo.data(), m.col_hi.data(), m.cost.data(),
                     row_lo.data(), row_hi.data());
  for (int c = 0; c < m.cols(); ++c) {
    if (m.integer[c]) solver.setInteger(c);
    solver.setColName(c, m.names[c]);
  }
}

// The LP left over with every binary fixed to `values` (rounded): its
// solution, or nothing when it has none.
std::optional<std::vector<double>> fixedFacesLp(const OsiClpSolverInterface& pristine, const Milp& m,
                                                const std::vector<double>& values, double* objective) {
  OsiClpSolverInterface lp(pristine);
  lp.messageHandler()->setLogLevel(0);
  for (int c = 0; c < m.cols(); ++c) {
    if (m.integer[c]) {
      const double r = std::round(values[c]);
      lp.setColBounds(c, r, r);
    }
  }
  lp.initialSolve();
  if (!lp.isProvenOptimal()) return std::nullopt;
  if (objective != nullptr) *objective = lp.getObjValue();
  return std::vector<double>(lp.getColSolution(), lp.getColSolution() + m.cols());
}

// What branch and bound left.
struct CbcOutcome {
  std::vector<double> best;  // empty: no solution found
  bool proven_infeasible = false;
  bool proven_optimal = false;  // and the search completed, not stopped on time
  double best_possible = 0.0;
  double nodes = 0.0;
  double seconds = 0.0;
};

// Cbc on the model, from the completed warm start if there is one
// (`warm_solution` empty: none), within `time_limit_s` of `t0`.
CbcOutcome runCbc(const OsiClpSolverInterface& solver, const std::vector<double>& warm_solution,
                  double warm_objective, std::chrono::steady_clock::time_point t0, double time_limit_s) {
  const auto milp_t0 = std::chrono::steady_clock::now();
  CbcModel model(solver);
  model.setLogLevel(0);
  model.solver()->messageHandler()->setLogLevel(0);
  // Cbc's library defaults add no cuts and no heuristics; these are the
  // generators its stand-alone solver uses by default. (CbcMain1 itself,
  // with its preprocessing, crashes in ClpPresolve on these models with
  // Debian's Cbc 2.10.8.) Clique cuts suit the sum-to-one face rows,
  // probing and MIR the big-M rows.
  CglProbing probing;
  probing.setUsingObjective(true);
  probing.setMaxPass(3);
  probing.setMaxProbe(100);
  probing.setMaxLook(50);
  probing.setRowCuts(3);
  CglGomory gomory;
  gomory.setLimit(300);
  CglKnapsackCover knapsack;
  CglClique clique;
  clique.setStarCliqueReport(false);
  clique.setRowCliqueReport(false);
  CglMixedIntegerRounding2 mir;
  CglFlowCover flow;
  model.addCutGenerator(&probing, -1, "Probing");
  model.addCutGenerator(&gomory, -1, "Gomory");
  model.addCutGenerator(&knapsack, -1, "Knapsack");
  model.addCutGenerator(&clique, -1, "Clique");
  model.addCutGenerator(&mir, -1, "MixedIntegerRounding2");
  model.addCutGenerator(&flow, -1, "FlowCover");
  CbcRounding rounding(model);
  model.addHeuristic(&rounding);
  // The feasibility pump only when there is no incumbent from the warm start.
  CbcHeuristicFPump pump(model);
  if (warm_solution.empty()) model.addHeuristic(&pump);
  model.setUseElapsedTime(true);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  model.setMaximumSeconds(std::max(kMinMilpSeconds, time_limit_s - elapsed));
  model.initialSolve();
  if (!warm_solution.empty()) {
    // The incumbent and cutoff Cbc starts from (CbcModel::setBestSolution).
    model.setBestSolution(warm_solution.data(), static_cast<int>(warm_solution.size()), warm_objective, true);
  }
  model.branchAndBound();

  CbcOutcome out;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - milp_t0).count();
  out.nodes = model.getNodeCount();
  if (const double* best = model.bestSolution()) out.best.assign(best, best + solver.getNumCols());
  out.proven_infeasible = model.isProvenInfeasible();
  // Cbc issue #364: it can claim optimality after a time stop.
  out.proven_optimal = model.status() == 0 && model.isProvenOptimal() && !model.isSecondsLimitReached();
  out.best_possible = model.getBestPossibleObjValue();
  return out;
}

// The plan's trajectory from the MILP's columns: start, z_1..z_(K-1) and
// (goal, T), without the zero-length segments of a plan that needs fewer.
Trajectory milpTrajectory(const Problem& p, const Model& model, const std::vector<double>& x, int K) {
  const int d = p.dim;
  std::vector<VecX> points{p.start};
  for (int i = 1; i < K; ++i) {
    VecX z(d + 1);
    for (int c = 0; c <= d; ++c) z[c] = x[model.point_col[i] + c];
    points.push_back(z);
  }
  VecX zk(d + 1);
  zk.head(d) = p.goal;
  zk[d] = x[model.col_T];
  points.push_back(zk);

  Trajectory tr;
  for (const VecX& z : points) {
    Waypoint w{z[d], z.head(d)};
    // Time never runs backwards; clamp LP rounding of a zero-length segment.
    if (!tr.empty()) w.t = std::max(w.t, tr.back().t);
    if (!tr.empty() && w.t - tr.back().t <= 1e-12 && (w.x - tr.back().x).norm() <= 1e-12) continue;
    tr.push_back(w);
  }
  return tr;
}

// The warm start completed exactly: its face choices (model.warm_values)
// fixed, the LP left over solved, so that Cbc gets a solution that is
// feasible to LP accuracy (the planner's points meet the rows only to
// rounding). Empty when that LP has no solution.
std::vector<double> completeWarmStart(const OsiClpSolverInterface& pristine, Model& model, double& objective) {
  model.warm_values.resize(model.m.cols(), 0.0);
  std::optional<std::vector<double>> x = fixedFacesLp(pristine, model.m, model.warm_values, &objective);
  return x ? std::move(*x) : std::vector<double>{};
}

// A solved plan's bounds and gaps: Cbc's bound holds for K-segment plans;
// the free-space bound holds for those too, so the larger is still valid
// for them. Proved: the search completed and Cbc's bound meets the plan.
void addBounds(const CbcOutcome& cbc, double lower_bound, Plan& out) {
  const double arrival = out.arrivalTime();
  const double exact_bound = std::min(arrival, std::max(cbc.best_possible, lower_bound));
  const bool proved = cbc.proven_optimal && arrival - exact_bound <= kProvedGap * std::max(1.0, arrival);
  out.stats["exact_proved"] = proved ? 1.0 : 0.0;
  out.stats["exact_lower_bound"] = exact_bound;
  out.stats["mip_gap"] = arrival > 0.0 ? (arrival - exact_bound) / arrival : 0.0;
  out.stats["lower_bound"] = lower_bound;
  out.stats["optimality_gap"] = arrival > 0.0 ? (arrival - lower_bound) / arrival : 0.0;
}

}  // namespace

PlannerOptions warmStartOptions(const PlannerOptions& options) {
  PlannerOptions warm = options;
  warm.exact_segments = 0;
  warm.time_limit_s = kWarmShare * options.time_limit_s;
  return warm;
}

Plan planExact(const Scenario& sc, const Problem& p, const PlannerOptions& options,
               std::chrono::steady_clock::time_point t0, Plan out, const Plan& warm) {
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const int K = options.exact_segments;
  out.stats["exact_segments"] = K;
  auto fail = [&](PlanStatus status, std::string why) {
    out.status = status;
    out.reason = std::move(why);
    out.stats["plan_seconds"] = seconds();
    return out;
  };
  if (p.objective != ObjectiveType::kMinTime) {
    return fail(PlanStatus::kFailed, "--exact solves objective min_time only");
  }
  const double lower_bound = arrivalLowerBound(sc);

  // Warm start: the normal planner's plan, if it fits into K segments.
  out.stats["exact_warm_arrival"] = warm.status == PlanStatus::kSolved ? warm.arrivalTime() : 0.0;
  WarmStart start = prepareWarmStart(p, warm, K);
  out.stats["exact_pieces_used"] = static_cast<double>(start.form.pieces.size());
  out.stats["exact_pieces_pruned"] = static_cast<double>(start.form.pruned);
  const double t_lo = std::max(p.t_start, p.t_goal_min);
  if (start.form.region_empty || t_lo > start.t_ub) {
    return fail(PlanStatus::kInfeasible, "no motion from the start reaches the goal within the horizon");
  }
  // Pad a shorter warm start by repeating its last point (zero-length segments).
  while (!start.points.empty() && static_cast<int>(start.points.size()) < K + 1) {
    start.points.push_back(start.points.back());
  }

  std::string why_not;
  std::optional<Model> built = ModelBuilder(sc, p, start.form, start.points, K, t_lo, start.t_ub).build(why_not);
  if (!built) return fail(PlanStatus::kInfeasible, why_not);
  Model& model = *built;
  const Milp& m = model.m;
  out.stats["exact_binaries"] = model.binaries;
  out.stats["exact_rows"] = m.rows();

  OsiClpSolverInterface solver;
  loadModel(m, solver);
  const OsiClpSolverInterface pristine(solver);  // for the polishing LP below

  double warm_objective = 0.0;
  const std::vector<double> warm_solution =
      start.points.empty() ? std::vector<double>{} : completeWarmStart(pristine, model, warm_objective);
  out.stats["exact_warm_start"] = warm_solution.empty() ? 0.0 : 1.0;

  const CbcOutcome cbc = runCbc(solver, warm_solution, warm_objective, t0, options.time_limit_s);
  out.stats["exact_milp_seconds"] = cbc.seconds;
  out.stats["exact_nodes"] = cbc.nodes;
  if (cbc.best.empty()) {
    if (cbc.proven_infeasible) {
      return fail(PlanStatus::kInfeasible, "no collision-free plan with " + std::to_string(K) +
                                               " segments within the horizon (proved by the MILP)");
    }
    return fail(PlanStatus::kFailed, "the " + std::to_string(K) +
                                         "-segment MILP found no plan within the time limit");
  }

  // Polish: fix the chosen faces and solve the LP left over, so that the
  // waypoints satisfy the rows to LP accuracy rather than with Cbc's
  // integrality slack (a binary 1e-6 off times M would be a real overlap).
  std::vector<double> x = cbc.best;
  if (auto polished = fixedFacesLp(pristine, m, x, nullptr)) x = std::move(*polished);
  Trajectory tr = milpTrajectory(p, model, x, K);
  const CheckReport check = checkTrajectory(sc, tr);
  if (!check.valid) {
    return fail(PlanStatus::kFailed, "the MILP's plan fails the exact checker: " +
                                         (check.problems.empty() ? std::string("?") : check.problems.front()));
  }

  out.status = PlanStatus::kSolved;
  out.trajectory = std::move(tr);
  addBounds(cbc, lower_bound, out);
  out.stats["plan_seconds"] = seconds();
  return out;
}

}  // namespace stplan::planner::internal
