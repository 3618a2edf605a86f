#include "search/cell_search.h"

#include <algorithm>
#include <queue>
#include <unordered_map>

#include "search/cell_faces.h"
#include "search/goal_candidates.h"
#include "search/moves.h"
#include "search/search_node.h"
#include "search/windowed_lp.h"
#include "stplan/planner/assert.h"

namespace stplan::planner::internal {

namespace {

// The improving phase's budget: this many expansions, and at least as many
// again as the first plan took.
constexpr long kImproveExpansionsMin = 30;
constexpr double kImproveExpansionsFactor = 1.0;
constexpr double kCostEpsilon = 1e-9;

// The phases of a search, entered only through CellSearch::enter().
enum class Phase {
  kFirstPlan,   // weighted keys g + w h (SearchStrategy::greedy_weight)
  kImproving,   // plain A* keys, pruned by the plan found, for a budget of expansions
  kExhaustive,  // every simple path of cells: the last resort before "infeasible"
};

struct Entry {
  double prio;  // the order key of the current phase
  double key;   // the LP lower bound (A* f)
  double g;     // cost so far (time or length up to the last waypoint)
  long order;
  int node;
  bool goal;
  // Smallest prio first; goals first among equals, then the most advanced, then first made.
  bool operator<(const Entry& o) const {
    if (prio != o.prio) return prio > o.prio;
    if (goal != o.goal) return !goal;
    if (g != o.g) return g < o.g;
    return order > o.order;
  }
};

class CellSearch {
 public:
  CellSearch(const Problem& p, const SearchLimits& limits, const SearchStrategy& strategy,
             const std::function<bool(const std::vector<VecX>&)>& accept)
      : p_(p), limits_(limits), strategy_(strategy), accept_(accept), lp_(p), moves_(p), goals_(p) {}

  SearchResult run() {
    SearchNode root;
    root.cell.resize(p_.pieces.size());
    // The faces that locate the start: the most violated ones (the paper, section 3).
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      root.cell[j] = static_cast<std::uint16_t>(locatedFace(p_, j, p_.start));
    }
    if (!evaluate(root)) return exhausted("no motion from the start reaches the goal within the horizon");
    result_.root_bound = root.key;
    if (strategy_.incumbent < kForever) {
      result_.value = strategy_.incumbent;
      enter(Phase::kImproving);
    }
    push(std::move(root));

    while (true) {
      if (open_.empty()) {
        if (phase_ == Phase::kImproving) return found();  // nothing left below the plan: optimal over the graph
        if (const StopReason why = limits_.budget.exceeded(result_.nodes_expanded); why != StopReason::kNone) {
          return stopped(why);
        }
        if (lpBudgetSpent()) return stopped(StopReason::kLpBudget);
        if (phase_ == Phase::kExhaustive) break;  // every simple cell path is explored: infeasible
        // Every useful move is explored: widen to the full neighbourhood of
        // the expanded cells, best first; then, before declaring
        // infeasibility, search every simple path of cells.
        if (!widen()) {
          if (lp_.freezes() && lp_.frozenFailures() > 0) restartWithFullLps();
          else enter(Phase::kExhaustive);
        }
        continue;
      }
      const Entry e = open_.top();
      open_.pop();
      if (phase_ == Phase::kImproving && e.key >= result_.value - kCostEpsilon) {
        if (e.prio == e.key) return found();  // plain keys: the rest cannot be better
        continue;
      }
      if (e.goal) {
        if (tryPlan(e.node, e.key)) {
          if (phase_ == Phase::kExhaustive) return found();
          if (phase_ == Phase::kFirstPlan) enter(Phase::kImproving);
        }
        continue;
      }
      if (phase_ != Phase::kExhaustive && closed(nodes_[e.node])) continue;
      if (const StopReason why = limits_.budget.exceeded(result_.nodes_expanded); why != StopReason::kNone) {
        return phase_ == Phase::kImproving ? found() : stopped(why);
      }
      if (phase_ == Phase::kImproving && result_.nodes_expanded >= improve_budget_) return found();
      if (lpBudgetSpent()) return stopped(StopReason::kLpBudget);
      ++result_.nodes_expanded;
      expanded_.push_back(e.node);
      expand(e.node, /*all=*/false);
      if (phase_ == Phase::kExhaustive) expand(e.node, /*all=*/true);
    }
    return exhausted("the cell graph within the horizon is exhausted: no collision-free motion");
  }

