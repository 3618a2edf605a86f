#include "geometry/segment_clip.h"

#include <algorithm>

namespace stplan::planner::internal {

double segmentEntry(const SpaceTimeObstacle& piece, const VecX& a, const VecX& b, double margin) {
  double lo = 0.0, hi = 1.0;
  for (const SpaceTimeFace& f : piece.faces) {
    const double ea = f.eval(a) - margin, eb = f.eval(b) - margin;  // within: ea + s (eb - ea) < 0
    const double slope = eb - ea;
    if (slope == 0.0) {
      if (ea >= 0.0) return kForever;
    } else if (slope > 0.0) {
      hi = std::min(hi, -ea / slope);
    } else {
      lo = std::max(lo, -ea / slope);
    }
    if (lo >= hi) return kForever;
  }
  return lo;
}

int separatingFace(const SpaceTimeObstacle& piece, const VecX& a, const VecX& b) {
  int best = -1;
  double best_value = 0.0;
  for (int f = 0; f < static_cast<int>(piece.faces.size()); ++f) {
    const double v = std::min(piece.faces[f].eval(a), piece.faces[f].eval(b));
    if (v >= 0.0 && (best < 0 || v > best_value)) {
      best = f;
      best_value = v;
    }
  }
  return best;
}

}  // namespace stplan::planner::internal
