// How `stplan render` draws plans: the colour of each plan's robot and where
// the motion ends when no end is given. Shared by the CLI and the Python
// package, so that both draw the same pixels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/render/motion.h"
#include "stplan/render/renderer.h"

namespace stplan::render {

/// Plan colours: black, then hues far from the obstacles' palette.
inline Rgba planColor(std::size_t i) {
  static const Rgba kColors[] = {{0, 0, 0, 255}, {110, 110, 110, 255}, {150, 0, 150, 255}, {0, 110, 80, 255}};
  return i < 4 ? kColors[i] : obstacleColor(i + 5);
}

/// Where the motion ends when no plan says: the latest arrival, else the
/// obstacles' last switch, else 10 s.
inline double defaultMotionEnd(const planner::Scenario& s, const std::vector<RobotTrack>& tracks) {
  if (const double end = motionEndTime(tracks); end > 0) return end;
  double end = 0;
  for (const planner::Obstacle& o : s.obstacles) {
    if (std::isfinite(o.restTime())) end = std::max(end, o.restTime());
  }
  return end > 0 ? end : 10.0;
}

}  // namespace stplan::render