 private:
  // The one place where a phase begins.
  void enter(Phase phase) {
    STPLAN_ASSERT(phase_ == Phase::kFirstPlan && phase != Phase::kFirstPlan);  // phases only move on
    phase_ = phase;
    if (phase == Phase::kImproving) {
      result_.first_plan_expansions = result_.nodes_expanded;
      result_.first_plan_value = result_.value;
      improve_budget_ = result_.nodes_expanded +
                        std::max(kImproveExpansionsMin,
                                 static_cast<long>(kImproveExpansionsFactor * result_.nodes_expanded));
      rekey();
    } else if (phase == Phase::kExhaustive) {
      // Merging paths by cell (closed(), known()) can lose a plan: the same
      // cell entered elsewhere or at another time may lead on where the kept
      // entry cannot. A plan never needs a cell twice (the part between two
      // visits can be replaced by one straight segment inside the convex
      // cell, which the speed limit allows by the triangle inequality), so
      // searching every simple path of cells is complete.
      lp_.unfreeze();
      open_ = {};
      SearchNode root = nodes_[0];
      root.parent = -1;
      nodes_.push_back(root);
      const int id = static_cast<int>(nodes_.size()) - 1;
      open_.push({nodes_[id].key, nodes_[id].key, 0.0, nextOrder(), id, false});
    }
  }

  // The search again from the start cell, with every LP over the whole
  // sequence (no frozen waypoints): what the frozen LPs cut off is back.
  void restartWithFullLps() {
    lp_.unfreeze();
    open_ = {};
    closed_.clear();
    best_key_.clear();
    expanded_.clear();
    SearchNode root = nodes_[0];
    push(std::move(root));
  }

  SearchResult finish(SearchStatus status) {
    result_.status = status;
    result_.lps_solved = lp_.solves() + moves_.lps();
    return result_;
  }
  SearchResult found() { return finish(SearchStatus::kFound); }
  SearchResult stopped(StopReason why) {
    result_.stop = why;
    return finish(SearchStatus::kLimit);
  }
  SearchResult exhausted(const char* why) {
    result_.reason = why;
    return finish(SearchStatus::kExhausted);
  }

  bool lpBudgetSpent() const {
    // A slid child (pushSlid()) costs no LP but a normalisation, about as much.
    return phase_ != Phase::kImproving && limits_.first_plan_budget > 0 &&
           lp_.solves() + moves_.lps() + slid_ >= limits_.first_plan_budget;
  }

  double priority(double key, double g) const {
    return phase_ == Phase::kImproving ? key : g + strategy_.greedy_weight * (key - g);
  }

  void rekey() {
    std::vector<Entry> all;
    while (!open_.empty()) {
      all.push_back(open_.top());
      open_.pop();
    }
    for (Entry& e : all) {
      e.prio = priority(e.key, e.g);
      if (e.key < result_.value - kCostEpsilon) open_.push(e);
    }
  }

  // Insertion order for ties: oldest first, or newest first.
  long nextOrder() { return strategy_.newest_first ? -order_++ : order_++; }

  // Cost so far at the node's last waypoint: its time, or the path length
  // up to it (the key minus the straight rest to the goal).
  double costSoFar(const SearchNode& node) const {
    const VecX& zk = lastPoint(p_, node);
    if (p_.objective == ObjectiveType::kMinTime) return zk[p_.dim];
    double rest = 0.0;
    for (const VecX& dir : p_.length_dirs) rest = std::max(rest, dir.dot(p_.goal - zk.head(p_.dim)));
    return std::max(0.0, node.key - rest);
  }

  // Was the node's cell expanded already at a key no higher? Else it is now.
  bool closed(const SearchNode& node) {
    const std::string key = cellKey(node.cell);
    const auto done = closed_.find(key);
    if (done != closed_.end() && done->second <= node.key + kCostEpsilon) return true;
    closed_[key] = node.key;
    return false;
  }

  // Is the cell known at a key no higher than `key`?
  bool known(const Cell& cell, double key) const {
    const auto seen = best_key_.find(cellKey(cell));
    return seen != best_key_.end() && seen->second <= key + kCostEpsilon;
  }

  FaceRule faceRule() const { return {strategy_.located_faces, phase_ == Phase::kExhaustive}; }

