// What Box2D's floats can hold: positions too far from the world origin
// (the workspace centre) lose the precision that the contact verdict needs,
// and past FLT_MAX they abort Box2D. Such scenarios are refused up front.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "stplan/sim/replay.h"

namespace stplan::sim {

namespace {

[[noreturn]] void refuse(const std::string& field, double reach) {
  char reached[32];
  std::snprintf(reached, sizeof reached, "%.3g", reach);
  throw std::invalid_argument(field + ": reaches " + reached +
                              " m from the workspace centre; the Box2D replay holds positions up to " +
                              std::to_string(static_cast<long>(kMaxReplayReach)) +
                              " m from it (float precision within 1 cm)");
}

}  // namespace

void requireReplayable(const planner::Scenario& sc, const planner::Trajectory& trajectory) {
  // The same measure as the replay's extent: the workspace's half diagonal
  // (over its widest side), and per obstacle its vertex centroid's distance
  // plus its bounding radius. stableNorm: no overflow to infinity at 1e300.
  const planner::VecX centre = (sc.workspace.min + sc.workspace.max) * 0.5;
  auto check = [](double reach, const std::string& field) {
    if (!(reach <= kMaxReplayReach)) refuse(field, reach);  // !(<=): NaN too
  };
  check((sc.workspace.max - centre).cwiseAbs().maxCoeff() * std::sqrt(2.0), "workspace");
  for (std::size_t j = 0; j < sc.obstacles.size(); ++j) {
    const planner::Obstacle& ob = sc.obstacles[j];
    const std::string field = "obstacles[" + std::to_string(j) + "]";
    planner::VecX c = planner::VecX::Zero(sc.dim());
    for (const planner::VecX& v : ob.body.vertices()) c += v / static_cast<double>(ob.body.vertices().size());
    double radius = 0.0;
    for (const planner::VecX& v : ob.body.vertices()) radius = std::max(radius, (v - c).stableNorm());
    check(radius, field);
    // Each span's start and, when it ends, its end: the extremes of a
    // linear motion. An obstacle moving for ever is checked by the replay
    // itself, up to the time the replay ends.
    for (const planner::MotionSpan& s : ob.spans()) {
      check((c + s.offset_t0 - centre).stableNorm() + radius, field);
      if (std::isfinite(s.t1)) check((c + s.offset_t0 + s.velocity * (s.t1 - s.t0) - centre).stableNorm() + radius, field);
    }
  }
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    check((trajectory[i].x - centre).stableNorm(), "trajectory[" + std::to_string(i) + "]");
  }
}

void requireReplayReach(double extent) {
  if (!(extent <= kMaxReplayReach)) refuse("a body during the replay", extent);
}

}  // namespace stplan::sim
