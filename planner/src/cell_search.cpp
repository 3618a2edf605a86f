#include "cell_search.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

namespace stplan::planner::internal {

namespace {

struct Node {
  int parent = -1;
  Cell cell;
  int depth = 0;                 // k: waypoints z_1..z_k
  double key = 0.0;              // LP lower bound (A* f)
  std::vector<VecX> points;      // z_1..z_k and the relaxed (goal, T)
  std::vector<FaceRow> rows;     // face rows its LP needed (hints for children)
  bool fully_expanded = false;
};

struct Entry {
  double key;
  int depth;
  long order;
  int node;
  bool goal;
  // Smallest key first; deeper first among equals; then first made.
  bool operator<(const Entry& o) const {
    if (key != o.key) return key > o.key;
    if (depth != o.depth) return depth < o.depth;
    return order > o.order;
  }
};

std::string cellKey(const Cell& c) {
  return std::string(reinterpret_cast<const char*>(c.data()), c.size() * sizeof(c[0]));
}

class Search {
 public:
  Search(const Problem& p, const SearchLimits& limits,
         const std::function<bool(const std::vector<VecX>&)>& accept)
      : p_(p), limits_(limits), accept_(accept) {}

  SearchResult run() {
    const int n = static_cast<int>(p_.pieces.size());
    Node root;
    root.cell.resize(n);
    for (int j = 0; j < n; ++j) {
      // The face that locates the start: the most violated one (algorithm.md 2).
      const auto& faces = p_.pieces[j].faces;
      int best = 0;
      for (int f = 1; f < static_cast<int>(faces.size()); ++f) {
        if (faces[f].eval(p_.start) > faces[best].eval(p_.start)) best = f;
      }
      root.cell[j] = static_cast<std::uint16_t>(best);
    }
    if (!evaluate(root)) {
      result_.status = SearchStatus::kExhausted;
      result_.reason = "no motion from the start reaches the goal within the horizon";
      return result_;
    }
    result_.root_bound = root.key;
    push(std::move(root));

    while (true) {
      if (open_.empty()) {
        // Every useful move is explored: widen to the full neighbourhood of
        // the expanded cells, best first, before declaring infeasibility.
        if (const char* why = limitReached()) {
          result_.status = SearchStatus::kLimit;
          result_.reason = why;
          return result_;
        }
        if (!widen()) break;
        continue;
      }
      const Entry e = open_.top();
      open_.pop();
      if (e.goal) {
        if (finish(e.node, e.key)) return result_;
        continue;
      }
      const std::string key = cellKey(nodes_[e.node].cell);
      if (closed_.count(key)) continue;
      closed_.insert(key);
      if (const char* why = limitReached()) {
        result_.status = SearchStatus::kLimit;
        result_.reason = why;
        return result_;
      }
      ++result_.nodes_expanded;
      expanded_.push_back(e.node);
      expand(e.node, /*all=*/false);
    }
    result_.status = SearchStatus::kExhausted;
    result_.reason = "the cell graph within the horizon is exhausted: no collision-free motion";
    return result_;
  }

 private:
  const char* limitReached() const {
    if (limits_.node_limit > 0 && result_.nodes_expanded >= limits_.node_limit) return "node limit reached";
    if (std::chrono::steady_clock::now() > limits_.deadline) return "time limit reached";
    if (limits_.should_stop && limits_.should_stop()) return "interrupted";
    return nullptr;
  }

  std::vector<const Cell*> sequence(const Node& node) const {
    std::vector<const Cell*> cells(node.depth + 1);
    cells[node.depth] = &node.cell;
    int at = node.parent;
    for (int i = node.depth - 1; i >= 0; --i) {
      cells[i] = &nodes_[at].cell;
      at = nodes_[at].parent;
    }
    return cells;
  }

  // Solves the node's LP; false when the cell sequence admits no motion.
  bool evaluate(Node& node) {
    const SequenceLp lp = solveSequenceLp(p_, sequenceFor(node), node.rows, false);
    result_.lps_solved += lp.solves;
    if (!lp.feasible) return false;
    node.key = lp.value;
    node.points = lp.points;
    node.rows = lp.rows;
    return true;
  }

  // The node is not stored yet, so its sequence is its parent's plus itself.
  std::vector<const Cell*> sequenceFor(const Node& node) const {
    if (node.parent < 0) return {&node.cell};
    std::vector<const Cell*> cells = sequence(nodes_[node.parent]);
    cells.push_back(&node.cell);
    return cells;
  }

