// Whether a move between two faces of one obstacle piece can ever happen:
// some space-time point outside the piece by both faces, inside the
// workspace and the time window, and reachable from the start under the
// speed limit. Depends on the piece and the two faces only, so the search
// computes it once per pair.
#pragma once

#include "problem.h"

namespace stplan::planner::internal {

/// False when no plan can move from face `from` to face `to` of `piece`
/// (a necessary condition: true does not promise a transition).
bool transitionPossible(const Problem& problem, int piece, int from, int to);

}  // namespace stplan::planner::internal
