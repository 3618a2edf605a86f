#include "replay_world.h"

namespace stplan::sim::internal {

// Fixture user data: the obstacle index + 1 (0 marks the robot's sensor).
class ReplayWorld::Listener : public b2ContactListener {
 public:
  explicit Listener(ReplayWorld& w) : w_(w) {}
  void BeginContact(b2Contact* c) override { change(c, +1); }
  void EndContact(b2Contact* c) override { change(c, -1); }

 private:
  void change(b2Contact* c, int delta) {
    const uintptr_t a = c->GetFixtureA()->GetUserData().pointer;
    const uintptr_t b = c->GetFixtureB()->GetUserData().pointer;
    const uintptr_t tag = a != 0 ? a : b;
    if (tag == 0 || (a != 0 && b != 0)) return;  // obstacle-obstacle: never created, but be sure
    const int j = static_cast<int>(tag - 1);
    const int before = w_.touch_count_[j];
    w_.touch_count_[j] += delta;
    if (before == 0 && delta > 0) w_.events_.push_back({j, true});
    if (before == 1 && delta < 0) w_.events_.push_back({j, false});
  }
  ReplayWorld& w_;
};

ReplayWorld::ReplayWorld(const std::vector<ObstacleShape>& shapes, double sensor_radius,
                         const planner::VecX& frame)
    : fx_(frame[0]), fy_(frame[1]), world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      listener_(std::make_unique<Listener>(*this)), touch_count_(shapes.size(), 0) {
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(false);  // poses are prescribed; the swept test covers the gaps
  world_->SetContactListener(listener_.get());

  b2BodyDef robot_def;
  robot_def.type = b2_dynamicBody;
  robot_def.allowSleep = false;
  robot_def.fixedRotation = true;
  robot_ = world_->CreateBody(&robot_def);
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(sensor_radius);
  b2FixtureDef sensor;
  sensor.shape = &circle;
  sensor.isSensor = true;
  sensor.density = 0.0f;
  sensor.userData.pointer = 0;
  robot_->CreateFixture(&sensor);

  for (std::size_t j = 0; j < shapes.size(); ++j) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.allowSleep = false;
    def.position.Set(static_cast<float>(shapes[j].origin[0] - fx_), static_cast<float>(shapes[j].origin[1] - fy_));
    b2Body* body = world_->CreateBody(&def);
    for (const b2PolygonShape& piece : shapes[j].pieces) {
      b2FixtureDef fd;
      fd.shape = &piece;
      fd.density = 0.0f;
      fd.userData.pointer = static_cast<uintptr_t>(j + 1);
      body->CreateFixture(&fd);
    }
    obstacles_.push_back(body);
  }
}

ReplayWorld::~ReplayWorld() { world_->SetContactListener(nullptr); }

void ReplayWorld::placeObstacle(int j, double wx, double wy) {
  obstacles_[j]->SetTransform(b2Vec2(static_cast<float>(wx - fx_), static_cast<float>(wy - fy_)), 0.0f);
}

void ReplayWorld::placeRobot(double wx, double wy) {
  robot_->SetTransform(b2Vec2(static_cast<float>(wx - fx_), static_cast<float>(wy - fy_)), 0.0f);
}

void ReplayWorld::setInWorld(int j, bool in_world) {
  if (obstacles_[j]->IsEnabled() == in_world) return;
  obstacles_[j]->SetEnabled(in_world);
}

const std::vector<SensorEvent>& ReplayWorld::step() {
  events_.clear();
  world_->Step(0.0f, 0, 0);
  return events_;
}

void ReplayWorld::obstaclePosition(int j, double& wx, double& wy) const {
  const b2Vec2& p = obstacles_[j]->GetPosition();
  wx = static_cast<double>(p.x) + fx_;
  wy = static_cast<double>(p.y) + fy_;
}

}  // namespace stplan::sim::internal
