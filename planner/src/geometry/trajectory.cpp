#include "stplan/planner/trajectory.h"

namespace stplan::planner {

VecX positionAt(const Trajectory& trajectory, double t) {
  if (t <= trajectory.front().t) return trajectory.front().x;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const Waypoint& a = trajectory[i - 1];
    const Waypoint& b = trajectory[i];
    if (t <= b.t) {
      const double dt = b.t - a.t;
      if (dt <= 0.0) return b.x;
      return a.x + (b.x - a.x) * ((t - a.t) / dt);
    }
  }
  return trajectory.back().x;
}

double pathLength(const Trajectory& trajectory) {
  double length = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    length += (trajectory[i].x - trajectory[i - 1].x).norm();
  }
  return length;
}

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kFailed: return "failed";
  }
  return "failed";
}

}  // namespace stplan::planner
