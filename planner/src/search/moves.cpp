#include "search/moves.h"

#include <algorithm>
#include <cmath>

#include "geometry/segment_clip.h"
#include "search/cell_faces.h"
#include "search/transition.h"
#include "stplan/planner/assert.h"

namespace stplan::planner::internal {

namespace {

constexpr double kTouchTolerance = 1e-7;  // m: a waypoint this close to a face touches it

}  // namespace


std::vector<Move> Moves::from(const SearchNode& node, const Cell& last, bool all) {
  STPLAN_ASSERT(node.cell.size() == p_.pieces.size() && last.size() == node.cell.size());
  std::vector<Move> out;
  const VecX& zk = lastPoint(p_, node);
  for (int j : movers(node, last, all)) {
    const std::uint16_t current = node.cell[j];
    const int faces = static_cast<int>(p_.pieces[j].faces.size());
    for (int f = 0; f < faces; ++f) {
      if (f == current || oppositeFaces(p_, j, current, f) || !canMove(j, current, f)) continue;
      // z_k lies in the node's cell: when face f keeps it off piece j too, it
      // is a transition point, and no LP is needed to know one exists.
      const bool at_transition = faceValue(p_, j, f, zk) >= 0.0;
      if (!at_transition) {
        ++lps_;
        if (!transitionPossible(p_, node.cell, j, static_cast<std::uint16_t>(f))) continue;
      }
      out.push_back({j, current, static_cast<std::uint16_t>(f), at_transition});
    }
  }
  return out;
}

// Going round one obstacle at a time: the first piece the relaxed last
// segment runs into (or, when it runs into none, every piece that no single
// face keeps off the segment), and every piece whose face the last waypoint
// touches (the obstacle being gone round, whose next face may be the way
// on). Widening (all) gives the pieces the first pass left out.
std::vector<int> Moves::movers(const SearchNode& node, const Cell& last, bool all) const {
  const VecX& zk = lastPoint(p_, node);
  const VecX& g = node.points.back();
  const int n = static_cast<int>(p_.pieces.size());
  std::vector<int> blocking;
  int first = -1;
  double first_s = kForever;
  for (int j = 0; j < n; ++j) {
    if (faceValue(p_, j, last[j], g) >= -kRowTolerance) continue;
    blocking.push_back(j);
    const double s = segmentEntry(p_.pieces[j], zk, g, 0.0);
    if (s < first_s) {
      first_s = s;
      first = j;
    }
  }
  std::vector<int> chosen = first >= 0 ? std::vector<int>{first} : blocking;
  auto isChosen = [&](int j) { return std::find(chosen.begin(), chosen.end(), j) != chosen.end(); };
  if (node.depth > 0) {
    for (int j = 0; j < n; ++j) {
      if (std::abs(faceValue(p_, j, node.cell[j], zk)) <= kTouchTolerance && !isChosen(j)) chosen.push_back(j);
    }
  }
  if (!all) return chosen;
  std::vector<int> rest;
  for (int j = 0; j < n; ++j) {
    if (!isChosen(j)) rest.push_back(j);
  }
  return rest;
}

// transitionPossible() of the two faces alone, remembered per (piece, from, to).
bool Moves::canMove(int j, int from, int to) {
  const int faces = static_cast<int>(p_.pieces[j].faces.size());
  std::vector<std::int8_t>& known = move_ok_[j];
  if (known.empty()) known.assign(static_cast<std::size_t>(faces * faces), -1);
  std::int8_t& ok = known[static_cast<std::size_t>(from * faces + to)];
  if (ok < 0) {
    ok = transitionPossible(p_, j, from, to) ? 1 : 0;
    ++lps_;
  }
  return ok == 1;
}

}  // namespace stplan::planner::internal
