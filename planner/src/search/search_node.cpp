#include "search/search_node.h"

#include "stplan/planner/assert.h"

namespace stplan::planner::internal {

std::vector<const Cell*> cellsOf(const std::vector<SearchNode>& nodes, const SearchNode& node) {
  std::vector<const Cell*> cells(node.depth + 1);
  cells[node.depth] = &node.cell;
  int at = node.parent;
  for (int i = node.depth - 1; i >= 0; --i) {
    STPLAN_ASSERT(at >= 0 && nodes[at].depth == i);
    cells[i] = &nodes[at].cell;
    at = nodes[at].parent;
  }
  return cells;
}

}  // namespace stplan::planner::internal
