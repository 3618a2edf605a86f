#include "stplan/planner/checker.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "geometry/geometry_internal.h"
#include "geometry/segment_distance.h"

namespace stplan::planner {

namespace {

/// One straight piece of the robot's motion; the last one is the rest at the
/// goal, which lasts for ever.
struct RobotSegment {
  double t_a, t_b;  // t_b may be kForever
  VecX p_a, u;      // position at t_a and velocity (dt > 0)
  VecX p_b;         // end position (used when t_a == t_b)
  bool resting;
};

std::vector<RobotSegment> robotSegments(const Trajectory& tr) {
  std::vector<RobotSegment> segs;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    const double dt = tr[i].t - tr[i - 1].t;
    if (dt < 0.0) continue;  // reported as a time problem
    const VecX dx = tr[i].x - tr[i - 1].x;
    segs.push_back({tr[i - 1].t, tr[i].t, tr[i - 1].x, dt > 0.0 ? VecX(dx / dt) : VecX(dx * 0.0),
                    tr[i].x, false});
  }
  const VecX& end = tr.back().x;
  segs.push_back({tr.back().t, kForever, end, VecX::Zero(end.size()), end, true});
  return segs;
}

}  // namespace

std::string formatNumber(double value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

KinematicChecks checkKinematics(const Scenario& sc, const Trajectory& tr, const CheckOptions& opt) {
  const Robot& robot = sc.robot;
  KinematicChecks r;
  if (std::abs(tr.front().t - robot.start_time) > 1e-9) {
    r.time_ok = false;
    r.problems.push_back("trajectory[0]: starts at t = " + formatNumber(tr.front().t) +
                         ", not at robot.start_time = " + formatNumber(robot.start_time));
  }
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (!sc.workspace.contains(tr[i].x, opt.endpoint_tolerance)) {
      if (r.workspace_ok) r.problems.push_back("trajectory[" + std::to_string(i) + "]: outside the workspace");
      r.workspace_ok = false;
    }
    if (i == 0) continue;
    const double dt = tr[i].t - tr[i - 1].t;
    if (dt < 0.0) {
      if (r.monotone) r.problems.push_back("trajectory[" + std::to_string(i) + "]: time runs backwards");
      r.monotone = r.time_ok = false;
      continue;
    }
    const VecX dx = tr[i].x - tr[i - 1].x;
    const double step = robot.speed_norm == SpeedNorm::kInf ? dx.cwiseAbs().maxCoeff() : dx.norm();
    if (step > robot.vmax * dt * (1.0 + opt.speed_tolerance) + 1e-12) {
      if (r.speed_ok) {
        r.problems.push_back("trajectory[" + std::to_string(i) + "]: speed " +
                             (dt > 0.0 ? formatNumber(step / dt) + " m/s" : std::string("infinite")) + " exceeds vmax " +
                             formatNumber(robot.vmax));
      }
      r.speed_ok = false;
    }
  }
  const double arrival = tr.back().t;
  if (sc.horizon && arrival > *sc.horizon + 1e-9) {
    r.time_ok = false;
    r.problems.push_back("trajectory: arrives at t = " + formatNumber(arrival) + " after the horizon " + formatNumber(*sc.horizon));
  }
  r.starts_at_start = (tr.front().x - robot.start).norm() <= opt.endpoint_tolerance;
  if (!r.starts_at_start) r.problems.push_back("trajectory[0]: not at robot.start");
  r.reaches_goal = (tr.back().x - robot.goal).norm() <= opt.endpoint_tolerance;
  if (!r.reaches_goal) r.problems.push_back("trajectory: last row is not at robot.goal");
  if (sc.objective.type == ObjectiveType::kFixedTime && sc.objective.final_time &&
      std::abs(arrival - *sc.objective.final_time) > opt.endpoint_tolerance) {
    r.objective_ok = false;
    r.problems.push_back("trajectory: arrives at t = " + formatNumber(arrival) + ", objective.final_time is " +
                         formatNumber(*sc.objective.final_time));
  }
  return r;
}

