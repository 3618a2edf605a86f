#include "obstacle_shape.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stplan::sim::internal {

std::vector<std::vector<int>> fanPieces(int n, int max_vertices) {
  std::vector<std::vector<int>> pieces;
  if (n <= max_vertices) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    pieces.push_back(all);
    return pieces;
  }
  // Each piece is vertex 0 followed by a run of consecutive vertices; runs
  // overlap by one vertex so that neighbouring pieces share a diagonal.
  const int run = max_vertices - 1;
  for (int first = 1; first < n - 1; first += run - 1) {
    const int last = std::min(first + run - 1, n - 1);
    std::vector<int> piece{0};
    for (int i = first; i <= last; ++i) piece.push_back(i);
    pieces.push_back(piece);
    if (last == n - 1) break;
  }
  return pieces;
}

b2PolygonShape exactPolygon(const std::vector<b2Vec2>& ccw) {
  const int n = static_cast<int>(ccw.size());
  if (n < 3 || n > b2_maxPolygonVertices) throw std::invalid_argument("exactPolygon: bad vertex count");
  b2PolygonShape shape;
  shape.m_count = n;
  // Centroid by triangle fan about the first vertex (Box2D uses it for mass,
  // which a sensor replay never needs, and for polygon-polygon clipping).
  double area = 0.0, cx = 0.0, cy = 0.0;
  for (int i = 0; i < n; ++i) {
    shape.m_vertices[i] = ccw[i];
    const b2Vec2 e = ccw[(i + 1) % n] - ccw[i];
    const double len = std::hypot(static_cast<double>(e.x), static_cast<double>(e.y));
    shape.m_normals[i].Set(static_cast<float>(e.y / len), static_cast<float>(-e.x / len));
    if (i >= 1 && i + 1 < n) {
      const b2Vec2 a = ccw[i] - ccw[0], b = ccw[i + 1] - ccw[0];
      const double tri = 0.5 * (static_cast<double>(a.x) * b.y - static_cast<double>(a.y) * b.x);
      area += tri;
      cx += tri * (ccw[0].x + ccw[i].x + ccw[i + 1].x) / 3.0;
      cy += tri * (ccw[0].y + ccw[i].y + ccw[i + 1].y) / 3.0;
    }
  }
  shape.m_centroid.Set(static_cast<float>(cx / area), static_cast<float>(cy / area));
  return shape;
}

ObstacleShape makeObstacleShape(const planner::ConvexPolytope& body) {
  if (body.dim() != 2) throw std::invalid_argument("obstacle: the Box2D replay needs 2D polygons");
  ObstacleShape s;
  std::vector<planner::VecX> v = body.vertices();
  planner::VecX c = planner::VecX::Zero(2);
  for (const planner::VecX& p : v) c += p;
  c /= static_cast<double>(v.size());
  s.origin = c;
  double area2 = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const planner::VecX& a = v[i];
    const planner::VecX& b = v[(i + 1) % v.size()];
    area2 += a[0] * b[1] - a[1] * b[0];
  }
  if (area2 < 0.0) std::reverse(v.begin(), v.end());
  for (const planner::VecX& p : v) {
    const planner::VecX local = p - c;
    s.outline.emplace_back(static_cast<float>(local[0]), static_cast<float>(local[1]));
    s.bounding_radius = std::max(s.bounding_radius, local.norm());
  }
  for (const std::vector<int>& idx : fanPieces(static_cast<int>(s.outline.size()), b2_maxPolygonVertices)) {
    std::vector<b2Vec2> piece;
    for (int i : idx) piece.push_back(s.outline[i]);
    s.pieces.push_back(exactPolygon(piece));
  }
  return s;
}

}  // namespace stplan::sim::internal
