// The Box2D form of one obstacle: its outline in the body frame and the
// convex pieces (at most b2_maxPolygonVertices vertices each) that become
// its fixtures.
#pragma once

#include <vector>

#include <box2d/box2d.h>

#include "stplan/planner/polytope.h"

namespace stplan::sim::internal {

struct ObstacleShape {
  /// Where the body frame's origin is in the world at t = 0 (the vertex
  /// centroid), m. Coordinates relative to it are small, which keeps
  /// Box2D's float vertices accurate.
  planner::VecX origin;
  std::vector<b2Vec2> outline;          ///< counter-clockwise, body frame, m
  std::vector<b2PolygonShape> pieces;   ///< the fixtures, union = outline
  double bounding_radius = 0.0;         ///< of the outline about the origin, m
};

/// Fan split of a convex n-gon (vertex indices 0..n-1, counter-clockwise)
/// into convex pieces of at most `max_vertices` vertices that share vertex 0
/// and tile the polygon.
std::vector<std::vector<int>> fanPieces(int n, int max_vertices);

/// A b2PolygonShape holding exactly these counter-clockwise convex vertices.
/// b2PolygonShape::Set would weld vertices closer than 2.5 mm and so cut
/// corners off small features; filling the shape directly keeps every one.
b2PolygonShape exactPolygon(const std::vector<b2Vec2>& ccw);

/// Throws std::invalid_argument for a body that is not a 2D polygon.
ObstacleShape makeObstacleShape(const planner::ConvexPolytope& body);

}  // namespace stplan::sim::internal
