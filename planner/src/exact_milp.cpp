#include "exact_milp.h"

#include <algorithm>
#include <cmath>
#include <iterator>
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

// The MILP in row form, handed to Osi in one piece.
struct Milp {
  std::vector<double> col_lo, col_hi, cost;
  std::vector<char> integer;
  std::vector<std::string> names;
  std::vector<int> row_start{0}, row_cols;
  std::vector<double> row_vals, row_lo, row_hi;

  int addCol(double lo, double hi, double c, bool is_int, std::string name) {
    col_lo.push_back(lo);
    col_hi.push_back(hi);
    cost.push_back(c);
    integer.push_back(is_int ? 1 : 0);
    names.push_back(std::move(name));
    return static_cast<int>(col_lo.size()) - 1;
  }
  void addRow(const std::vector<int>& cols, const std::vector<double>& vals, double lo, double hi) {
    row_cols.insert(row_cols.end(), cols.begin(), cols.end());
    row_vals.insert(row_vals.end(), vals.begin(), vals.end());
    row_start.push_back(static_cast<int>(row_cols.size()));
    row_lo.push_back(lo);
    row_hi.push_back(hi);
  }
  int rows() const { return static_cast<int>(row_lo.size()); }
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
    std::vector<int> starts{0}, cols;
    std::vector<double> vals, rlo, rhi;
    for (const VecX& dir : p.speed.dirs) {
      // dir . (x - start) <= cap (t - t_start)   and   dir . (goal - x) <= cap (t_ub - t)
      for (double sign : {1.0, -1.0}) {
        for (int c = 0; c < d_; ++c) {
          cols.push_back(c);
          vals.push_back(sign * dir[c]);
        }
        cols.push_back(d_);
        vals.push_back(-sign * p.speed.cap);
        starts.push_back(static_cast<int>(cols.size()));
        rlo.push_back(-COIN_DBL_MAX);
        const double dx = dir.dot(sign > 0 ? p.start.head(d_) : VecX(p.goal));
        rhi.push_back(sign > 0 ? dx - p.speed.cap * p.t_start : -dx + p.speed.cap * t_ub);
      }
    }
    const CoinPackedMatrix m(false, n, static_cast<int>(rlo.size()), starts.back(), vals.data(),
                             cols.data(), starts.data(), nullptr);
    lp_.messageHandler()->setLogLevel(0);
    lp_.loadProblem(m, lo.data(), hi.data(), zero.data(), rlo.data(), rhi.data());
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

}  // namespace

