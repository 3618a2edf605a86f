// Seeded random fields in which about half of the obstacles never move
// (as in bench/quality_bench.cpp), for the static-bound tests.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "stplan/fields/generator.h"
#include "stplan/planner/scenario.h"

namespace stplan::test {

// Boxes and polygons 0.6-2.2 m across, 1-3 pieces up to twice the robot's
// speed; each obstacle made static with probability 1/2 (dropped if it then
// covers the goal).
inline planner::Scenario staticField(std::uint64_t seed, int obstacles, double radius, planner::SpeedNorm norm) {
  fields::FieldOptions f;
  f.seed = seed;
  f.obstacles = obstacles;
  f.max_pieces = 3;
  f.polygons = true;
  f.speed_ratio = 2.0;
  f.min_size = 0.6;
  f.max_size = 2.2;
  f.radius = radius;
  planner::Scenario sc = fields::generateField(f);
  std::mt19937_64 rng(seed);
  std::vector<planner::Obstacle> kept;
  for (planner::Obstacle& ob : sc.obstacles) {
    if (rng() % 2) {
      ob.motion.clear();
      if (ob.body.signedDistance(sc.robot.goal) <= radius + 0.05) continue;
    }
    kept.push_back(std::move(ob));
  }
  sc.obstacles = std::move(kept);
  sc.robot.speed_norm = norm;
  return sc;
}

}  // namespace stplan::test
