#include "kinematic_checks.h"

#include <cmath>
#include <sstream>

namespace stplan::sim::internal {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

bool checkKinematics(const planner::Scenario& sc, const planner::Trajectory& tr, ReplayReport& r) {
  const planner::Robot& robot = sc.robot;
  bool monotone = true;
  r.time_ok = std::abs(tr.front().t - robot.start_time) <= 1e-9;
  if (!r.time_ok) {
    r.problems.push_back("trajectory[0]: starts at t = " + num(tr.front().t) + ", not at robot.start_time = " +
                         num(robot.start_time));
  }
  r.speed_ok = true;
  r.workspace_ok = true;
  for (std::size_t i = 0; i < tr.size(); ++i) {
    if (tr[i].x.size() != 2) throw std::invalid_argument("trajectory[" + std::to_string(i) + "]: needs 2 coordinates");
    if (r.workspace_ok && !sc.workspace.contains(tr[i].x, kEndpointTolerance)) {
      r.workspace_ok = false;
      r.problems.push_back("trajectory[" + std::to_string(i) + "]: outside the workspace");
    }
    if (i == 0) continue;
    const double dt = tr[i].t - tr[i - 1].t;
    if (dt < 0.0) {
      if (monotone) r.problems.push_back("trajectory[" + std::to_string(i) + "]: time runs backwards");
      monotone = false;
      r.time_ok = false;
      continue;
    }
    const planner::VecX dx = tr[i].x - tr[i - 1].x;
    const double step = robot.speed_norm == planner::SpeedNorm::kInf ? dx.cwiseAbs().maxCoeff() : dx.norm();
    if (r.speed_ok && step > robot.vmax * dt * (1.0 + kSpeedTolerance) + 1e-12) {
      r.speed_ok = false;
      r.problems.push_back("trajectory[" + std::to_string(i) + "]: speed " +
                           (dt > 0.0 ? num(step / dt) + " m/s" : std::string("infinite")) +
                           " exceeds vmax " + num(robot.vmax));
    }
  }
  if (sc.horizon && tr.back().t > *sc.horizon + 1e-9) {
    r.time_ok = false;
    r.problems.push_back("trajectory: arrives at t = " + num(tr.back().t) + " after the horizon " +
                         num(*sc.horizon));
  }
  r.starts_at_start = (tr.front().x - robot.start).norm() <= kEndpointTolerance;
  if (!r.starts_at_start) r.problems.push_back("trajectory[0]: not at robot.start");
  r.reaches_goal = (tr.back().x - robot.goal).norm() <= kEndpointTolerance;
  if (!r.reaches_goal) r.problems.push_back("trajectory: last row is not at robot.goal");
  r.objective_ok = true;
  if (sc.objective.type == planner::ObjectiveType::kFixedTime && sc.objective.final_time &&
      std::abs(tr.back().t - *sc.objective.final_time) > kEndpointTolerance) {
    r.objective_ok = false;
    r.problems.push_back("trajectory: arrives at t = " + num(tr.back().t) + ", objective.final_time is " +
                         num(*sc.objective.final_time));
  }
  return monotone;
}

}  // namespace stplan::sim::internal
