// A* over S-cells with the one-face-difference neighbourhood (Shih, Lee &
// Gruver 1990, section 3), keyed by the exact LP over the whole cell
// sequence so that no greedy waypoint choice ever loses a solution.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "search/budget.h"
#include "search/problem.h"
#include "search/sequence_lp.h"

namespace stplan::planner::internal {

/// When a search must stop.
struct SearchLimits {
  Budget budget;
  /// LPs allowed before a first plan (0: no limit); then StopReason::kLpBudget.
  /// LPs rather than expansions: an expansion that widens to every face of
  /// every piece costs a hundred times the usual. A child made without an
  /// LP at a transition point counts as one.
  long first_plan_budget = 0;
};

/// How a search looks for its first plan.
struct SearchStrategy {
  /// The first phase's keys g + w h; and among equal keys, newest first.
  double greedy_weight = 3.0;
  bool newest_first = false;
  /// Cells from where a node ends: each piece by the face its last waypoint
  /// is farthest outside of (true), or by the face that keeps the relaxed
  /// segment to the goal farthest off it where one does (false).
  bool located_faces = false;
  /// The objective of a plan found otherwise (the lattice fallback): the
  /// search then only improves on it, with plain A* keys for the improving
  /// phase's budget, and returns kFound without points if it finds nothing
  /// better.
  double incumbent = kForever;
};

enum class SearchStatus { kFound, kExhausted, kLimit };

struct SearchResult {
  SearchStatus status = SearchStatus::kExhausted;
  StopReason stop = StopReason::kNone;  ///< for kLimit: which limit
  std::string reason;                   ///< for kExhausted: why no plan exists
  std::vector<VecX> points;     ///< space-time points z_0 (start), ..., (goal, T)
  double value = 0.0;           ///< the LP objective of the plan
  double root_bound = 0.0;      ///< the start cell's key: a lower bound on the objective
  long nodes_expanded = 0;
  long first_plan_expansions = 0;  ///< expansions until the first plan
  double first_plan_value = 0.0;   ///< its objective, before improving
  long lps_solved = 0;
  int cells_in_sequence = 0;
};

/// Searches for a cell sequence from the start to the goal. `accept`
/// judges a complete candidate (the exact checker); a rejected candidate
/// is dropped and the search goes on.
SearchResult searchCells(const Problem& problem, const SearchLimits& limits, const SearchStrategy& strategy,
                         const std::function<bool(const std::vector<VecX>&)>& accept);

}  // namespace stplan::planner::internal
