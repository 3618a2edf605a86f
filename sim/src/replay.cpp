// The replay loop: place every body at its analytic pose, let Box2D update
// its contacts, measure the clearance of the obstacles that could matter,
// and sweep the step intervals the sensor cannot see into.
#include "stplan/sim/replay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

// One replay: the Box2D world, the obstacles' states and the report it fills.
class Replay {
 public:
  Replay(const planner::Scenario& sc, const planner::Trajectory& tr, const ReplayOptions& opt,
         const std::function<void(const StepView&)>& on_step)
      : sc_(sc), tr_(tr), opt_(opt), on_step_(on_step), radius_(sc.robot.radius), robot_{&tr} {}

  ReplayReport run() {
    r_.dt = opt_.dt;
    r_.sensor_radius = radius_ > 0.0 ? radius_ : kPointRobotSensorRadius;
    if (!checkKinematics()) return r_;
    setUp();
    double t_prev = r_.t_begin;
    while (!clock_->done()) {
      if (opt_.should_stop && r_.steps % 256 == 0 && opt_.should_stop()) {
        r_.stopped = true;
        r_.problems.push_back("replay stopped at t = " + planner::formatNumber(t_prev) + " s, before its end");
        return r_;
      }
      const double t = clock_->next();
      const bool first = r_.steps == 0;
      robot_.advanceTo(t_prev);
      const VecX robot_pos = robot_.at(t);
      const VecX robot_a = first ? robot_pos : robot_.at(t_prev);  // start of this interval on its segment
      placeBodies(t, t_prev, robot_pos, first);
      for (const internal::SensorEvent& e : world_->step()) {
        record(t, e.obstacle, robot_pos, e.begin, ContactSource::kSensor);
      }
      ++r_.steps;
      for (std::size_t j = 0; j < obs_.size(); ++j) measure(j, t, t_prev, robot_a, robot_pos, first);
      if (on_step_) show(t, robot_pos);
      t_prev = t;
    }
    finish();
    return r_;
  }

 private:
  // The checks that need no world (planner::checkKinematics); false when
  // the trajectory cannot be replayed.
  bool checkKinematics() {
    for (std::size_t i = 0; i < tr_.size(); ++i) {
      if (tr_[i].x.size() != 2) {
        throw std::invalid_argument("trajectory[" + std::to_string(i) + "]: needs 2 coordinates");
      }
    }
    planner::KinematicChecks k = planner::checkKinematics(sc_, tr_);
    const bool monotone = k.monotone;
    planner::fillKinematics(std::move(k), r_);
    if (!monotone) r_.problems.push_back("trajectory: not replayed (time runs backwards)");
    return monotone;
  }

  // The shapes, the step clock, the float band, the world and the
  // obstacles' speed bounds.
  void setUp() {
    for (const planner::Obstacle& ob : sc_.obstacles) shapes_.push_back(internal::makeObstacleShape(ob.body));
    // Distance between the robot's centre and an obstacle (without skin) at
    // which the sensor circle touches the fattened polygon.
    touch_distance_ = r_.sensor_radius + kPolygonSkin;
    r_.t_begin = tr_.front().t;
    r_.arrival_t = tr_.back().t;
    r_.t_end = std::max(r_.t_begin, internal::replayEndTime(sc_, shapes_, tr_, touch_distance_ + kReachMargin));
    clock_.emplace(sc_, tr_, r_.t_begin, r_.t_end, opt_.dt);
    if (clock_->count() > opt_.max_steps) {
      throw std::invalid_argument("dt: the replay up to t = " + planner::formatNumber(r_.t_end) + " s would need " +
                                  std::to_string(clock_->count()) + " steps, more than the limit of " +
                                  std::to_string(opt_.max_steps));
    }
    const VecX frame = (sc_.workspace.min + sc_.workspace.max) * 0.5;
    const double extent = frameExtent(sc_, shapes_, frame, r_.t_end);
    requireReplayReach(extent);  // an obstacle moving for ever, by t_end
    r_.band = clearanceBand(radius_, extent);
    // The swept test works in body frames, whose float coordinates are at
    // least as accurate as the world frame's: half the slack is its share.
    sweep_slack_ = 0.5 * r_.band.slack;

    world_.emplace(shapes_, r_.sensor_radius, frame);
    distance_.reserve(shapes_.size());
    for (const internal::ObstacleShape& s : shapes_) distance_.emplace_back(s);

    const double robot_top = topRobotSpeed(tr_);
    obs_.resize(sc_.obstacles.size());
    for (std::size_t j = 0; j < obs_.size(); ++j) {
      obs_[j].spans = sc_.obstacles[j].spans();
      double top = 0.0;
      for (const planner::MotionSpan& s : obs_[j].spans) top = std::max(top, s.velocity.norm());
      obs_[j].speed_bound = robot_top + top;
    }
  }

