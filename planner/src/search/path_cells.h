// The S-cells along a given collision-free path, so that the sequence LP can
// improve on the path (the lattice fallback's plans are polished this way).
#pragma once

#include <vector>

#include "search/problem.h"
#include "search/sequence_lp.h"

namespace stplan::planner::internal {

struct PathCells {
  std::vector<Cell> cells;  ///< cells[i] holds segment i; empty when not found
};

/// Per segment of `path` (start, ..., (goal, T)), per piece the face that
/// keeps the segment farthest off it. A segment that no single face keeps
/// off some piece is split at its middle (a segment that clears a polytope
/// is not always kept off by one of its faces: it may pass an edge), and
/// segments with equal cells merged; `path` is rewritten accordingly.
PathCells cellsAlong(const Problem& problem, std::vector<VecX>& path);

}  // namespace stplan::planner::internal
