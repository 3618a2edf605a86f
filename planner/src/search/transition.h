// Whether a move between two S-cells that differ in one face of one
// obstacle piece can happen at all: the cells' common region (where the
// transition waypoint must lie), inside the workspace and the time window
// and reachable from the start under the speed limit, must not be empty.
// Necessary conditions, checked before the move's sequence LP.
#pragma once

#include <cstdint>

#include "search/problem.h"
#include "search/sequence_lp.h"

namespace stplan::planner::internal {

/// False when no point is outside `piece` by both faces `from` and `to`:
/// depends on the piece and the two faces only (the search caches it).
bool transitionPossible(const Problem& problem, int piece, int from, int to);

/// False when no point of `cell` is also outside `piece` by face `to`: the
/// move from `cell` that changes that piece's face to `to` has no waypoint.
bool transitionPossible(const Problem& problem, const Cell& cell, int piece, std::uint16_t to);

}  // namespace stplan::planner::internal
