#include "search/cell_search.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <string_view>
#include <unordered_map>

#include "geometry/segment_clip.h"
#include "search/transition.h"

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
  int moved = -1;                // the piece whose face the move changed
};

// Phase 1 looks for a first plan quickly with weighted keys g + w h
// (SearchLimits::greedy_weight); phase 2 improves on it with plain A* keys
// (g + h, the LP lower bound) until the lower bound meets the plan's cost or
// its budget is spent.
constexpr long kImproveExpansionsMin = 30;
constexpr double kImproveExpansionsFactor = 1.0;
constexpr double kCostEpsilon = 1e-9;
constexpr double kTouchTolerance = 1e-7;  // m: a waypoint this close to a face touches it
// Waypoints each LP optimises; earlier ones stay where the parent put them.
constexpr int kWindow = 8;

struct Entry {
  double prio;      // the order key of the current phase
  double key;       // the LP lower bound (A* f)
  double g;         // cost so far (time or length up to the last waypoint)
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
    // The faces that locate the start: the most violated ones (algorithm.md 2).
    for (int j = 0; j < n; ++j) root.cell[j] = static_cast<std::uint16_t>(locatedFace(j, p_.start));
    if (!evaluate(root)) {
      result_.status = SearchStatus::kExhausted;
      result_.reason = "no motion from the start reaches the goal within the horizon";
      return result_;
    }
    result_.root_bound = root.key;
    long improve_budget = 0;
    if (limits_.incumbent < kForever) {
      have_plan_ = improving_ = true;
      result_.value = limits_.incumbent;
      improve_budget = kImproveExpansionsMin;
    }
    push(std::move(root));

