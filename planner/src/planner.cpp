#include "stplan/planner/planner.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "search/cell_search.h"
#include "exact_milp.h"
#include "search/lattice_search.h"
#include "lower_bound.h"
#include "search/path_cells.h"
#include "search/reachable_set.h"
#include "search/trajectory_of.h"
#include "search/problem.h"
#include "stplan/planner/checker.h"

namespace stplan::planner {

namespace {

// Extra inflation (m) beyond radius + safety_margin. Zero: the LP's rows are
// met to 1e-10 (the lazy-row tolerance), far inside the checker's band, and
// any slack would make a start or goal that merely touches an obstacle look
// covered.
constexpr double kPlanningSlack = 0.0;

// LPs the first search round may solve before a first plan (about 250
// expansions of a search that does not widen); each later round doubles it.
constexpr long kFirstRoundBudget = 6000;

// The fallbacks run after this many search rounds without a plan (after the
// first: on the 200-obstacle bench fields the lattice's polished plans beat
// the later rounds' in time and gap). The lattice's spacings, as fractions
// of the workspace's largest side: coarse first, then fine enough for the
// narrow gaps of a robot squeezed between obstacles; the finest (bench
// field-50-seed1036 needs it) only after the reachable-set bound, which
// settles the traps that the finer lattice would explore the longest.
constexpr int kRoundsBeforeFallbacks = 1;
constexpr double kLatticeSpacings[] = {1.0 / 100, 1.0 / 400};
constexpr double kFineLatticeSpacings[] = {1.0 / 800};
// Then the reachable-set bound looks for a proof that no motion exists, on
// cells of these fractions of the largest side: fine first (a trapped robot
// keeps the set small, so the fine grid is cheap then, and a disc robot's
// traps are narrow: three fields of stress --radius 0.3 needed 1/1600),
// then coarse (a trap that lasts long), each within this many cell and
// piece updates (up to about 0.3 s). In 3D one grid of 8 million cells.
constexpr double kReachSpacings2d[] = {1.0 / 1600, 1.0 / 400};
constexpr double kReachSpacing3d = 1.0 / 200;
constexpr long kReachWork = 20'000'000;

// The workspace's largest side.
double extent(const internal::Problem& p) {
  double e = 0.0;
  for (int c = 0; c < p.dim; ++c) e = std::max(e, p.ws_max[c] - p.ws_min[c]);
  return e;
}

// A first plan from the space-time lattice, polished by the LP over the cells
// along it (which keeps it valid: the lattice path is a feasible point of that
// LP); kFound with the plan, or kLimit.
internal::SearchResult latticePlan(const internal::Problem& problem, const std::vector<double>& fractions,
                                   const internal::SearchLimits& limits,
                                   const std::function<bool(const std::vector<VecX>&)>& accept, long& states) {
  internal::SearchResult r;
  r.status = internal::SearchStatus::kLimit;
  internal::LatticeLimits ll;
  ll.budget = limits.budget;
  for (double fraction : fractions) {
    internal::LatticePath path = internal::latticePath(problem, fraction * extent(problem), ll);
    states += path.states;
    if (path.points.empty()) continue;
    const internal::PathCells along = internal::cellsAlong(problem, path.points);
    if (!along.cells.empty()) {
      std::vector<const internal::Cell*> cells;
      for (const internal::Cell& c : along.cells) cells.push_back(&c);
      const internal::SequenceLp lp = internal::solveSequenceLp(problem, problem.start, cells, {}, true);
      r.lps_solved += lp.solves;
      if (lp.feasible) {
        std::vector<VecX> points{problem.start};
        points.insert(points.end(), lp.points.begin(), lp.points.end());
        if (accept(points)) {
          r.status = internal::SearchStatus::kFound;
          r.value = lp.value;
          r.cells_in_sequence = static_cast<int>(cells.size());
          return r;
        }
      }
    }
    if (accept(path.points)) {
      r.status = internal::SearchStatus::kFound;
      r.value = kForever;  // not an LP's objective: nothing to improve on
      r.cells_in_sequence = static_cast<int>(path.points.size()) - 1;
      return r;
    }
  }
  return r;
}

struct Counts {
  long nodes = 0, lps = 0, lattice_states = 0;
};

// A lattice plan at `fractions`, improved by the cell search's improving
// phase (pruned by its cost); nothing if the lattice finds none.
std::optional<internal::SearchResult> improvedLatticePlan(
    const internal::Problem& problem, const std::vector<double>& fractions, const internal::SearchLimits& limits,
    const std::function<bool(const std::vector<VecX>&)>& accept, Counts& counts) {
  internal::SearchResult lattice = latticePlan(problem, fractions, limits, accept, counts.lattice_states);
  counts.lps += lattice.lps_solved;
  if (lattice.status != internal::SearchStatus::kFound) return std::nullopt;
  if (lattice.value == kForever) return lattice;
  internal::SearchLimits better = limits;
  better.first_plan_budget = 0;
  internal::SearchStrategy strategy;
  strategy.incumbent = lattice.value;
  internal::SearchResult improved = internal::searchCells(problem, better, strategy, accept);
  counts.nodes += improved.nodes_expanded;
  counts.lps += improved.lps_solved;
  if (improved.status == internal::SearchStatus::kFound && !improved.points.empty()) return improved;
  return lattice;
}

// Where the first search round found no plan: a plan from the lattice; or
// else a proof from the reachable-set bound that none exists; or else a
// plan from the finest lattice. Nothing when none succeeds.
std::optional<internal::SearchResult> fallbacks(const internal::Problem& problem,
                                                const internal::SearchLimits& limits,
                                                const std::function<bool(const std::vector<VecX>&)>& accept,
                                                double vmax, Counts& counts) {
  auto list = [](const auto& a) { return std::vector<double>(std::begin(a), std::end(a)); };
  if (auto plan = improvedLatticePlan(problem, list(kLatticeSpacings), limits, accept, counts)) return plan;
  const std::vector<double> spacings = problem.dim == 2 ? list(kReachSpacings2d) : std::vector<double>{kReachSpacing3d};
  for (double fraction : spacings) {
    const internal::ReachResult reach =
        internal::reachableSetEmpties(problem, fraction * extent(problem), vmax, kReachWork, limits.budget);
    if (!reach.empties) continue;
    internal::SearchResult proof;
    proof.status = internal::SearchStatus::kExhausted;
    proof.reason = "no collision-free motion: by t = " + std::to_string(reach.time) +
                   " s every position the robot can reach lies inside an obstacle";
    return proof;
  }
  return improvedLatticePlan(problem, list(kFineLatticeSpacings), limits, accept, counts);
}

}  // namespace

Scenario applyOverrides(const Scenario& scenario, const PlannerOptions& options) {
  Scenario sc = scenario;
  if (options.vmax) sc.robot.vmax = *options.vmax;
  if (options.speed_norm) sc.robot.speed_norm = *options.speed_norm;
  if (options.objective) sc.objective.type = *options.objective;
  if (options.final_time) sc.objective.final_time = *options.final_time;
  if (sc.objective.type != ObjectiveType::kFixedTime) sc.objective.final_time.reset();
  return sc;
}

Plan plan(const Scenario& scenario, const PlannerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scenario sc = applyOverrides(scenario, options);
  Plan out;
  out.scenario = sc.name;
  out.objective = sc.objective;
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (sc.objective.type == ObjectiveType::kFixedTime && !sc.objective.final_time) {
    out.status = PlanStatus::kFailed;
    out.reason = "objective fixed_time needs a final_time";
    return out;
  }

  std::string why_not;
  const double inflation = sc.robot.radius + sc.robot.safety_margin + kPlanningSlack;
  const internal::Problem problem = internal::buildProblem(sc, inflation, why_not);
  out.stats["horizon"] = problem.horizon;
  out.stats["obstacle_pieces"] = static_cast<double>(problem.pieces.size());
  if (!why_not.empty()) {
    out.status = PlanStatus::kInfeasible;
    out.reason = why_not;
    out.stats["plan_seconds"] = seconds();
    return out;
  }

  if (options.exact_segments > 0) {
    // The MILP's warm start: this planner's plan (the MILP solves min_time only).
    Plan warm;
    if (problem.objective == ObjectiveType::kMinTime) warm = plan(sc, internal::warmStartOptions(options));
    return internal::planExact(sc, problem, options, t0, std::move(out), warm);
  }
  if (sc.objective.type == ObjectiveType::kFixedTime) {
    // No valid plan arrives before the lower bound, so none arrives at an
    // earlier final_time (the checker allows 1e-6 s): a proof, where the
    // search would run to its limit among moving obstacles.
    const double earliest = internal::arrivalLowerBound(sc);
    if (earliest > *sc.objective.final_time + 1e-6) {
      std::ostringstream why;
      why << "objective.final_time = " << *sc.objective.final_time
          << " s is too early: no valid plan reaches the goal before " << earliest
          << " s (at vmax round the obstacles that never move, or once resting at the goal is safe)";
      out.status = PlanStatus::kInfeasible;
      out.reason = why.str();
      out.stats["plan_seconds"] = seconds();
      return out;
    }
  }

  internal::SearchLimits limits;
  limits.budget.deadline = internal::Budget::after(t0, options.time_limit_s);
  limits.budget.should_stop = options.should_stop;
  Trajectory accepted;
  auto accept = [&](const std::vector<VecX>& points) {
    Trajectory t = internal::trajectoryOf(points, sc.dim());
    if (!checkTrajectory(sc, t).valid) return false;
    accepted = std::move(t);
    return true;
  };
  // Rounds with doubling budgets, each searching afresh with another
  // weight, tie order and choice of cell faces (SearchLimits): which finds a
  // first plan fast varies from field to field, and the time to a first
  // plan is heavy-tailed, so restarts cut the tail (as in SAT solvers).
  // Faces that keep the way to the goal open are the better start in most
  // fields; where a block must be dodged they can shut the way out, which
  // faces located at the waypoints keep open. A round ends with a plan,
  // with a proof that none exists (its search ran dry), or at its budget.
  internal::SearchResult r;
  Counts counts;
  for (int round = 0;; ++round) {
    static constexpr struct { double weight; bool newest_first, located_faces; } kRounds[] = {
        {3.0, false, false}, {8.0, true, true}, {1.5, false, false}, {3.0, true, true}};
    internal::SearchStrategy strategy;
    strategy.greedy_weight = kRounds[round % 4].weight;
    strategy.newest_first = kRounds[round % 4].newest_first;
    strategy.located_faces = kRounds[round % 4].located_faces;
    limits.first_plan_budget = kFirstRoundBudget << std::min(round, 40);
    if (options.node_limit > 0) limits.budget.node_limit = std::max(1L, options.node_limit - counts.nodes);
    r = internal::searchCells(problem, limits, strategy, accept);
    counts.nodes += r.nodes_expanded;
    counts.lps += r.lps_solved;
    if (r.status != internal::SearchStatus::kLimit || r.stop != internal::StopReason::kLpBudget) break;
    if (round + 1 == kRoundsBeforeFallbacks) {
      if (std::optional<internal::SearchResult> done = fallbacks(problem, limits, accept, sc.robot.vmax, counts)) {
        r = std::move(*done);
        break;
      }
    }
  }
  out.stats["nodes_expanded"] = static_cast<double>(counts.nodes);
  out.stats["lps_solved"] = static_cast<double>(counts.lps);
  if (counts.lattice_states > 0) out.stats["lattice_states"] = static_cast<double>(counts.lattice_states);
  out.stats["plan_seconds"] = seconds();
  switch (r.status) {
    case internal::SearchStatus::kFound:
      out.status = PlanStatus::kSolved;
      out.trajectory = std::move(accepted);
      out.stats["cells_in_sequence"] = r.cells_in_sequence;
      if (counts.lattice_states == 0) {  // a lattice plan's first plan is not the search's
        out.stats["first_plan_expansions"] = static_cast<double>(r.first_plan_expansions);
        out.stats["first_plan_value"] = r.first_plan_value;
      }
      if (sc.objective.type == ObjectiveType::kMinTime) {
        // Not r.root_bound: its speed rows are the inner polygon and its goal
        // time the corner-cut inflation, so it can exceed a feasible arrival.
        const double lower_bound = internal::arrivalLowerBound(sc);
        out.stats["lower_bound"] = lower_bound;
        const double arrival = out.arrivalTime();
        out.stats["optimality_gap"] = arrival > 0.0 ? (arrival - lower_bound) / arrival : 0.0;
      }
      break;
    case internal::SearchStatus::kExhausted:
      out.status = PlanStatus::kInfeasible;
      out.reason = r.reason;
      break;
    case internal::SearchStatus::kLimit:
      out.status = PlanStatus::kFailed;
      out.reason = internal::describe(r.stop);
      break;
  }
  return out;
}

}  // namespace stplan::planner
