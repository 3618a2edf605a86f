// Complete plans offered by the nodes of the cell search: a node whose goal
// cell (goalCell()) holds its relaxed last segment is a plan at its key; one
// whose goal cell holds the goal at a later time is priced by the LP that
// puts (goal, T) in that cell.
#pragma once

#include <optional>
#include <unordered_map>
#include <vector>

#include "search/search_node.h"
#include "search/windowed_lp.h"

namespace stplan::planner::internal {

class GoalCandidates {
 public:
  struct Offer {
    int node = -1;      ///< the node that ends the plan (nodes[id] or its twin)
    double value = 0.0;  ///< the plan's objective
  };

  explicit GoalCandidates(const Problem& p) : p_(p) {}

  /// The plan that nodes[id] (just stored, with goal cell `last`) offers,
  /// if any. Where `last` differs from the node's cell, the offer ends in a
  /// twin of the node with that cell (stored after it, never expanded).
  std::optional<Offer> offer(std::vector<SearchNode>& nodes, int id, Cell last, WindowedLp& lp);

  /// The space-time points of the offered plan of `node`, after the start.
  const std::vector<VecX>& points(int id, const SearchNode& node) const;

 private:
  const Problem& p_;
  std::unordered_map<int, std::vector<VecX>> priced_;  // node -> points of its priced plan
};

}  // namespace stplan::planner::internal
