#include "search/cell_faces.h"

#include <algorithm>

#include "geometry/segment_clip.h"

namespace stplan::planner::internal {

int locatedFace(const Problem& p, int j, const VecX& z) {
  const auto& faces = p.pieces[j].faces;
  int best = 0;
  for (int f = 1; f < static_cast<int>(faces.size()); ++f) {
    if (faces[f].eval(z) > faces[best].eval(z)) best = f;
  }
  return best;
}

int normalFace(const Problem& p, const Cell& cell, int moved, int j, const VecX& zk, const VecX& g, FaceRule rule) {
  const bool located = rule.located && !rule.exhaustive;
  const bool rechoose = !rule.exhaustive && j != moved;
  int face = rechoose ? locatedFace(p, j, zk) : cell[j];
  if (!located && (rechoose || faceValue(p, j, face, g) < -kRowTolerance)) {
    const int sep = separatingFace(p.pieces[j], zk, g);
    if (sep >= 0) face = sep;
  }
  return face;
}

Cell goalCell(const Problem& p, const Cell& cell, const VecX& zk, const VecX& g) {
  Cell out = cell;
  for (int j = 0; j < static_cast<int>(p.pieces.size()); ++j) {
    if (faceValue(p, j, out[j], g) >= -kRowTolerance) continue;
    const int sep = separatingFace(p.pieces[j], zk, g);
    if (sep >= 0) out[j] = static_cast<std::uint16_t>(sep);
  }
  return out;
}

bool cellHolds(const Problem& p, const Cell& cell, const VecX& g) {
  for (int j = 0; j < static_cast<int>(p.pieces.size()); ++j) {
    if (faceValue(p, j, cell[j], g) < -kRowTolerance) return false;
  }
  return true;
}

bool goalRayMeets(const Problem& p, const Cell& cell) {
  // Each face is linear in T along the goal ray.
  const int d = p.dim;
  double lo = std::max(p.t_start, p.t_goal_min), hi = p.horizon;
  if (p.objective == ObjectiveType::kFixedTime) lo = hi = p.final_time;
  for (int j = 0; j < static_cast<int>(p.pieces.size()) && lo <= hi; ++j) {
    const SpaceTimeFace& f = p.pieces[j].faces[cell[j]];
    const double c = f.a.head(d).dot(p.goal) + f.b;  // c + a_t T >= 0
    const double at = f.a[d];
    if (at == 0.0) {
      if (c < -kRowTolerance) return false;
    } else if (at > 0.0) {
      lo = std::max(lo, -c / at);
    } else {
      hi = std::min(hi, -c / at);
    }
  }
  return lo <= hi;
}

bool oppositeFaces(const Problem& p, int j, int a, int b) {
  const SpaceTimeFace& fa = p.pieces[j].faces[a];
  const SpaceTimeFace& fb = p.pieces[j].faces[b];
  const double na = fa.a.norm(), nb = fb.a.norm();
  if (fa.a.dot(fb.a) > -(1.0 - 1e-12) * na * nb) return false;
  // With l = nb / (na + nb), l fa + (1 - l) fb is the constant below.
  return (nb * fa.b + na * fb.b) / (na + nb) < 0.0;
}

}  // namespace stplan::planner::internal
