#include "step_clock.h"

#include <algorithm>
#include <cmath>

namespace stplan::sim::internal {

double replayEndTime(const planner::Scenario& sc, const std::vector<ObstacleShape>& shapes,
                     const planner::Trajectory& tr, double reach) {
  double t_end = tr.back().t;
  const planner::VecX& rest = tr.back().x;
  for (std::size_t j = 0; j < sc.obstacles.size(); ++j) {
    const planner::Obstacle& ob = sc.obstacles[j];
    const std::vector<planner::MotionSpan> spans = ob.spans();
    const planner::MotionSpan& last = spans.back();
    const double v2 = last.velocity.squaredNorm();
    if (std::isfinite(last.t1) || v2 == 0.0) {
      t_end = std::max(t_end, ob.restTime());  // at rest from then on: the final state is stepped
      continue;
    }
    // Moves for ever: stop once its bounding disc has passed the closest
    // approach to the resting robot and is `reach` beyond it.
    const double rho = shapes[j].bounding_radius + reach;
    const planner::VecX c0 = shapes[j].origin + last.offset_t0 - rest;  // centre relative to the robot at last.t0
    const double s_closest = std::max(0.0, -c0.dot(last.velocity) / v2);
    const planner::VecX p = c0 + last.velocity * s_closest;
    double s_out = 0.0;
    if (p.squaredNorm() < rho * rho) {
      const double pv = p.dot(last.velocity);  // >= 0 past the closest approach
      s_out = (-pv + std::sqrt(pv * pv - v2 * (p.squaredNorm() - rho * rho))) / v2;
    }
    t_end = std::max(t_end, last.t0 + s_closest + s_out);
  }
  return t_end;
}

StepClock::StepClock(const planner::Scenario& sc, const planner::Trajectory& tr, double t_begin,
                     double t_end, double dt) {
  events_.push_back(t_begin);
  events_.push_back(t_end);
  for (const planner::Waypoint& w : tr) events_.push_back(w.t);
  for (const planner::Obstacle& ob : sc.obstacles) {
    for (const planner::MotionSpan& span : ob.spans()) events_.push_back(span.t0);
  }
  std::sort(events_.begin(), events_.end());
  events_.erase(std::unique(events_.begin(), events_.end()), events_.end());
  events_.erase(std::remove_if(events_.begin(), events_.end(),
                               [&](double t) { return t < t_begin || t > t_end; }),
                events_.end());
  count_ = 1;
  for (std::size_t i = 0; i + 1 < events_.size(); ++i) {
    // The 1e-9 keeps a gap of exactly k * dt from rounding up to k + 1 steps.
    const double n = std::ceil((events_[i + 1] - events_[i]) / dt * (1.0 - 1e-9));
    // Saturates far beyond any step limit instead of overflowing.
    const long steps = std::max(1L, static_cast<long>(std::min(n, 1e15)));
    substeps_.push_back(steps);
    count_ = std::min(count_ + steps, 1'000'000'000'000'000L);
  }
}

double StepClock::next() {
  if (emitted_++ == 0) return events_.front();
  if (sub_ == substeps_[interval_]) {
    ++interval_;
    sub_ = 0;
  }
  ++sub_;
  const double a = events_[interval_], b = events_[interval_ + 1];
  if (sub_ == substeps_[interval_]) return b;  // lands exactly on the event
  return a + (b - a) * (static_cast<double>(sub_) / static_cast<double>(substeps_[interval_]));
}

}  // namespace stplan::sim::internal
