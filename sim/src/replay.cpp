// The replay loop: place every body at its analytic pose, let Box2D update
// its contacts, measure the clearance of the obstacles that could matter,
// and sweep the step intervals the sensor cannot see into.
#include "stplan/sim/replay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "obstacle_shape.h"
#include "point_distance.h"
#include "replay_world.h"
#include "step_clock.h"
#include "stplan/planner/checker.h"
#include "stplan/sim/verification.h"
#include "sweep.h"

namespace stplan::sim {

using planner::VecX;

const char* toString(ContactSource source) { return source == ContactSource::kSweep ? "sweep" : "sensor"; }

ClearanceBand clearanceBand(double robot_radius, double extent) {
  static_assert(kPolygonSkin - b2_polygonRadius < 1e-9 && b2_polygonRadius - kPolygonSkin < 1e-9,
                "kPolygonSkin must be Box2D's b2_polygonRadius");
  ClearanceBand band;
  // The sensor circle is the robot's disc, or a small circle for a point.
  band.threshold = robot_radius > 0.0 ? kPolygonSkin : kPolygonSkin + kPointRobotSensorRadius;
  // b2TestOverlap counts distances below 10 FLT_EPSILON as touching, and
  // float poses are off by half an ulp of the coordinates; the factor 16
  // covers both bodies, the vertices and GJK's arithmetic.
  band.slack = 2e-6 + 16.0 * std::ldexp(1.0, -24) * extent;
  band.lower = -planner::CheckOptions{}.tolerance;
  band.upper = band.threshold + band.slack;
  return band;
}

namespace {

// An obstacle is culled only when it is out of reach for this many steps
// (taking it out and back costs about as much as a few steps in the world).
constexpr double kCullSteps = 10.0;

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// The robot's motion during one step interval: linear on one trajectory
/// segment (a resting "segment" after the arrival).
struct RobotCursor {
  const planner::Trajectory* tr;
  std::size_t seg = 0;  // segment from row seg to row seg + 1; tr->size() - 1 once resting

  /// Position at t on the segment that holds (t_prev, t]; call with
  /// non-decreasing t_prev.
  void advanceTo(double t_prev) {
    while (seg + 1 < tr->size() && (*tr)[seg + 1].t <= t_prev) ++seg;
  }
  VecX at(double t) const {
    if (seg + 1 >= tr->size()) return tr->back().x;
    const planner::Waypoint& a = (*tr)[seg];
    const planner::Waypoint& b = (*tr)[seg + 1];
    const double h = b.t - a.t;
    if (h <= 0.0) return b.x;
    return a.x + (b.x - a.x) * ((t - a.t) / h);
  }
};

/// Per obstacle: its span cursor and what the last steps learnt.
struct ObstacleState {
  std::vector<planner::MotionSpan> spans;
  std::size_t span = 0;
  VecX offset;                 // translation at the current step (double, analytic)
  double distance_prev = std::numeric_limits<double>::quiet_NaN();  // at the previous step, if measured
  double next_check = 0.0;     // s: no need to measure before this
  double speed_bound = 0.0;    // m/s: robot's top speed + this obstacle's
  bool touching_prev = false;
  bool in_world = true;        // not culled from the Box2D world

  void advanceTo(double t_prev) {
    while (span + 1 < spans.size() && spans[span].t1 <= t_prev) ++span;
  }
  VecX offsetAt(double t) const {
    const planner::MotionSpan& s = spans[span];
    return s.offset_t0 + s.velocity * (t - s.t0);
  }
  bool moving() const { return !spans[span].velocity.isZero(0.0); }
};

double topRobotSpeed(const planner::Trajectory& tr) {
  double top = 0.0;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double h = tr[i].t - tr[i - 1].t;
    if (h > 0.0) top = std::max(top, (tr[i].x - tr[i - 1].x).norm() / h);
  }
  return top;
}

/// Farthest any body gets from the Box2D origin over the replay, m.
double frameExtent(const planner::Scenario& sc, const std::vector<internal::ObstacleShape>& shapes,
                   const VecX& frame, double t_end) {
  double extent = (sc.workspace.max - frame).cwiseAbs().maxCoeff() * std::sqrt(2.0);
  for (std::size_t j = 0; j < shapes.size(); ++j) {
    const planner::Obstacle& ob = sc.obstacles[j];
    for (const planner::MotionSpan& s : ob.spans()) {
      const double t1 = std::min(s.t1, t_end);
      for (double t : {s.t0, t1}) {
        if (t > t_end) continue;
        const VecX p = shapes[j].origin + s.offset_t0 + s.velocity * (t - s.t0) - frame;
        extent = std::max(extent, p.norm() + shapes[j].bounding_radius);
      }
    }
  }
  return extent;
}

}  // namespace

