// S-cells (one chosen face per obstacle piece) and the face rows that place a
// waypoint of a cell sequence outside a piece.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "search/problem.h"

namespace stplan::planner::internal {

/// One S-cell: the chosen face of every obstacle piece.
using Cell = std::vector<std::uint16_t>;

/// The row "point `point` is outside piece `piece` by face `face`".
/// point 1..k are the waypoints, k + 1 the goal point.
struct FaceRow {
  int point = 0;
  int piece = 0;
  std::uint16_t face = 0;
  bool operator==(const FaceRow&) const = default;
};

/// Value of face f of piece j at space-time point z (>= 0: outside the piece).
inline double faceValue(const Problem& p, int piece, int face, const VecX& z) {
  return p.pieces[piece].faces[face].eval(z);
}

/// Tolerance (m) below zero at which a face row counts as violated.
inline constexpr double kRowTolerance = 1e-10;

/// The cell's faces as bytes: a key for hash maps of cells.
inline std::string cellKey(const Cell& c) {
  return std::string(reinterpret_cast<const char*>(c.data()), c.size() * sizeof(c[0]));
}

}  // namespace stplan::planner::internal