  void record(double t, int j, const VecX& pos, bool begin, ContactSource src) {
    r_.events.push_back({t, j, sc_.obstacles[j].id, pos, begin, src});
  }

  // The robot and every obstacle that moves (or comes back) at their
  // analytic poses at t.
  void placeBodies(double t, double t_prev, const VecX& robot_pos, bool first) {
    world_->placeRobot(robot_pos[0], robot_pos[1]);
    for (std::size_t j = 0; j < obs_.size(); ++j) {
      ObstacleState& o = obs_[j];
      o.advanceTo(t_prev);
      o.offset = o.offsetAt(t);
      const bool back = !o.in_world && t >= o.next_check;
      if (first || back || (o.in_world && o.moving())) {
        const VecX p = shapes_[j].origin + o.offset;
        world_->placeObstacle(static_cast<int>(j), p[0], p[1]);
      }
      if (back) {
        world_->setInWorld(static_cast<int>(j), true);
        o.in_world = true;
      }
      r_.obstacle_steps += o.in_world ? 1 : 0;
    }
  }

  // Obstacle j's clearance at t (when it could matter), the sweep of the
  // step interval, and when to look again.
  void measure(std::size_t j, double t, double t_prev, const VecX& robot_a, const VecX& robot_pos, bool first) {
    ObstacleState& o = obs_[j];
    const bool touching = world_->touching(static_cast<int>(j));
    if (touching && t >= r_.arrival_t) in_contact_at_goal_ = true;
    if (t < o.next_check && !touching) {
      o.distance_prev = std::numeric_limits<double>::quiet_NaN();
      o.touching_prev = touching;
      return;
    }
    const VecX q = robot_pos - shapes_[j].origin - o.offset;  // body frame
    const double d = distance_[j](q[0], q[1]);
    if (d - radius_ < r_.min_clearance) {
      r_.min_clearance = d - radius_;
      r_.min_clearance_t = t;
    }
    if (opt_.sweep && !first && !touching && !o.touching_prev) sweep(j, t, t_prev, robot_a, robot_pos, q, d);
    // Until next_check the distance cannot fall below `floor`, so neither
    // the minimum clearance nor a contact (the sensor's float rounding
    // included) can come from this obstacle.
    const double floor = std::max(touch_distance_ + r_.band.slack, r_.min_clearance + radius_);
    o.next_check = d <= floor ? t : o.speed_bound > 0.0 ? t + (d - floor) / o.speed_bound : planner::kForever;
    o.distance_prev = d;
    o.touching_prev = touching;
    if (opt_.cull && !touching && o.next_check > t + kCullSteps * opt_.dt) {
      world_->setInWorld(static_cast<int>(j), false);
      o.in_world = false;
    }
  }

