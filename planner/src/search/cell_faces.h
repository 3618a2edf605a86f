// Which face of each piece a cell takes: where a point is, what keeps a
// segment off a piece, and whether the goal can lie in a cell.
#pragma once

#include "search/cell.h"

namespace stplan::planner::internal {

/// The face of piece j that z is farthest outside of: where z is.
int locatedFace(const Problem& p, int j, const VecX& z);

/// How the search re-chooses a node's faces (see normalFace()).
struct FaceRule {
  bool located = false;     ///< always the located face (SearchStrategy::located_faces)
  bool exhaustive = false;  ///< the exhaustive pass: keep faces that hold at (goal, T)
};

/// Piece j's face in the cell of a node that ends at z_k with relaxed goal
/// point g (normalisation, see CellSearch::normalize()): the face that keeps
/// the segment z_k -> g farthest off the piece where one does, else the face
/// z_k is farthest outside of. The piece `moved` (the node's move) keeps its
/// face `cell[j]` unless that fails at g.
int normalFace(const Problem& p, const Cell& cell, int moved, int j, const VecX& zk, const VecX& g, FaceRule rule);

/// `cell` with, for every piece whose face fails at (goal, T) = g, the face
/// that keeps the relaxed segment z_k -> g farthest off it, if one does: the
/// last cell of a plan that ends with that segment. It holds z_k too.
Cell goalCell(const Problem& p, const Cell& cell, const VecX& zk, const VecX& g);

/// Does `cell` hold the space-time point g?
bool cellHolds(const Problem& p, const Cell& cell, const VecX& g);

/// Is (goal, T) in the cell for some T in the arrival window?
bool goalRayMeets(const Problem& p, const Cell& cell);

/// Faces a and b of piece j are opposite (anti-parallel, the body between
/// them): no point is outside by both, so a move between them has no
/// transition point.
bool oppositeFaces(const Problem& p, int j, int a, int b);

}  // namespace stplan::planner::internal