CheckReport checkTrajectory(const Scenario& sc, const Trajectory& tr, const CheckOptions& opt) {
  CheckReport r;
  if (tr.empty()) {
    r.problems.push_back("trajectory: empty");
    return r;
  }
  fillKinematics(checkKinematics(sc, tr, opt), r);

  const double radius = sc.robot.radius;
  const double threshold = radius - opt.tolerance;
  const std::vector<RobotSegment> segs = robotSegments(tr);
  r.collision_free = true;
  r.safe_at_goal = true;
  for (std::size_t j = 0; j < sc.obstacles.size(); ++j) {
    const Obstacle& ob = sc.obstacles[j];
    const VecX center = ob.body.centroid();
    const double bound_r = ob.body.boundingRadius();
    double last_exit = -kInfinity;  // end of this obstacle's latest contact
    for (const RobotSegment& seg : segs) {
      for (const MotionSpan& span : ob.spans()) {
        const bool instant = seg.t_b == seg.t_a;
        double lo, hi;
        if (instant) {
          if (!(span.t0 <= seg.t_a && (seg.t_a < span.t1 || span.t1 == kForever))) continue;
          lo = hi = seg.t_a;
        } else {
          lo = std::max(seg.t_a, span.t0);
          hi = std::min(seg.t_b, span.t1);
          if (lo >= hi) continue;  // an instant: the neighbouring span covers it
        }
        // Relative motion of the robot in the body's frame: q(s) = q0 + s w.
        const VecX p_lo = seg.p_a + seg.u * (lo - seg.t_a);
        const VecX q0 = p_lo - (span.offset_t0 + span.velocity * (lo - span.t0));
        VecX w;
        double s_end;
        if (instant) {
          w = seg.p_b - seg.p_a;
          s_end = 1.0;
        } else {
          w = seg.u - span.velocity;
          s_end = hi - lo;
          if (!std::isfinite(s_end)) {
            // Moving apart for ever: past this s the body is out of reach.
            const double speed = w.norm();
            s_end = speed > 0.0 ? ((q0 - center).norm() + 2.0 * bound_r + radius + 1.0) / speed : 0.0;
          }
        }
        ++r.intervals;
        const double lower_bound =
            internal::pointSegmentDistance(center, q0, q0 + s_end * w) - bound_r - radius;
        if (lower_bound > 0.0 && lower_bound >= r.min_clearance) continue;
        const internal::LinearSweep sw = internal::sweepLinear(ob.body, q0, w, s_end, threshold, radius);
        auto time_of = [&](double s) { return instant ? lo : lo + s; };
        const double clearance = sw.min_distance - radius;
        if (clearance < r.min_clearance) {
          r.min_clearance = clearance;
          r.min_clearance_t = time_of(sw.s_min);
        }
        if (!sw.overlaps) continue;
        const double t_enter = time_of(sw.s_enter);
        const double t_exit = time_of(sw.s_exit);
        const double depth = radius - sw.min_distance;
        if (seg.resting) r.safe_at_goal = false;
        r.collision_free = false;
        if (t_enter <= last_exit + 1e-12 && !r.contacts.empty()) {
          // The same contact goes on across a segment or piece boundary.
          for (auto it = r.contacts.rbegin(); it != r.contacts.rend(); ++it) {
            if (it->obstacle == static_cast<int>(j)) {
              it->depth = std::max(it->depth, depth);
              break;
            }
          }
        } else {
          const VecX pos = instant ? VecX(seg.p_a + sw.s_enter * w) : VecX(p_lo + seg.u * sw.s_enter);
          r.contacts.push_back({t_enter, static_cast<int>(j), ob.id, pos, depth});
        }
        last_exit = std::max(last_exit, t_exit);
      }
    }
  }
  std::stable_sort(r.contacts.begin(), r.contacts.end(),
                   [](const Contact& a, const Contact& b) { return a.t < b.t; });
  for (const Contact& c : r.contacts) {
    r.problems.push_back("collision with obstacle " + c.id + " at t = " + formatNumber(c.t) +
                         " (depth " + formatNumber(c.depth) + " m)");
  }
  if (!r.safe_at_goal) r.problems.push_back("an obstacle hits the robot while it rests at the goal");
  r.valid = r.collision_free && r.speed_ok && r.time_ok && r.workspace_ok && r.starts_at_start &&
            r.reaches_goal && r.objective_ok;
  return r;
}

}  // namespace stplan::planner