    while (true) {
      if (open_.empty()) {
        if (have_plan_) return found();  // nothing left below the plan: optimal over the graph
        if (const char* why = limitReached()) return stopped(why);
        if (budgetSpent()) return stopped(kBudgetSpent);
        if (exhaustive_) break;  // every simple cell path is explored: infeasible
        // Every useful move is explored: widen to the full neighbourhood of
        // the expanded cells, best first; then, before declaring
        // infeasibility, search every simple path of cells.
        if (!widen()) {
          if (!full_lps_ && frozen_failures_ > 0) restartFull();
          else startExhaustive();
        }
        continue;
      }
      const Entry e = open_.top();
      open_.pop();
      if (have_plan_ && e.key >= result_.value - kCostEpsilon) {
        if (!improving_ || e.prio == e.key) return found();  // plain keys: the rest cannot be better
        continue;
      }
      if (e.goal) {
        if (tryPlan(e.node, e.key) && exhaustive_) return found();
        if (have_plan_ && !improving_) {
          // First plan: switch to plain A* keys to improve on it.
          improving_ = true;
          result_.first_plan_expansions = result_.nodes_expanded;
          result_.first_plan_value = result_.value;
          improve_budget = result_.nodes_expanded +
                           std::max(kImproveExpansionsMin,
                                    static_cast<long>(kImproveExpansionsFactor * result_.nodes_expanded));
          rekey();
        }
        continue;
      }
      const Node& node = nodes_[e.node];
      if (!exhaustive_) {
        const std::string key = cellKey(node.cell);
        const auto done = closed_.find(key);
        if (done != closed_.end() && done->second <= node.key + kCostEpsilon) continue;
        closed_[key] = node.key;
      }
      if (const char* why = limitReached()) return have_plan_ ? found() : stopped(why);
      if (improving_ && result_.nodes_expanded >= improve_budget) return found();
      if (budgetSpent()) return stopped(kBudgetSpent);
      ++result_.nodes_expanded;
      expanded_.push_back(e.node);
      if (exhaustive_) {
        expand(e.node, false);
        expand(e.node, true);
      } else {
        expand(e.node, /*all=*/false);
      }
    }
    result_.status = SearchStatus::kExhausted;
    result_.reason = "the cell graph within the horizon is exhausted: no collision-free motion";
    return result_;
  }

 private:
  SearchResult found() {
    result_.status = SearchStatus::kFound;
    return result_;
  }

  SearchResult stopped(const char* why) {
    result_.status = SearchStatus::kLimit;
    result_.reason = why;
    return result_;
  }

  bool budgetSpent() const {
    // A slid child (pushSlid()) costs no LP but a normalisation, about as much.
    return !have_plan_ && limits_.first_plan_budget > 0 && result_.lps_solved + slid_ >= limits_.first_plan_budget;
  }

  double priority(double key, double g) const {
    return improving_ ? key : g + limits_.greedy_weight * (key - g);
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

  // Cost so far at the node's last waypoint: its time, or the path length
  // up to it (the key minus the straight rest to the goal).
  double costSoFar(const Node& node) const {
    if (p_.objective == ObjectiveType::kMinTime) {
      return lastPoint(node)[p_.dim];
    }
    const VecX& zk = lastPoint(node);
    double rest = 0.0;
    for (const VecX& dir : p_.length_dirs) rest = std::max(rest, dir.dot(p_.goal - zk.head(p_.dim)));
    return std::max(0.0, node.key - rest);
  }

  // z_k: where the node's cell sequence ends (the start for the root).
  const VecX& lastPoint(const Node& n) const { return n.depth == 0 ? p_.start : n.points[n.depth - 1]; }

  // Insertion order for ties: oldest first, or newest first.
  long nextOrder() { return limits_.newest_first ? -order_++ : order_++; }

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

  // The LP of a cell sequence. Beyond kWindow waypoints the earlier ones stay
  // where `prefix` (the parent's solution) put them, so the LP keeps a
  // bounded size however long the sequence grows. A frozen LP is a
  // restriction of the full one: its plans are valid and its value bounds
  // the full one from above, but its infeasibility proves nothing, so a
  // search that ends without a plan is repeated with full LPs
  // (restartFull()); frozen_failures_ counts when that is needed.
  SequenceLp solve(const std::vector<const Cell*>& cells, const std::vector<VecX>& prefix,
                   const std::vector<FaceRow>& hints, bool goal_in_last) {
    const int k = static_cast<int>(cells.size()) - 1;
    const int frozen = exhaustive_ || full_lps_ ? 0 : std::clamp(k - kWindow, 0, static_cast<int>(prefix.size()));
    if (frozen == 0) {
      SequenceLp lp = solveSequenceLp(p_, p_.start, cells, hints, goal_in_last);
      result_.lps_solved += lp.solves;
      return lp;
    }
    const std::vector<const Cell*> window(cells.begin() + frozen, cells.end());
    std::vector<FaceRow> kept, shifted;
    for (const FaceRow& r : hints) {
      if (r.point > frozen) shifted.push_back({r.point - frozen, r.piece, r.face});
      else kept.push_back(r);
    }
    SequenceLp lp = solveSequenceLp(p_, prefix[frozen - 1], window, shifted, goal_in_last);
    result_.lps_solved += lp.solves;
    if (!lp.feasible) {
      ++frozen_failures_;
      return lp;
    }
    for (FaceRow& r : lp.rows) r.point += frozen;
    kept.insert(kept.end(), lp.rows.begin(), lp.rows.end());
    lp.rows = std::move(kept);
    lp.points.insert(lp.points.begin(), prefix.begin(), prefix.begin() + frozen);
    if (p_.objective != ObjectiveType::kMinTime) lp.value += pathLength(lp.points, frozen);
    return lp;
  }

  // Length of start, z_1, ..., z_n in the LP's polygonal norm.
  double pathLength(const std::vector<VecX>& points, int n) const {
    double length = 0.0;
    const VecX* a = &p_.start;
    for (int i = 0; i < n; ++i) {
      double seg = 0.0;
      for (const VecX& dir : p_.length_dirs) seg = std::max(seg, dir.dot(points[i].head(p_.dim) - a->head(p_.dim)));
      length += seg;
      a = &points[i];
    }
    return length;
  }

  // The waypoints z_1..z_k of a node (without the relaxed goal point).
  std::vector<VecX> waypoints(const Node& node) const {
    return {node.points.begin(), node.points.begin() + node.depth};
  }

  // Solves the node's LP; false when the cell sequence admits no motion
  // (or, for a frozen LP, none from the kept waypoints).
  bool evaluate(Node& node) {
    const SequenceLp lp =
        solve(sequenceFor(node), node.parent < 0 ? std::vector<VecX>{} : waypoints(nodes_[node.parent]),
              node.rows, false);
    if (!lp.feasible) return false;
    node.key = lp.value;
    node.points = lp.points;
    node.rows = lp.rows;
    normalize(node);
    return true;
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
  Cell extendedCell(const Node& child, const Node& parent) const {
    const VecX& zk = lastPoint(parent);
    const VecX& g = parent.points.back();
    Cell cell = child.cell;
    for (int j : {child.moved, parent.moved}) {
      if (j >= 0) cell[j] = static_cast<std::uint16_t>(normalFace(child, j, zk, g));
    }
    return cell;
  }

  // While the search looks for a first plan, a move at a transition point
  // also gets the child at the farthest point z' of the parent's relaxed
  // last segment z_k -> (goal, T) inside both cells: the path through z'
  // costs what the parent's does, so z' is optimal for the child's LP like
  // z_k (extendedCell()), and its progress along the segment guides the
  // weighted keys. No LP. (With the skip in expand(): the bench's random
  // fields get plans 0.5-2.8 % earlier on average per row, with 30-65 %
  // fewer LPs. In the improving phase such children, all at their parents'
  // keys, spent its expansion budget for the same plans: figure4 at vmax 1.0
  // 20 % slower.)
  void pushSlid(Node child, int parent) {
    const Node& par = nodes_[parent];
    const VecX& zk = lastPoint(par);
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

  // Is the cell known at a key no higher than `key`?
  bool known(const Cell& cell, double key) const {
    const auto seen = best_key_.find(cellKey(cell));
    return seen != best_key_.end() && seen->second <= key + kCostEpsilon;
  }

  // Re-chooses, for free, the face of every piece from where the node ends,
  // so that the cell depends on its last waypoint z_k and relaxed goal point
  // (goal, T), not on the path that led there. Without this the faces are
  // whatever earlier moves left, and the search enumerates their
  // combinations at one space-time point (thousands of expansions at one
  // point in some random fields). Each piece gets the face that keeps the
  // relaxed segment z_k -> (goal, T) farthest off it where one does, else
  // the face z_k is farthest outside of (as the start is located). Rounds
  // with SearchLimits::located_faces always take the latter: the former can
  // shut the way out of z_k round a block the robot must dodge (goalCell()
  // then gives a plan's last cell). The piece the move has just changed
  // keeps its new face, the way round the move chose (re-choosing it undid
  // the moves round the walls of scenarios/maze.json); without
  // located_faces, it too is re-chosen when that face fails at (goal, T).
  // The cell still holds z_k, so the sequence stays valid. (The paper's
  // cells keep the located faces.) The exhaustive pass keeps every cell
  // path: there only faces that fail at (goal, T) are re-chosen, to one
  // that keeps the segment off.
  void normalize(Node& node) const {
    const VecX& zk = lastPoint(node);
    const VecX& g = node.points.back();
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      const int face = normalFace(node, j, zk, g);
      if (face == node.cell[j]) continue;
      node.cell[j] = static_cast<std::uint16_t>(face);
      if (node.depth > 0) node.rows.push_back({node.depth, j, static_cast<std::uint16_t>(face)});
    }
  }

  // Piece j's face in the cell normalize() gives the node ending at z_k
  // with relaxed goal point g.
  int normalFace(const Node& node, int j, const VecX& zk, const VecX& g) const {
    const bool located = limits_.located_faces && !exhaustive_;
    const bool rechoose = !exhaustive_ && j != node.moved;
    int face = rechoose ? locatedFace(j, zk) : node.cell[j];
    if (!located && (rechoose || faceValue(p_, j, face, g) < -kRowTolerance)) {
      const int sep = separatingFace(p_.pieces[j], zk, g);
      if (sep >= 0) face = sep;
    }
    return face;
  }

  // The node's cell with, for every piece whose face fails at (goal, T), the
  // face that keeps the relaxed segment z_k -> (goal, T) farthest off it, if
  // one does: the last cell of a plan that ends with that segment. It holds
  // z_k too, so it may replace the node's cell. Pieces with no such face
  // are in the way (see movers()).
  Cell goalCell(const Node& node) const {
    const VecX& zk = lastPoint(node);
    const VecX& g = node.points.back();
    Cell cell = node.cell;
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      if (faceValue(p_, j, cell[j], g) >= -kRowTolerance) continue;
      const int sep = separatingFace(p_.pieces[j], zk, g);
      if (sep >= 0) cell[j] = static_cast<std::uint16_t>(sep);
    }
    return cell;
  }

  // The face of piece j that z is farthest outside of: where z is.
  int locatedFace(int j, const VecX& z) const {
    const auto& faces = p_.pieces[j].faces;
    int best = 0;
    for (int f = 1; f < static_cast<int>(faces.size()); ++f) {
      if (faces[f].eval(z) > faces[best].eval(z)) best = f;
    }
    return best;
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
    const double g = costSoFar(node);
    best_key_[cellKey(node.cell)] = key;
    Cell last = goalCell(node);
    const bool same = last == node.cell;
    nodes_.push_back(std::move(node));
    open_.push({priority(key, g), key, g, nextOrder(), id, false});
    // The goal candidates use goalCell() in the node's place: a node of its
    // own (never expanded) when that differs.
    auto candidate = [&] {
      if (same) return id;
      Node twin = nodes_[id];
      for (int j = 0; j < static_cast<int>(last.size()); ++j) {
        if (last[j] != twin.cell[j] && twin.depth > 0) twin.rows.push_back({twin.depth, j, last[j]});
      }
      twin.cell = std::move(last);
      twin.fully_expanded = true;
      nodes_.push_back(std::move(twin));
      return static_cast<int>(nodes_.size()) - 1;
    };
    if (relaxedGoalIn(nodes_[id], last)) {
      // The relaxed last segment already stays in the cell: a complete plan.
      open_.push({key, key, key, nextOrder(), candidate(), true});
    } else if (goalRayMeets(last)) {
      // The goal is in this cell at some later time (waiting): price it.
      const int at = candidate();
      Node& n = nodes_[at];
      std::vector<FaceRow> hints = n.rows;
      const VecX& gp = n.points.back();
      for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
        if (faceValue(p_, j, n.cell[j], gp) < -kRowTolerance) hints.push_back({n.depth + 1, j, n.cell[j]});
      }
      const SequenceLp lp = solve(sequence(n), waypoints(n), hints, true);
      if (lp.feasible) {
        goal_points_[at] = lp.points;
        open_.push({lp.value, lp.value, lp.value, nextOrder(), at, true});
      }
    }
  }

  // Does `cell` hold the node's relaxed goal point (goal, T)?
  bool relaxedGoalIn(const Node& node, const Cell& cell) const {
    const VecX& g = node.points.back();
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      if (faceValue(p_, j, cell[j], g) < -kRowTolerance) return false;
    }
    return true;
  }

  // Is (goal, T) in the cell for some T in the arrival window? Each face is
  // linear in T along the goal ray.
  bool goalRayMeets(const Cell& cell) const {
    const int d = p_.dim;
    double lo = std::max(p_.t_start, p_.t_goal_min), hi = p_.horizon;
    if (p_.objective == ObjectiveType::kFixedTime) lo = hi = p_.final_time;
    for (int j = 0; j < static_cast<int>(p_.pieces.size()) && lo <= hi; ++j) {
      const SpaceTimeFace& f = p_.pieces[j].faces[cell[j]];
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

  // A complete candidate: keep it when the judge accepts it and it beats the
  // plan found so far.
  bool tryPlan(int id, double value) {
    if (have_plan_ && value >= result_.value - kCostEpsilon) return false;
    const Node& n = nodes_[id];
    std::vector<VecX> points{p_.start};
    const auto it = goal_points_.find(id);
    const std::vector<VecX>& tail = it != goal_points_.end() ? it->second : n.points;
    points.insert(points.end(), tail.begin(), tail.end());
    // Frozen waypoints: one LP over the whole sequence may move them all.
    bool accepted = false;
    if (!full_lps_ && !exhaustive_ && n.depth > kWindow) {
      const SequenceLp whole = solveSequenceLp(p_, p_.start, sequence(n), n.rows, true);
      result_.lps_solved += whole.solves;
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
    have_plan_ = true;
    result_.points = std::move(points);
    result_.value = value;
    result_.cells_in_sequence = n.depth + 1;
    return true;
  }

  // The pieces whose face a move changes. Going round one obstacle at a
  // time: the first piece the relaxed last segment runs into (or, when it
  // runs into none, every piece that no single face keeps off the segment),
  // and every piece whose face the last waypoint touches (the obstacle being
  // gone round, whose next face may be the way on). Widening (all) returns
  // the pieces the first pass left out.
  std::vector<int> movers(const Node& node, bool all) const {
    const VecX& zk = lastPoint(node);
    const VecX& g = node.points.back();
    const Cell last = goalCell(node);
    std::vector<int> blocking;
    int first = -1;
    double first_s = kForever;
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      if (faceValue(p_, j, last[j], g) >= -kRowTolerance) continue;
      blocking.push_back(j);
      const double s = segmentEntry(p_.pieces[j], zk, g, 0.0);
      if (s < first_s) {
        first_s = s;
        first = j;
      }
    }
    std::vector<int> chosen = first >= 0 ? std::vector<int>{first} : blocking;
    if (node.depth > 0) {
      for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
        if (std::abs(faceValue(p_, j, node.cell[j], zk)) <= kTouchTolerance &&
            std::find(chosen.begin(), chosen.end(), j) == chosen.end()) {
          chosen.push_back(j);
        }
      }
    }
    if (!all) return chosen;
    std::vector<int> rest;
    for (int j = 0; j < static_cast<int>(p_.pieces.size()); ++j) {
      if (std::find(chosen.begin(), chosen.end(), j) == chosen.end()) rest.push_back(j);
    }
    return rest;
  }

  // Faces a and b of piece j are opposite (anti-parallel, the body between
  // them): no point is outside by both, so the move has no transition point.
  bool opposite(int j, int a, int b) const {
    const SpaceTimeFace& fa = p_.pieces[j].faces[a];
    const SpaceTimeFace& fb = p_.pieces[j].faces[b];
    const double na = fa.a.norm(), nb = fb.a.norm();
    if (fa.a.dot(fb.a) > -(1.0 - 1e-12) * na * nb) return false;
    // With l = nb / (na + nb), l fa + (1 - l) fb is the constant below.
    return (nb * fa.b + na * fb.b) / (na + nb) < 0.0;
  }

  // transitionPossible(), remembered per (piece, from, to).
  bool canMove(int j, int from, int to) {
    if (move_ok_.empty()) move_ok_.resize(p_.pieces.size());
    const int faces = static_cast<int>(p_.pieces[j].faces.size());
    std::vector<std::int8_t>& known = move_ok_[j];
    if (known.empty()) known.assign(static_cast<std::size_t>(faces * faces), -1);
    std::int8_t& ok = known[static_cast<std::size_t>(from * faces + to)];
    if (ok < 0) {
      ok = transitionPossible(p_, j, from, to) ? 1 : 0;
      ++result_.lps_solved;
    }
    return ok == 1;
  }

  // Children: change the face of one piece (see movers()).
  void expand(int id, bool all) {
    for (int j : movers(nodes_[id], all)) {
      const std::uint16_t current = nodes_[id].cell[j];
      const int faces = static_cast<int>(p_.pieces[j].faces.size());
      for (int f = 0; f < faces; ++f) {
        if (f == current || opposite(j, current, f) || !canMove(j, current, f)) continue;
        // z_k lies in the node's cell: when face f keeps it off piece j too, it
        // is a transition point, and no LP is needed to know one exists.
        const bool at_transition = faceValue(p_, j, f, lastPoint(nodes_[id])) >= 0.0;
        if (!at_transition) {
          ++result_.lps_solved;
          if (!transitionPossible(p_, nodes_[id].cell, j, static_cast<std::uint16_t>(f))) continue;
        }
        Node child;
        child.parent = id;
        child.cell = nodes_[id].cell;
        child.cell[j] = static_cast<std::uint16_t>(f);
        child.depth = nodes_[id].depth + 1;
        child.moved = j;
        child.rows = nodes_[id].rows;
        child.rows.push_back({child.depth, j, current});
        child.rows.push_back({child.depth, j, static_cast<std::uint16_t>(f)});
        // At a transition point the parent's optimum stays optimal (see
        // extendedCell()): where the cell it gives is known at no higher
        // key, the child adds nothing, and its LP is saved. (The LP may pick
        // another optimal vertex, and so another cell: that child is left
        // to the exhaustive pass, which evaluates every move.)
        if (at_transition && !exhaustive_) {
          if (!improving_) pushSlid(child, id);
          if (known(extendedCell(child, nodes_[id]), nodes_[id].key)) continue;
        }
        if (!evaluate(child)) continue;
        if (exhaustive_) {
          if (onPath(id, child.cell)) continue;  // a shortest plan never repeats a cell
        } else if (known(child.cell, child.key)) {  // after evaluate(): it may re-choose faces
          continue;
        }
        if (have_plan_ && child.key >= result_.value - kCostEpsilon) continue;
        push(std::move(child));
      }
    }
    nodes_[id].fully_expanded = all;
  }

  // Merging paths by cell (as above) can lose a plan: the same cell entered
  // elsewhere or at another time may lead on where the kept entry cannot.
  // A plan never needs a cell twice (the part between two visits can be
  // replaced by one straight segment inside the convex cell, which the speed
  // limit allows by the triangle inequality), so searching every simple
  // path of cells is complete; it is the last resort before "infeasible".
  void startExhaustive() {
    exhaustive_ = true;
    open_ = {};
    Node root = nodes_[0];
    root.parent = -1;
    nodes_.push_back(root);
    const int id = static_cast<int>(nodes_.size()) - 1;
    open_.push({nodes_[id].key, nodes_[id].key, 0.0, nextOrder(), id, false});
  }

  // The search again from the start cell, with every LP over the whole
  // sequence (no frozen waypoints): what the frozen LPs cut off is back.
  void restartFull() {
    full_lps_ = true;
    open_ = {};
    closed_.clear();
    best_key_.clear();
    expanded_.clear();
    Node root = nodes_[0];
    push(std::move(root));
  }

  bool onPath(int id, const Cell& cell) const {
    for (int at = id; at >= 0; at = nodes_[at].parent) {
      if (nodes_[at].cell == cell) return true;
    }
    return false;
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
  std::unordered_map<std::string, double> closed_;  // cell -> key when expanded
  std::unordered_map<std::string, double> best_key_;
  std::unordered_map<int, std::vector<VecX>> goal_points_;
  std::vector<int> expanded_;
  std::vector<std::vector<std::int8_t>> move_ok_;  // per piece: from * faces + to -> -1 unknown, 0, 1
  long order_ = 0;
  long slid_ = 0;  // slid children made (pushSlid())
  bool have_plan_ = false;
  bool exhaustive_ = false;
  bool full_lps_ = false;       // no frozen waypoints (after restartFull())
  long frozen_failures_ = 0;    // frozen LPs found infeasible
  bool improving_ = false;
  SearchResult result_;
};

}  // namespace

SearchResult searchCells(const Problem& problem, const SearchLimits& limits,
                         const std::function<bool(const std::vector<VecX>&)>& accept) {
  return Search(problem, limits, accept).run();
}

}  // namespace stplan::planner::internal