ReplayReport replayTrajectory(const planner::Scenario& sc, const planner::Trajectory& tr,
                              const ReplayOptions& opt, const std::function<void(const StepView&)>& on_step) {
  if (sc.dim() != 2) {
    throw std::invalid_argument("workspace.min: the Box2D replay needs a 2D scenario, this one has " +
                                std::to_string(sc.dim()) + " dimensions");
  }
  if (tr.empty()) throw std::invalid_argument("trajectory: empty, nothing to replay");
  if (!(opt.dt > 0.0) || !std::isfinite(opt.dt)) throw std::invalid_argument("dt: must be > 0 and finite");
  requireReplayable(sc, tr);  // before any float reaches Box2D

  ReplayReport r;
  r.dt = opt.dt;
  const double radius = sc.robot.radius;
  r.sensor_radius = radius > 0.0 ? radius : kPointRobotSensorRadius;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr[i].x.size() != 2) throw std::invalid_argument("trajectory[" + std::to_string(i) + "]: needs 2 coordinates");
  }
  planner::KinematicChecks k = planner::checkKinematics(sc, tr);
  r.time_ok = k.time_ok;
  r.speed_ok = k.speed_ok;
  r.workspace_ok = k.workspace_ok;
  r.starts_at_start = k.starts_at_start;
  r.reaches_goal = k.reaches_goal;
  r.objective_ok = k.objective_ok;
  r.problems = std::move(k.problems);
  if (!k.monotone) {
    r.problems.push_back("trajectory: not replayed (time runs backwards)");
    return r;
  }

  std::vector<internal::ObstacleShape> shapes;
  for (const planner::Obstacle& ob : sc.obstacles) shapes.push_back(internal::makeObstacleShape(ob.body));
  // Distance between the robot's centre and an obstacle (without skin) at
  // which the sensor circle touches the fattened polygon.
  const double touch_distance = r.sensor_radius + kPolygonSkin;
  r.t_begin = tr.front().t;
  r.arrival_t = tr.back().t;
  r.t_end = std::max(r.t_begin, internal::replayEndTime(sc, shapes, tr, touch_distance + kReachMargin));
  internal::StepClock clock(sc, tr, r.t_begin, r.t_end, opt.dt);
  if (clock.count() > opt.max_steps) {
    throw std::invalid_argument("dt: the replay up to t = " + num(r.t_end) + " s would need " +
                                std::to_string(clock.count()) + " steps, more than the limit of " +
                                std::to_string(opt.max_steps));
  }
  const VecX frame = (sc.workspace.min + sc.workspace.max) * 0.5;
  const double extent = frameExtent(sc, shapes, frame, r.t_end);
  requireReplayReach(extent);  // an obstacle moving for ever, by t_end
  r.band = clearanceBand(radius, extent);
  // The swept test works in body frames, whose float coordinates are at
  // least as accurate as the world frame's: half the slack is its share.
  const double sweep_slack = 0.5 * r.band.slack;

  internal::ReplayWorld world(shapes, r.sensor_radius, frame);
  std::vector<internal::PointDistance> distance;
  distance.reserve(shapes.size());
  for (const internal::ObstacleShape& s : shapes) distance.emplace_back(s);

  const double robot_top = topRobotSpeed(tr);
  std::vector<ObstacleState> obs(sc.obstacles.size());
  for (std::size_t j = 0; j < obs.size(); ++j) {
    obs[j].spans = sc.obstacles[j].spans();
    double top = 0.0;
    for (const planner::MotionSpan& s : obs[j].spans) top = std::max(top, s.velocity.norm());
    obs[j].speed_bound = robot_top + top;
  }

  RobotCursor robot{&tr};
  bool in_contact_at_goal = false;
  auto record = [&](double t, int j, const VecX& pos, bool begin, ContactSource src) {
    r.events.push_back({t, j, sc.obstacles[j].id, pos, begin, src});
  };

  double t_prev = r.t_begin;
  VecX robot_prev;
  StepView view;
  while (!clock.done()) {
    if (opt.should_stop && r.steps % 256 == 0 && opt.should_stop()) {
      r.stopped = true;
      r.problems.push_back("replay stopped at t = " + num(t_prev) + " s, before its end");
      return r;
    }
    const double t = clock.next();
    const bool first = r.steps == 0;
    robot.advanceTo(t_prev);
    const VecX robot_pos = robot.at(t);
    const VecX robot_a = first ? robot_pos : robot.at(t_prev);  // start of this interval on its segment
    world.placeRobot(robot_pos[0], robot_pos[1]);
    for (std::size_t j = 0; j < obs.size(); ++j) {
      ObstacleState& o = obs[j];
      o.advanceTo(t_prev);
      o.offset = o.offsetAt(t);
      const bool back = !o.in_world && t >= o.next_check;
      if (first || back || (o.in_world && o.moving())) {
        const VecX p = shapes[j].origin + o.offset;
        world.placeObstacle(static_cast<int>(j), p[0], p[1]);
      }
      if (back) {
        world.setInWorld(static_cast<int>(j), true);
        o.in_world = true;
      }
      r.obstacle_steps += o.in_world ? 1 : 0;
    }
    for (const internal::SensorEvent& e : world.step()) {
      record(t, e.obstacle, robot_pos, e.begin, ContactSource::kSensor);
    }
    ++r.steps;

    for (std::size_t j = 0; j < obs.size(); ++j) {
      ObstacleState& o = obs[j];
      const bool touching = world.touching(static_cast<int>(j));
      if (touching && t >= r.arrival_t) in_contact_at_goal = true;
      if (t < o.next_check && !touching) {
        o.distance_prev = std::numeric_limits<double>::quiet_NaN();
        o.touching_prev = touching;
        continue;
      }
      const VecX q = robot_pos - shapes[j].origin - o.offset;  // body frame
      const double d = distance[j](q[0], q[1]);
      if (d - radius < r.min_clearance) {
        r.min_clearance = d - radius;
        r.min_clearance_t = t;
      }
      if (opt.sweep && !first && !touching && !o.touching_prev) {
        // Neither end of the step touches: look for a contact in between.
        const VecX qa = robot_a - shapes[j].origin - o.offsetAt(t_prev);
        internal::SweepInput in;
        in.t_a = t_prev;
        in.t_b = t;
        in.qa[0] = qa[0], in.qa[1] = qa[1];
        in.qb[0] = q[0], in.qb[1] = q[1];
        in.d_a = std::isnan(o.distance_prev) ? distance[j](qa[0], qa[1]) : o.distance_prev;
        in.d_b = d;
        in.threshold = touch_distance;
        in.slack = sweep_slack;
        ++r.sweeps;
        const internal::SweepResult hit = internal::sweepInterval(distance[j], in);
        if (hit.min_distance - radius < r.min_clearance) {
          // The sweep saw a closer approach than the steps: report it too.
          r.min_clearance = hit.min_distance - radius;
          r.min_clearance_t = hit.t_min;
        }
        if (hit.hit) {
          auto pos_at = [&](double s) { return VecX(robot_a + (robot_pos - robot_a) * ((s - t_prev) / (t - t_prev))); };
          record(hit.t_enter, static_cast<int>(j), pos_at(hit.t_enter), true, ContactSource::kSweep);
          record(hit.t_exit, static_cast<int>(j), pos_at(hit.t_exit), false, ContactSource::kSweep);
          ++r.sweep_contacts;
          if (hit.t_exit >= r.arrival_t) in_contact_at_goal = true;
        }
      }
      // Until next_check the distance cannot fall below `floor`, so neither
      // the minimum clearance nor a contact (the sensor's float rounding
      // included) can come from this obstacle.
      const double floor = std::max(touch_distance + r.band.slack, r.min_clearance + radius);
      o.next_check = d <= floor ? t : o.speed_bound > 0.0 ? t + (d - floor) / o.speed_bound : planner::kForever;
      o.distance_prev = d;
      o.touching_prev = touching;
      if (opt.cull && !touching && o.next_check > t + kCullSteps * opt.dt) {
        world.setInWorld(static_cast<int>(j), false);
        o.in_world = false;
      }
    }

    if (on_step) {
      view.t = t;
      view.robot = robot_pos;
      view.offsets.resize(obs.size());
      view.box2d_offsets.resize(obs.size());
      view.in_world.resize(obs.size());
      for (std::size_t j = 0; j < obs.size(); ++j) {
        view.in_world[j] = obs[j].in_world;
        view.offsets[j] = obs[j].offset;
        VecX held(2);
        world.obstaclePosition(static_cast<int>(j), held[0], held[1]);
        view.box2d_offsets[j] = held - shapes[j].origin;
      }
      on_step(view);
    }
    t_prev = t;
  }
  r.distance_queries = 0;
  for (const internal::PointDistance& d : distance) r.distance_queries += d.queries();

  std::stable_sort(r.events.begin(), r.events.end(),
                   [](const ContactEvent& a, const ContactEvent& b) { return a.t < b.t; });
  for (const ContactEvent& e : r.events) {
    if (!e.begin) continue;
    r.contacts.push_back(e);
    r.problems.push_back(describe(e));
  }
  r.collision_free = r.contacts.empty();
  r.safe_at_goal = !in_contact_at_goal;
  if (!r.safe_at_goal) r.problems.push_back("an obstacle touches the robot while it rests at the goal");
  r.valid = r.collision_free && r.speed_ok && r.time_ok && r.workspace_ok && r.starts_at_start && r.reaches_goal &&
            r.objective_ok;
  return r;
}

}  // namespace stplan::sim
