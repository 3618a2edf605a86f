// A node of the cell search: a whole cell sequence, stored as its last cell
// and a link to the node it was reached from.
#pragma once

#include <vector>

#include "search/cell.h"

namespace stplan::planner::internal {

struct SearchNode {
  int parent = -1;
  Cell cell;
  int depth = 0;                 ///< k: waypoints z_1..z_k
  double key = 0.0;              ///< the sequence LP's value: a lower bound (A* f)
  std::vector<VecX> points;      ///< z_1..z_k and the relaxed (goal, T)
  std::vector<FaceRow> rows;     ///< face rows its LP needed (hints for children)
  bool fully_expanded = false;
  int moved = -1;                ///< the piece whose face the move changed
};

/// z_k: where the node's cell sequence ends (the start for the root).
inline const VecX& lastPoint(const Problem& p, const SearchNode& n) {
  return n.depth == 0 ? p.start : n.points[n.depth - 1];
}

/// The waypoints z_1..z_k of a node (without the relaxed goal point).
inline std::vector<VecX> waypoints(const SearchNode& n) { return {n.points.begin(), n.points.begin() + n.depth}; }

/// The cells C_0..C_k of a stored node, or of a node not stored yet (its
/// parent's cells, then its own).
std::vector<const Cell*> cellsOf(const std::vector<SearchNode>& nodes, const SearchNode& node);

}  // namespace stplan::planner::internal