  // Solves the node's LP; false when the cell sequence admits no motion
  // (or, for a frozen LP, none from the kept waypoints).
  bool evaluate(SearchNode& node) {
    const SequenceLp lp = lp_.solve(cellsOf(nodes_, node),
                                    node.parent < 0 ? std::vector<VecX>{} : waypoints(nodes_[node.parent]),
                                    node.rows, false);
    if (!lp.feasible) return false;
    node.key = lp.value;
    node.points = lp.points;
    node.rows = lp.rows;
    normalize(node);
    return true;
  }

  // Re-chooses, for free, the face of every piece from where the node ends
  // (normalFace()), so that the cell depends on its last waypoint z_k and
  // relaxed goal point (goal, T), not on the path that led there. Without
  // this the faces are whatever earlier moves left, and the search
  // enumerates their combinations at one space-time point (thousands of
  // expansions at one point in some random fields). The cell still holds
  // z_k, so the sequence stays valid. (The paper's cells keep the located
  // faces.)
  void normalize(SearchNode& node) const {
    const VecX& zk = lastPoint(p_, node);
    const VecX& g = node.points.back();
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      const int face = normalFace(p_, node.cell, node.moved, j, zk, g, faceRule());
      if (face == node.cell[j]) continue;
      node.cell[j] = static_cast<std::uint16_t>(face);
      if (node.depth > 0) node.rows.push_back({node.depth, j, static_cast<std::uint16_t>(face)});
    }
  }

  // The cell of a child whose new face keeps its parent's last waypoint z_k
  // off too, at the parent's optimum with z_(k+1) = z_k (a zero-length
  // segment). That point is feasible for the child's LP (z_k is in both
  // cells) and optimal, since every solution of the child's LP less
  // z_(k+1) solves the parent's (the speed limit is a norm: the triangle
  // inequality; frozen waypoints are the parent's), so the child's value
  // is the parent's. normalize() would re-choose the faces from the same
  // z_k and (goal, T) as the parent's: only the child's moved piece and the
  // parent's can differ from the parent's cell.
  Cell extendedCell(const SearchNode& child, const SearchNode& parent) const {
    const VecX& zk = lastPoint(p_, parent);
    const VecX& g = parent.points.back();
    Cell cell = child.cell;
    for (int j : {child.moved, parent.moved}) {
      if (j >= 0) cell[j] = static_cast<std::uint16_t>(normalFace(p_, child.cell, child.moved, j, zk, g, faceRule()));
    }
    return cell;
  }

