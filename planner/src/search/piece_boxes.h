// Spatial bounding boxes of the obstacle pieces, for the grid-based
// searches (lattice_search, reachable_set) to find the pieces near a point.
#pragma once

#include <vector>

#include "search/problem.h"

namespace stplan::planner::internal {

/// The box of a piece's cross-section at its t0; at time t in [t0, t1] the
/// piece lies in it moved by velocity (t - t0). Padded by 1e-6 m.
struct PieceBox {
  VecX lo, hi;
};

/// One per piece of `problem`, by an LP per axis and side over its spatial faces.
std::vector<PieceBox> pieceBoxes(const Problem& problem);

/// The box `piece` (whose box at t0 is `box`) sweeps over [ta, tb], a
/// stretch within its [t0, t1]; ta == tb gives its box at that time.
PieceBox sweptBox(const SpaceTimeObstacle& piece, const PieceBox& box, double ta, double tb);

}  // namespace stplan::planner::internal