  void push(Node node) {
    const int id = static_cast<int>(nodes_.size());
    const double key = node.key;
    const int depth = node.depth;
    const bool at_goal = relaxedGoalInCell(node);
    best_key_[cellKey(node.cell)] = key;
    nodes_.push_back(std::move(node));
    open_.push({key, depth, order_++, id, false});
    if (at_goal) {
      // The relaxed last segment already stays in the cell: a complete plan.
      open_.push({key, depth, order_++, id, true});
    } else if (goalRayMeetsCell(nodes_[id])) {
      // The goal is in this cell at some later time (waiting): price it.
      Node& n = nodes_[id];
      std::vector<FaceRow> hints = n.rows;
      const VecX& g = n.points.back();
      for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
        if (faceValue(p_, j, n.cell[j], g) < -kRowTolerance) hints.push_back({n.depth + 1, j, n.cell[j]});
      }
      const SequenceLp lp = solveSequenceLp(p_, sequence(n), hints, true);
      result_.lps_solved += lp.solves;
      if (lp.feasible) {
        goal_points_[id] = lp.points;
        open_.push({lp.value, depth, order_++, id, true});
      }
    }
  }

  bool relaxedGoalInCell(const Node& node) const {
    const VecX& g = node.points.back();
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      if (faceValue(p_, j, node.cell[j], g) < -kRowTolerance) return false;
    }
    return true;
  }

  // Is (goal, T) in the cell for some T in the arrival window? Each face is
  // linear in T along the goal ray.
  bool goalRayMeetsCell(const Node& node) const {
    const int d = p_.dim;
    double lo = std::max(p_.t_start, p_.t_goal_min), hi = p_.horizon;
    if (p_.objective == ObjectiveType::kFixedTime) lo = hi = p_.final_time;
    for (int j = 0; j < static_cast<int>(p_.pieces.size()) && lo <= hi; ++j) {
      const SpaceTimeFace& f = p_.pieces[j].faces[node.cell[j]];
      const double c = f.a.head(d).dot(p_.goal) + f.b;  // c + a_t T >= 0
      const double at = f.a[d];
      if (at == 0.0) {
        if (c < -kRowTolerance) return false;
      } else if (at > 0.0) {
        lo = std::max(lo, -c / at);
      } else {
        hi = std::min(hi, -c / at);
      }
    }
    return lo <= hi;
  }

  bool finish(int id, double value) {
    const Node& n = nodes_[id];
    std::vector<VecX> points{p_.start};
    const auto it = goal_points_.find(id);
    const std::vector<VecX>& tail = it != goal_points_.end() ? it->second : n.points;
    points.insert(points.end(), tail.begin(), tail.end());
    if (!accept_(points)) return false;
    result_.status = SearchStatus::kFound;
    result_.points = std::move(points);
    result_.value = value;
    result_.cells_in_sequence = n.depth + 1;
    return true;
  }

  // Children: change the face of one piece. With all == false only pieces
  // whose current face the relaxed goal point violates (the ones in the way).
  void expand(int id, bool all) {
    const int n = static_cast<int>(p_.pieces.size());
    for (int j = 0; j < n; ++j) {
      const Node& parent = nodes_[id];
      const std::uint16_t current = parent.cell[j];
      const bool blocking = faceValue(p_, j, current, parent.points.back()) < -kRowTolerance;
      if (blocking == all) continue;  // widening visits only what was skipped
      const int faces = static_cast<int>(p_.pieces[j].faces.size());
      for (int f = 0; f < faces; ++f) {
        if (f == current) continue;
        Node child;
        child.parent = id;
        child.cell = nodes_[id].cell;
        child.cell[j] = static_cast<std::uint16_t>(f);
        const std::string key = cellKey(child.cell);
        if (closed_.count(key)) continue;
        child.depth = nodes_[id].depth + 1;
        child.rows = nodes_[id].rows;
        child.rows.push_back({child.depth, j, current});
        child.rows.push_back({child.depth, j, static_cast<std::uint16_t>(f)});
        if (!evaluate(child)) continue;
        const auto seen = best_key_.find(key);
        if (seen != best_key_.end() && seen->second <= child.key) continue;
        push(std::move(child));
      }
    }
    nodes_[id].fully_expanded = all;
  }

  bool widen() {
    // The best expanded node that still has unexplored neighbours.
    int best = -1;
    for (int id : expanded_) {
      if (nodes_[id].fully_expanded) continue;
      if (best < 0 || nodes_[id].key < nodes_[best].key) best = id;
    }
    if (best < 0) return false;
    expand(best, /*all=*/true);
    nodes_[best].fully_expanded = true;
    return true;
  }

  const Problem& p_;
  const SearchLimits& limits_;
  const std::function<bool(const std::vector<VecX>&)>& accept_;
  std::vector<Node> nodes_;
  std::priority_queue<Entry> open_;
  std::unordered_set<std::string> closed_;
  std::unordered_map<std::string, double> best_key_;
  std::unordered_map<int, std::vector<VecX>> goal_points_;
  std::vector<int> expanded_;
  long order_ = 0;
  SearchResult result_;
};

}  // namespace

SearchResult searchCells(const Problem& problem, const SearchLimits& limits,
                         const std::function<bool(const std::vector<VecX>&)>& accept) {
  return Search(problem, limits, accept).run();
}

}  // namespace stplan::planner::internal
