// A space-time segment against an obstacle piece: where it enters (Cyrus-Beck
// clipping against the piece's faces), and which face keeps it off.
#pragma once

#include "stplan/planner/spacetime.h"

namespace stplan::planner::internal {

/// The first s in [0, 1] at which a + s (b - a) is less than `margin` outside
/// of `piece` by every face (inside it, for margin 0); kForever when the
/// segment keeps that far off.
double segmentEntry(const SpaceTimeObstacle& piece, const VecX& a, const VecX& b, double margin);

/// The face of `piece` that keeps the segment a -> b farthest off it (the
/// largest min of its values at a and b, which must be >= 0), or -1 when no
/// single face keeps it off.
int separatingFace(const SpaceTimeObstacle& piece, const VecX& a, const VecX& b);

}  // namespace stplan::planner::internal
