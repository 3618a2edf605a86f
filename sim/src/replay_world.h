// The Box2D world of a replay: one kinematic body per obstacle (its convex
// pieces as fixtures) and the robot, a dynamic body with a circle sensor.
//
// Box2D 2.4 creates contacts only when one of the two bodies is dynamic
// (b2Body::ShouldCollide), so a kinematic robot would never touch a
// kinematic obstacle: the robot is dynamic, never sleeps, and has its pose
// set every step like the obstacles.
//
// Every pose is prescribed, so the world is advanced with Step(0): that runs
// the broad phase and the contact update (where BeginContact/EndContact
// fire, from b2TestOverlap at the poses just set) and skips the integrator,
// which could only add float drift to poses that are already exact.
#pragma once

#include <memory>
#include <vector>

#include <box2d/box2d.h>

#include "obstacle_shape.h"

namespace stplan::sim::internal {

/// A change of an obstacle's touching state during one Step.
struct SensorEvent {
  int obstacle = 0;
  bool begin = true;
};

class ReplayWorld {
 public:
  /// `frame` is the world point (m) that becomes Box2D's origin; positions
  /// are given and returned in world coordinates (double).
  ReplayWorld(const std::vector<ObstacleShape>& shapes, double sensor_radius, const planner::VecX& frame);
  ~ReplayWorld();
  ReplayWorld(const ReplayWorld&) = delete;
  ReplayWorld& operator=(const ReplayWorld&) = delete;

  /// Places obstacle j's body frame origin at `world` (its shape origin
  /// plus its offset), m.
  void placeObstacle(int j, double wx, double wy);
  void placeRobot(double wx, double wy);
  /// Takes obstacle j out of the world (its proxies and contacts go) or
  /// puts it back. Only for a body that is not touching the sensor.
  void setInWorld(int j, bool in_world);
  /// Box2D's contact update at the poses placed; returns the touching
  /// changes (an obstacle touches while any of its fixtures does).
  const std::vector<SensorEvent>& step();

  bool touching(int j) const { return touch_count_[j] > 0; }
  /// Where Box2D holds obstacle j's body origin, in world coordinates, m.
  void obstaclePosition(int j, double& wx, double& wy) const;

 private:
  class Listener;
  double fx_, fy_;  // frame origin
  std::unique_ptr<b2World> world_;
  std::unique_ptr<Listener> listener_;
  b2Body* robot_ = nullptr;
  std::vector<b2Body*> obstacles_;
  std::vector<int> touch_count_;
  std::vector<SensorEvent> events_;
};

}  // namespace stplan::sim::internal