  // While the search looks for a first plan, a move at a transition point
  // also gets the child at the farthest point z' of the parent's relaxed
  // last segment z_k -> (goal, T) inside both cells: the path through z'
  // costs what the parent's does, so z' is optimal for the child's LP like
  // z_k (extendedCell()), and its progress along the segment guides the
  // weighted keys. No LP. (In the improving phase such children, all at
  // their parents' keys, would spend its expansion budget.)
  void pushSlid(SearchNode child, int parent) {
    const SearchNode& par = nodes_[parent];
    const VecX& zk = lastPoint(p_, par);
    const VecX& g = par.points.back();
    double s = 1.0;
    auto clip = [&](int j, int face) {
      const double v0 = std::max(0.0, faceValue(p_, j, face, zk)), v1 = faceValue(p_, j, face, g);
      if (v1 < 0.0) s = std::min(s, v0 / (v0 - v1));
    };
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) clip(j, par.cell[j]);
    clip(child.moved, child.cell[child.moved]);  // the one face the cells do not share
    child.key = par.key;
    child.points = par.points;
    child.points.insert(child.points.begin() + par.depth, VecX(zk + s * (g - zk)));
    normalize(child);
    ++slid_;
    if (!known(child.cell, child.key)) push(std::move(child));
  }

  void push(SearchNode node) {
    const int id = static_cast<int>(nodes_.size());
    const double key = node.key;
    const double g = costSoFar(node);
    best_key_[cellKey(node.cell)] = key;
    Cell last = goalCell(p_, node.cell, lastPoint(p_, node), node.points.back());
    nodes_.push_back(std::move(node));
    open_.push({priority(key, g), key, g, nextOrder(), id, false});
    if (const auto offer = goals_.offer(nodes_, id, std::move(last), lp_)) {
      open_.push({offer->value, offer->value, offer->value, nextOrder(), offer->node, true});
    }
  }

  // A complete candidate: keep it when the judge accepts it and it beats the
  // plan found so far.
  bool tryPlan(int id, double value) {
    if (phase_ == Phase::kImproving && value >= result_.value - kCostEpsilon) return false;
    const SearchNode& n = nodes_[id];
    std::vector<VecX> points{p_.start};
    const std::vector<VecX>& tail = goals_.points(id, n);
    points.insert(points.end(), tail.begin(), tail.end());
    // Frozen waypoints: one LP over the whole sequence may move them all.
    bool accepted = false;
    if (lp_.freezes() && n.depth > WindowedLp::kWindow) {
      const SequenceLp whole = lp_.solveWhole(cellsOf(nodes_, n), n.rows, true);
      if (whole.feasible && whole.value < value - kCostEpsilon) {
        std::vector<VecX> better{p_.start};
        better.insert(better.end(), whole.points.begin(), whole.points.end());
        if (accept_(better)) {
          points = std::move(better);
          value = whole.value;
          accepted = true;
        }
      }
    }
    if (!accepted && !accept_(points)) return false;
    result_.points = std::move(points);
    result_.value = value;
    result_.cells_in_sequence = n.depth + 1;
    return true;
  }

  // Children: change the face of one piece (Moves).
  void expand(int id, bool all) {
    const Cell last = goalCell(p_, nodes_[id].cell, lastPoint(p_, nodes_[id]), nodes_[id].points.back());
    for (const Move& m : moves_.from(nodes_[id], last, all)) {
      SearchNode child;
      child.parent = id;
      child.cell = nodes_[id].cell;
      child.cell[m.piece] = m.to;
      child.depth = nodes_[id].depth + 1;
      child.moved = m.piece;
      child.rows = nodes_[id].rows;
      child.rows.push_back({child.depth, m.piece, m.from});
      child.rows.push_back({child.depth, m.piece, m.to});
      // At a transition point the parent's optimum stays optimal (see
      // extendedCell()): where the cell it gives is known at no higher
      // key, the child adds nothing, and its LP is saved. (The LP may pick
      // another optimal vertex, and so another cell: that child is left
      // to the exhaustive pass, which evaluates every move.)
      if (m.at_transition && phase_ != Phase::kExhaustive) {
        if (phase_ == Phase::kFirstPlan) pushSlid(child, id);
        if (known(extendedCell(child, nodes_[id]), nodes_[id].key)) continue;
      }
      if (!evaluate(child)) continue;
      if (phase_ == Phase::kExhaustive) {
        if (onPath(id, child.cell)) continue;  // a shortest plan never repeats a cell
      } else if (known(child.cell, child.key)) {  // after evaluate(): it may re-choose faces
        continue;
      }
      if (phase_ == Phase::kImproving && child.key >= result_.value - kCostEpsilon) continue;
      push(std::move(child));
    }
    nodes_[id].fully_expanded = all;
  }

  bool onPath(int id, const Cell& cell) const {
    for (int at = id; at >= 0; at = nodes_[at].parent) {
      if (nodes_[at].cell == cell) return true;
    }
    return false;
  }

  // Expands the best expanded node that still has unexplored neighbours
  // with all of them; false when there is none.
  bool widen() {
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
  const SearchStrategy& strategy_;
  const std::function<bool(const std::vector<VecX>&)>& accept_;
  WindowedLp lp_;
  Moves moves_;
  GoalCandidates goals_;
  Phase phase_ = Phase::kFirstPlan;
  long improve_budget_ = 0;  // expansions at which the improving phase ends
  std::vector<SearchNode> nodes_;
  std::priority_queue<Entry> open_;
  std::unordered_map<std::string, double> closed_;    // cell -> key when expanded
  std::unordered_map<std::string, double> best_key_;  // cell -> least key pushed
  std::vector<int> expanded_;
  long order_ = 0;
  long slid_ = 0;  // slid children made (pushSlid())
  SearchResult result_;
};

}  // namespace

SearchResult searchCells(const Problem& problem, const SearchLimits& limits, const SearchStrategy& strategy,
                         const std::function<bool(const std::vector<VecX>&)>& accept) {
  return CellSearch(problem, limits, strategy, accept).run();
}

}  // namespace stplan::planner::internal