  // Neither end of the step touches obstacle j: look for a contact in between.
  void sweep(std::size_t j, double t, double t_prev, const VecX& robot_a, const VecX& robot_pos, const VecX& q,
             double d) {
    const ObstacleState& o = obs_[j];
    const VecX qa = robot_a - shapes_[j].origin - o.offsetAt(t_prev);
    internal::SweepInput in;
    in.t_a = t_prev;
    in.t_b = t;
    in.qa[0] = qa[0], in.qa[1] = qa[1];
    in.qb[0] = q[0], in.qb[1] = q[1];
    in.d_a = std::isnan(o.distance_prev) ? distance_[j](qa[0], qa[1]) : o.distance_prev;
    in.d_b = d;
    in.threshold = touch_distance_;
    in.slack = sweep_slack_;
    ++r_.sweeps;
    const internal::SweepResult hit = internal::sweepInterval(distance_[j], in);
    if (hit.min_distance - radius_ < r_.min_clearance) {
      // The sweep saw a closer approach than the steps: report it too.
      r_.min_clearance = hit.min_distance - radius_;
      r_.min_clearance_t = hit.t_min;
    }
    if (!hit.hit) return;
    auto pos_at = [&](double s) { return VecX(robot_a + (robot_pos - robot_a) * ((s - t_prev) / (t - t_prev))); };
    record(hit.t_enter, static_cast<int>(j), pos_at(hit.t_enter), true, ContactSource::kSweep);
    record(hit.t_exit, static_cast<int>(j), pos_at(hit.t_exit), false, ContactSource::kSweep);
    ++r_.sweep_contacts;
    if (hit.t_exit >= r_.arrival_t) in_contact_at_goal_ = true;
  }

  void show(double t, const VecX& robot_pos) {
    view_.t = t;
    view_.robot = robot_pos;
    view_.offsets.resize(obs_.size());
    view_.box2d_offsets.resize(obs_.size());
    view_.in_world.resize(obs_.size());
    for (std::size_t j = 0; j < obs_.size(); ++j) {
      view_.in_world[j] = obs_[j].in_world;
      view_.offsets[j] = obs_[j].offset;
      VecX held(2);
      world_->obstaclePosition(static_cast<int>(j), held[0], held[1]);
      view_.box2d_offsets[j] = held - shapes_[j].origin;
    }
    on_step_(view_);
  }

  // The contacts in time order and the verdicts.
  void finish() {
    r_.distance_queries = 0;
    for (const internal::PointDistance& d : distance_) r_.distance_queries += d.queries();
    std::stable_sort(r_.events.begin(), r_.events.end(),
                     [](const ContactEvent& a, const ContactEvent& b) { return a.t < b.t; });
    for (const ContactEvent& e : r_.events) {
      if (!e.begin) continue;
      r_.contacts.push_back(e);
      r_.problems.push_back(describe(e));
    }
    r_.collision_free = r_.contacts.empty();
    r_.safe_at_goal = !in_contact_at_goal_;
    if (!r_.safe_at_goal) r_.problems.push_back("an obstacle touches the robot while it rests at the goal");
    r_.valid = r_.collision_free && r_.speed_ok && r_.time_ok && r_.workspace_ok && r_.starts_at_start &&
               r_.reaches_goal && r_.objective_ok;
  }

  const planner::Scenario& sc_;
  const planner::Trajectory& tr_;
  const ReplayOptions& opt_;
  const std::function<void(const StepView&)>& on_step_;
  const double radius_;
  ReplayReport r_;
  std::vector<internal::ObstacleShape> shapes_;
  double touch_distance_ = 0.0;
  double sweep_slack_ = 0.0;
  std::optional<internal::StepClock> clock_;
  std::optional<internal::ReplayWorld> world_;
  std::vector<internal::PointDistance> distance_;
  std::vector<ObstacleState> obs_;
  RobotCursor robot_;
  bool in_contact_at_goal_ = false;
  StepView view_;
};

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
  return Replay(sc, tr, opt, on_step).run();
}

}  // namespace stplan::sim
