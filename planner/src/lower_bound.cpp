#include "lower_bound.h"

#include <algorithm>

#include "search/static_bound.h"
#include "stplan/planner/checker.h"
#include "stplan/planner/spacetime.h"

namespace stplan::planner::internal {

namespace {

// Bisection stops once the bracket is this narrow (s); the bound is the
// bracket's lower end, a time at which resting at the goal is known unsafe.
constexpr double kBisectionWidth = 1e-9;
constexpr int kMaxBisections = 80;

}  // namespace

double freeSpaceLowerBound(const Scenario& sc) {
  const Robot& robot = sc.robot;
  const VecX dx = robot.goal - robot.start;
  const double dist = robot.speed_norm == SpeedNorm::kInf ? dx.cwiseAbs().maxCoeff() : dx.norm();
  // The checker lets a plan exceed vmax by its relative speed tolerance, so a
  // valid plan may arrive that much before dist / vmax (and the LP's own
  // arrival can round an ulp below it): the bound allows for both.
  const double t_free = robot.start_time + dist / (robot.vmax * (1.0 + CheckOptions{}.speed_tolerance));

  // Only obstacles whose conservatively grown space-time pieces ever cover
  // the goal can make resting there unsafe (the grown polytopes hold body +
  // disc, so nothing else can come within the checker's band). This keeps
  // the bisection cheap among hundreds of obstacles.
  Scenario rest = sc;
  rest.obstacles.clear();
  Scenario one = rest;
  double t_hi = t_free;  // resting from t_hi on is safe (checked below)
  for (const Obstacle& ob : sc.obstacles) {
    one.obstacles.assign(1, ob);
    const auto cover = coverIntervals(one, robot.goal, robot.radius + robot.safety_margin + 1e-6, 0.0);
    if (cover.empty()) continue;
    rest.obstacles.push_back(ob);
    t_hi = std::max(t_hi, cover.back().second);
  }
  if (rest.obstacles.empty() || t_hi == kForever) return t_free;  // kForever: no plan at all

  // The robot resting at the goal from time t: a one-row trajectory whose
  // start is moved there (the checker's start/time checks are irrelevant).
  auto safeFrom = [&](double t) {
    Scenario s = rest;
    s.robot.start = robot.goal;
    s.robot.start_time = t;
    s.horizon.reset();
    const CheckReport r = checkTrajectory(s, Trajectory{Waypoint{t, robot.goal}});
    return r.collision_free;
  };
  if (safeFrom(t_free)) return t_free;  // safe from t_free on: the distance term decides
  double lo = t_free;                   // unsafe
  double hi = t_hi;
  if (!safeFrom(hi)) return hi;  // cannot happen (hi is past every cover); stay valid anyway
  for (int i = 0; i < kMaxBisections && hi - lo > kBisectionWidth; ++i) {
    const double mid = 0.5 * (lo + hi);
    (safeFrom(mid) ? hi : lo) = mid;
  }
  return lo;
}

double arrivalLowerBound(const Scenario& sc) {
  const double free_space = freeSpaceLowerBound(sc);
  return std::max(free_space, staticArrivalBound(sc).value_or(free_space));
}

}  // namespace stplan::planner::internal
