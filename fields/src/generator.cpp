#include "stplan/fields/generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace stplan::fields {

using namespace planner;  // the scenario types

namespace {

// Uniform doubles from mt19937_64, whose output sequence the standard fixes
// (unlike std::uniform_real_distribution's).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::mt19937_64 engine_;
};


ConvexPolytope randomPolygon(Rng& rng, const VecX& center, double diameter) {
  const int n = rng.integer(3, 8);
  // Angles with gaps of at least 0.25 rad: points on a circle are in convex
  // position, and the gap keeps them from being nearly repeated.
  std::vector<double> angles;
  while (static_cast<int>(angles.size()) < n) {
    const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
    bool ok = true;
    for (double b : angles) {
      const double gap = std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
      ok = ok && gap > 0.25;
    }
    if (ok) angles.push_back(a);
  }
  std::sort(angles.begin(), angles.end());
  // Make sure the centre is inside (no gap above pi), for a well-rounded shape.
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2.0 * std::numbers::pi;
    if (next - angles[i] > std::numbers::pi) return ConvexPolytope::box(center, vec2(diameter / 2, diameter / 2));
  }
  std::vector<VecX> vertices;
  for (double a : angles) {
    vertices.push_back(center + vec2(std::cos(a), std::sin(a)) * (diameter / 2));
  }
  return ConvexPolytope::polygon(vertices);
}

}  // namespace

Scenario generateField(const FieldOptions& o) {
  Rng rng(o.seed);
  Scenario sc;
  sc.name = "field-" + std::to_string(o.obstacles) + "-seed" + std::to_string(o.seed);
  sc.description = "Random field: " + std::to_string(o.obstacles) + " obstacles, up to " +
                   std::to_string(o.max_pieces) + " motion pieces each, speed ratio " +
                   std::to_string(o.speed_ratio);
  const double w = o.workspace;
  sc.workspace.min = vec2(0, 0);
  sc.workspace.max = vec2(w, w);
  sc.robot.start = vec2(rng.uniform(0.02, 0.1) * w, rng.uniform(0.1, 0.9) * w);
  sc.robot.goal = vec2(rng.uniform(0.9, 0.98) * w, rng.uniform(0.1, 0.9) * w);
  sc.robot.vmax = o.vmax;
  sc.robot.radius = o.radius;
  sc.robot.safety_margin = o.safety_margin;
  const double keep_clear = o.radius + o.safety_margin + 0.05;
  const double vmax_obstacle = o.speed_ratio * o.vmax;

  for (int j = 0; j < o.obstacles; ++j) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double size = rng.uniform(o.min_size, o.max_size);
      const VecX center = vec2(rng.uniform(0, w), rng.uniform(0, w));
      const bool polygon = o.polygons && (!o.boxes || rng.uniform(0, 1) < 0.5);
      Obstacle ob{std::to_string(j), polygon ? ShapeKind::kPolygon : ShapeKind::kBox,
                  polygon ? randomPolygon(rng, center, size)
                          : ConvexPolytope::box(center, vec2(size / 2, rng.uniform(0.5, 1.0) * size / 2)),
                  {}};
      const int pieces = rng.integer(1, std::max(1, o.max_pieces));
      for (int k = 0; k < pieces; ++k) {
        MotionPiece piece;
        piece.duration = rng.uniform(1.0, 6.0);
        piece.velocity = vec2(rng.uniform(-vmax_obstacle, vmax_obstacle), rng.uniform(-vmax_obstacle, vmax_obstacle));
        ob.motion.push_back(piece);
      }
      const double rest = ob.restTime();
      if (ob.body.signedDistance(sc.robot.start) <= keep_clear) continue;
      if (ob.body.translated(ob.offsetAt(rest)).signedDistance(sc.robot.goal) <= keep_clear) continue;
      sc.obstacles.push_back(std::move(ob));
      break;
    }
  }
  return sc;
}

}  // namespace stplan::fields
