#include "stplan/planner/scenario.h"

#include <cmath>

namespace stplan::planner {

bool Workspace::contains(const VecX& p, double tol) const {
  for (int i = 0; i < dim(); ++i) {
    if (p[i] < min[i] - tol || p[i] > max[i] + tol) return false;
  }
  return true;
}

std::vector<MotionSpan> Obstacle::spans() const {
  const int d = body.dim();
  std::vector<MotionSpan> out;
  VecX offset = VecX::Zero(d);
  double t = 0.0;
  for (std::size_t k = 0; k < motion.size(); ++k) {
    const MotionPiece& piece = motion[k];
    MotionSpan span{t, t + piece.duration, offset, piece.velocity, static_cast<int>(k)};
    out.push_back(span);
    if (!std::isfinite(piece.duration)) return out;
    offset += piece.velocity * piece.duration;
    t += piece.duration;
  }
  out.push_back(MotionSpan{t, kForever, offset, VecX::Zero(d), static_cast<int>(motion.size())});
  return out;
}

VecX Obstacle::offsetAt(double t) const {
  const int d = body.dim();
  VecX offset = VecX::Zero(d);
  double t0 = 0.0;
  for (const MotionPiece& piece : motion) {
    if (t <= t0 + piece.duration) return offset + piece.velocity * (t - t0);
    offset += piece.velocity * piece.duration;
    t0 += piece.duration;
  }
  return offset;
}

VecX Obstacle::velocityAt(double t) const {
  double t0 = 0.0;
  for (const MotionPiece& piece : motion) {
    if (t < t0 + piece.duration) return piece.velocity;
    t0 += piece.duration;
  }
  return VecX::Zero(body.dim());
}

double Obstacle::restTime() const {
  // End of the last piece that moves; zero-velocity pieces do not count.
  double end = 0.0;
  double t = 0.0;
  for (const MotionPiece& piece : motion) {
    t += piece.duration;
    if (!piece.velocity.isZero(0.0)) end = t;
  }
  return end;
}

}  // namespace stplan::planner
