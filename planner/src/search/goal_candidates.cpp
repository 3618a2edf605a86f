#include "search/goal_candidates.h"

#include "search/cell_faces.h"

namespace stplan::planner::internal {

std::optional<GoalCandidates::Offer> GoalCandidates::offer(std::vector<SearchNode>& nodes, int id, Cell last,
                                                          WindowedLp& lp) {
  auto candidate = [&] {
    if (last == nodes[id].cell) return id;
    SearchNode twin = nodes[id];
    for (int j = 0; j < static_cast<int>(last.size()); ++j) {
      if (last[j] != twin.cell[j] && twin.depth > 0) twin.rows.push_back({twin.depth, j, last[j]});
    }
    twin.cell = std::move(last);
    twin.fully_expanded = true;
    nodes.push_back(std::move(twin));
    return static_cast<int>(nodes.size()) - 1;
  };
  if (cellHolds(p_, last, nodes[id].points.back())) {
    // The relaxed last segment already stays in the cell: a complete plan.
    const double key = nodes[id].key;
    return Offer{candidate(), key};
  }
  if (!goalRayMeets(p_, last)) return std::nullopt;
  // The goal is in this cell at some later time (waiting): price it.
  const int at = candidate();
  const SearchNode& n = nodes[at];
  std::vector<FaceRow> hints = n.rows;
  const VecX& gp = n.points.back();
  for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
    if (faceValue(p_, j, n.cell[j], gp) < -kRowTolerance) hints.push_back({n.depth + 1, j, n.cell[j]});
  }
  const SequenceLp plan = lp.solve(cellsOf(nodes, n), waypoints(n), hints, true);
  if (!plan.feasible) return std::nullopt;
  priced_[at] = plan.points;
  return Offer{at, plan.value};
}

const std::vector<VecX>& GoalCandidates::points(int id, const SearchNode& node) const {
  const auto it = priced_.find(id);
  return it != priced_.end() ? it->second : node.points;
}

}  // namespace stplan::planner::internal
