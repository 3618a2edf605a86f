// Spatial bounding boxes of the obstacle pieces, for the grid-based
// searches (lattice_search, reachable_set) to find the pieces near a point.
#pragma once

#include <vector>

#include "problem.h"

namespace stplan::planner::internal {

/// The box of a piece's cross-section at its t0; at time t in [t0, t1] the
/// piece lies in it moved by velocity (t - t0). Padded by 1e-6 m.
struct PieceBox {
  VecX lo, hi;
};

/// One per piece of `problem`, by an LP per axis and side over its spatial faces.
std::vector<PieceBox> pieceBoxes(const Problem& problem);

}  // namespace stplan::planner::internal
