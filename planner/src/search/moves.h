// The moves of the cell search (Shih, Lee & Gruver 1990, section 3): a
// child cell differs from its parent in the face of one piece.
#pragma once

#include <cstdint>
#include <vector>

#include "search/search_node.h"

namespace stplan::planner::internal {

struct Move {
  int piece = 0;
  std::uint16_t from = 0, to = 0;
  /// The parent's last waypoint is outside the piece by the new face too, so
  /// it is a transition point: the move needs no LP to be possible.
  bool at_transition = false;
};

class Moves {
 public:
  explicit Moves(const Problem& p) : p_(p), move_ok_(p.pieces.size()) {}

  /// The possible moves from `node`, whose goal cell (goalCell()) is `last`:
  /// those of the pieces movers() picks, or with `all` of every other piece.
  std::vector<Move> from(const SearchNode& node, const Cell& last, bool all);

  /// LPs solved to tell whether moves are possible.
  long lps() const { return lps_; }

 private:
  std::vector<int> movers(const SearchNode& node, const Cell& last, bool all) const;
  bool canMove(int j, int from, int to);

  const Problem& p_;
  std::vector<std::vector<std::int8_t>> move_ok_;  // per piece: from * faces + to -> -1 unknown, 0, 1
  long lps_ = 0;
};

}  // namespace stplan::planner::internal