Plan planExact(const Scenario& sc, const Problem& p, const PlannerOptions& options,
               std::chrono::steady_clock::time_point t0, Plan out) {
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const int K = options.exact_segments;
  const int d = p.dim;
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
  PlannerOptions warm_options = options;
  warm_options.exact_segments = 0;
  warm_options.time_limit_s = kWarmShare * options.time_limit_s;
  const Plan warm = plan(sc, warm_options);
  const bool have_warm = warm.status == PlanStatus::kSolved &&
                         static_cast<int>(warm.trajectory.size()) - 1 <= K;
  out.stats["exact_warm_arrival"] = warm.status == PlanStatus::kSolved ? warm.arrivalTime() : 0.0;

  // With a warm start every better plan arrives by its arrival, which bounds
  // every waypoint's time and so the big-Ms; without, the horizon does.
  double t_ub = p.horizon;
  Formulation form;
  std::vector<VecX> warm_points;
  if (have_warm) {
    t_ub = std::min(p.horizon, warm.arrivalTime() + kWarmSlack);
    form = choosePieces(p, t_ub);
    if (!form.region_empty) warm_points = faceSeparated(p, form, warm.trajectory);
    if (warm_points.empty() || static_cast<int>(warm_points.size()) - 1 > K) {
      warm_points.clear();
      t_ub = p.horizon;
    }
  }
  if (warm_points.empty()) form = choosePieces(p, t_ub);
  out.stats["exact_pieces_used"] = static_cast<double>(form.pieces.size());
  out.stats["exact_pieces_pruned"] = static_cast<double>(form.pruned);
  const double t_lo = std::max(p.t_start, p.t_goal_min);
  if (form.region_empty || t_lo > t_ub) {
    return fail(PlanStatus::kInfeasible, "no motion from the start reaches the goal within the horizon");
  }
  // Pad a shorter warm start by repeating its last point (zero-length segments).
  while (!warm_points.empty() && static_cast<int>(warm_points.size()) < K + 1) {
    warm_points.push_back(warm_points.back());
  }

  // Columns: the waypoints z_1..z_(K-1), then T.
  Milp m;
  std::vector<int> point_col(K + 1, -1);  // first column of z_i (x then t); -1 for z_0
  for (int i = 1; i < K; ++i) {
    point_col[i] = m.cols();
    for (int c = 0; c < d; ++c) {
      m.addCol(p.ws_min[c], p.ws_max[c], 0.0, false, "x" + std::to_string(i) + "_" + std::to_string(c));
    }
    m.addCol(p.t_start, t_ub, 0.0, false, "t" + std::to_string(i));
  }
  const int col_T = m.addCol(t_lo, t_ub, 1.0, false, "T");
  auto expr = [&](int i, const VecX& a, double b) {
    Affine e;
    e.c = b;
    for (int c = 0; c <= d; ++c) {
      if (a[c] == 0.0) continue;
      if (i == 0) {
        e.c += a[c] * p.start[c];
      } else if (i == K) {
        if (c < d) {
          e.c += a[c] * p.goal[c];
        } else {
          e.cols.push_back(col_T);
          e.vals.push_back(a[c]);
        }
      } else {
        e.cols.push_back(point_col[i] + c);
        e.vals.push_back(a[c]);
      }
    }
    return e;
  };

  // Speed rows (the planner's own, internal::speedLimit) and t non-decreasing
  // on every segment: dir . (x_(i+1) - x_i) - cap (t_(i+1) - t_i) <= 0.
  for (int i = 0; i < K; ++i) {
    for (const VecX& dir : p.speed.dirs) {
      VecX a(d + 1);
      a.head(d) = dir;
      a[d] = -p.speed.cap;
      Affine hi = expr(i + 1, a, 0.0), lo = expr(i, a, 0.0);
      for (double& v : lo.vals) v = -v;
      hi.cols.insert(hi.cols.end(), lo.cols.begin(), lo.cols.end());
      hi.vals.insert(hi.vals.end(), lo.vals.begin(), lo.vals.end());
      if (hi.cols.empty()) continue;  // K = 1 never: T is a column
      m.addRow(hi.cols, hi.vals, -COIN_DBL_MAX, lo.c - hi.c);
    }
    if (i >= 1) {
      m.addRow({i + 1 == K ? col_T : point_col[i + 1] + d, point_col[i] + d}, {1.0, -1.0}, 0.0,
               COIN_DBL_MAX);
    }
  }

  // Face choices. warm_y: the warm start's value of each binary.
  std::vector<double> warm_values;
  auto faceValueAt = [&](const SpaceTimeFace& f, int i) { return f.eval(warm_points[i]); };
  int binaries = 0;
  for (int i = 0; i < K; ++i) {
    for (const PieceUse& use : form.pieces) {
      const auto& faces = p.pieces[use.piece].faces;
      // The faces this segment may use: those that can hold at its fixed
      // endpoints (the start; the goal at some T in [t_lo, t_ub]).
      std::vector<int> options_k;  // index into use.faces
      for (int k = 0; k < static_cast<int>(use.faces.size()); ++k) {
        const SpaceTimeFace& f = faces[use.faces[k]];
        bool ok = true;
        if (i == 0) ok = ok && f.eval(p.start) >= -kOptionTolerance;
        if (i + 1 == K) {
          VecX zg(d + 1);
          zg.head(d) = p.goal;
          zg[d] = f.a[d] >= 0.0 ? t_ub : t_lo;
          ok = ok && f.eval(zg) >= -kOptionTolerance;
        }
        if (ok) options_k.push_back(k);
      }
      if (options_k.empty()) {
        return fail(PlanStatus::kInfeasible,
                    "no plan with " + std::to_string(K) + " segments: segment " + std::to_string(i) +
                        " can pass no face of obstacle " + sc.obstacles[p.pieces[use.piece].obstacle].id);
      }
      // The row a . z + b + M (1 - y) >= 0 at each variable endpoint, M the
      // face's minimum over the endpoint's range (0: the row always holds).
      auto faceRows = [&](int k, int y_col) {
        const SpaceTimeFace& f = faces[use.faces[k]];
        for (int e : {i, i + 1}) {
          if (e == 0) continue;  // the start: checked above
          Affine a = expr(e, f.a, f.b);
          if (a.cols.empty()) continue;  // constant (a static face at the goal): filtered above
          double lo = use.region_min[k];
          if (e == K) {
            VecX zg(d + 1);
            zg.head(d) = p.goal;
            zg[d] = f.a[d] >= 0.0 ? t_lo : t_ub;
            lo = f.eval(zg);
          }
          const double M = y_col < 0 ? 0.0 : std::max(0.0, -lo);
          if (y_col >= 0 && M == 0.0) continue;  // holds everywhere this endpoint can be
          if (y_col >= 0) {
            a.cols.push_back(y_col);
            a.vals.push_back(-M);
          }
          m.addRow(a.cols, a.vals, -a.c - M, COIN_DBL_MAX);
        }
      };
      if (options_k.size() == 1) {
        faceRows(options_k[0], -1);
        continue;
      }
      std::vector<int> y_cols;
      int warm_pick = -1;
      double warm_best = -kForever;
      for (int k : options_k) {
        const int y = m.addCol(0.0, 1.0, 0.0, true,
                               "y" + std::to_string(i) + "_" + std::to_string(use.piece) + "_" +
                                   std::to_string(use.faces[k]));
        y_cols.push_back(y);
        ++binaries;
        faceRows(k, y);
        if (!warm_points.empty()) {
          const SpaceTimeFace& f = faces[use.faces[k]];
          const double v = std::min(faceValueAt(f, i), faceValueAt(f, i + 1));
          if (v > warm_best) {
            warm_best = v;
            warm_pick = y;
          }
        }
      }
      m.addRow(y_cols, std::vector<double>(y_cols.size(), 1.0), 1.0, 1.0);
      if (!warm_points.empty()) {
        warm_values.resize(m.cols(), 0.0);
        warm_values[warm_pick] = 1.0;
      }
    }
  }
  out.stats["exact_binaries"] = binaries;
  out.stats["exact_rows"] = m.rows();

  OsiClpSolverInterface solver;
  solver.messageHandler()->setLogLevel(0);
  {
    const CoinPackedMatrix matrix(false, m.cols(), m.rows(), m.row_start.back(), m.row_vals.data(),
                                  m.row_cols.data(), m.row_start.data(), nullptr);
    solver.loadProblem(matrix, m.col_lo.data(), m.col_hi.data(), m.cost.data(), m.row_lo.data(),
                       m.row_hi.data());
  }
  for (int c = 0; c < m.cols(); ++c) {
    if (m.integer[c]) solver.setInteger(c);
    solver.setColName(c, m.names[c]);
  }
  const OsiClpSolverInterface pristine(solver);  // for the polishing LP below

  // The warm start completed exactly: its face choices fixed, the LP left
  // over solved, so that Cbc gets a solution that is feasible to LP
  // accuracy (the planner's points meet the rows only to rounding).
  std::vector<double> warm_solution;
  double warm_objective = 0.0;
  if (!warm_points.empty()) {
    warm_values.resize(m.cols(), 0.0);
    OsiClpSolverInterface lp(pristine);
    lp.messageHandler()->setLogLevel(0);
    for (int c = 0; c < m.cols(); ++c) {
      if (m.integer[c]) lp.setColBounds(c, warm_values[c], warm_values[c]);
    }
    lp.initialSolve();
    if (lp.isProvenOptimal()) {
      warm_solution.assign(lp.getColSolution(), lp.getColSolution() + m.cols());
      warm_objective = lp.getObjValue();
    }
  }
  out.stats["exact_warm_start"] = warm_solution.empty() ? 0.0 : 1.0;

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
  const double budget = std::max(kMinMilpSeconds, options.time_limit_s - seconds());
  model.setMaximumSeconds(budget);
  model.initialSolve();
  if (!warm_solution.empty()) {
    // The incumbent and cutoff Cbc starts from (CbcModel::setBestSolution).
    model.setBestSolution(warm_solution.data(), m.cols(), warm_objective, true);
  }
  model.branchAndBound();
  out.stats["exact_milp_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - milp_t0).count();
  out.stats["exact_nodes"] = model.getNodeCount();

  const double* best = model.bestSolution();
  if (best == nullptr) {
    if (model.isProvenInfeasible()) {
      return fail(PlanStatus::kInfeasible, "no collision-free plan with " + std::to_string(K) +
                                               " segments within the horizon (proved by the MILP)");
    }
    return fail(PlanStatus::kFailed, "the " + std::to_string(K) +
                                         "-segment MILP found no plan within the time limit");
  }

  // Polish: fix the chosen faces and solve the LP left over, so that the
  // waypoints satisfy the rows to LP accuracy rather than with Cbc's
  // integrality slack (a binary 1e-6 off times M would be a real overlap).
  std::vector<double> x(best, best + m.cols());
  {
    OsiClpSolverInterface lp(pristine);
    lp.messageHandler()->setLogLevel(0);
    for (int c = 0; c < m.cols(); ++c) {
      if (m.integer[c]) {
        const double r = std::round(x[c]);
        lp.setColBounds(c, r, r);
      }
    }
    lp.initialSolve();
    if (lp.isProvenOptimal()) {
      const double* s = lp.getColSolution();
      x.assign(s, s + m.cols());
    }
  }
  std::vector<VecX> points{p.start};
  for (int i = 1; i < K; ++i) {
    VecX z(d + 1);
    for (int c = 0; c <= d; ++c) z[c] = x[point_col[i] + c];
    points.push_back(z);
  }
  VecX zk(d + 1);
  zk.head(d) = p.goal;
  zk[d] = x[col_T];
  points.push_back(zk);

  Trajectory tr;
  for (const VecX& z : points) {
    Waypoint w{z[d], z.head(d)};
    // Time never runs backwards; clamp LP rounding of a zero-length segment.
    if (!tr.empty()) w.t = std::max(w.t, tr.back().t);
    if (!tr.empty() && w.t - tr.back().t <= 1e-12 && (w.x - tr.back().x).norm() <= 1e-12) continue;
    tr.push_back(w);
  }
  const CheckReport check = checkTrajectory(sc, tr);
  if (!check.valid) {
    return fail(PlanStatus::kFailed, "the MILP's plan fails the exact checker: " +
                                         (check.problems.empty() ? std::string("?") : check.problems.front()));
  }

  out.status = PlanStatus::kSolved;
  out.trajectory = std::move(tr);
  const double arrival = out.arrivalTime();
  // Cbc's bound holds for K-segment plans; the free-space bound holds for
  // those too, so the larger is still valid for them.
  const double exact_bound = std::min(arrival, std::max(model.getBestPossibleObjValue(), lower_bound));
  // Proved: the search completed, not stopped on time (Cbc issue #364: it
  // can claim optimality after a time stop), and Cbc's bound meets the plan.
  const bool proved = model.status() == 0 && model.isProvenOptimal() && !model.isSecondsLimitReached() &&
                      arrival - exact_bound <= kProvedGap * std::max(1.0, arrival);
  out.stats["exact_proved"] = proved ? 1.0 : 0.0;
  out.stats["exact_lower_bound"] = exact_bound;
  out.stats["mip_gap"] = arrival > 0.0 ? (arrival - exact_bound) / arrival : 0.0;
  out.stats["lower_bound"] = lower_bound;
  out.stats["optimality_gap"] = arrival > 0.0 ? (arrival - lower_bound) / arrival : 0.0;
  out.stats["plan_seconds"] = seconds();
  return out;
}

}  // namespace stplan::planner::internal
