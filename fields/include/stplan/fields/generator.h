// Seeded random obstacle fields for tests, benchmarks and stress runs.
#pragma once

#include <cstdint>
#include <string>

#include "stplan/planner/scenario.h"

namespace stplan::fields {

struct FieldOptions {
  std::uint64_t seed = 1;
  int obstacles = 10;
  int max_pieces = 2;         ///< each obstacle has 1..max_pieces motion pieces
  bool boxes = true;          ///< shapes drawn from boxes ...
  bool polygons = false;      ///< ... and/or random convex polygons (3-8 vertices)
  double speed_ratio = 1.0;   ///< obstacle speed up to this times the robot's, per axis
  double min_size = 0.4;      ///< obstacle diameter range, m
  double max_size = 1.6;
  double workspace = 10.0;    ///< side of the square workspace, m
  double vmax = 1.0;          ///< robot speed limit, m/s
  double radius = 0.0;        ///< robot radius, m
  double safety_margin = 0.0; ///< m
};

/// A random 2D field: start near the left edge, goal near the right edge,
/// obstacles anywhere, never covering the start at t = 0 nor the goal once
/// they rest. The same options give the same scenario on every machine (own
/// generator arithmetic, no std distributions, no global state).
planner::Scenario generateField(const FieldOptions& options);

}  // namespace stplan::fields
