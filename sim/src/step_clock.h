// Step times of the replay: every waypoint time and every obstacle motion
// switch is a step time (so robot and obstacles move linearly within each
// step), and no step is longer than dt.
#pragma once

#include <vector>

#include "obstacle_shape.h"
#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"

namespace stplan::sim::internal {

/// When the replay may stop, s: see ReplayReport::t_end. `reach` is how far
/// (m) beyond an obstacle's bounding disc the robot could still be touched
/// (sensor radius + skin + kReachMargin).
double replayEndTime(const planner::Scenario& scenario, const std::vector<ObstacleShape>& shapes,
                     const planner::Trajectory& trajectory, double reach);

class StepClock {
 public:
  /// Steps over [t_begin, t_end]; the event times outside it are ignored.
  StepClock(const planner::Scenario& scenario, const planner::Trajectory& trajectory,
            double t_begin, double t_end, double dt);

  /// Number of step times, the first (t_begin) included.
  long count() const { return count_; }
  /// Step time number k (0 <= k < count()), without accumulated rounding.
  double next();
  bool done() const { return emitted_ == count_; }

 private:
  std::vector<double> events_;   // sorted, unique, first t_begin, last t_end
  std::vector<long> substeps_;   // steps in (events_[i], events_[i+1]]
  long count_ = 0;
  long emitted_ = 0;
  std::size_t interval_ = 0;
  long sub_ = 0;
};

}  // namespace stplan::sim::internal
