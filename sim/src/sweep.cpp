#include "sweep.h"

#include <algorithm>
#include <cmath>

namespace stplan::sim::internal {

namespace {

// Lower bound of an L-Lipschitz function on [t0, t1] from its end values.
double lipschitzFloor(double t0, double f0, double t1, double f1, double lipschitz) {
  return 0.5 * (f0 + f1 - lipschitz * (t1 - t0));
}

}  // namespace

SweepResult sweepInterval(PointDistance& distance, const SweepInput& in) {
  SweepResult r;
  const double h = in.t_b - in.t_a;
  const double wx = (in.qb[0] - in.qa[0]) / h, wy = (in.qb[1] - in.qa[1]) / h;
  const double speed = std::hypot(wx, wy);  // relative speed, m/s: the Lipschitz constant
  // f(t) = distance - threshold; a hit is f < -slack.
  auto f = [&](double t) {
    const double s = t - in.t_a;
    return distance(in.qa[0] + wx * s, in.qa[1] + wy * s) - in.threshold;
  };
  const double fa = in.d_a - in.threshold, fb = in.d_b - in.threshold;
  const double floor = -in.slack;
  r.min_distance = std::min(in.d_a, in.d_b);
  r.t_min = in.d_a <= in.d_b ? in.t_a : in.t_b;
  if (!(h > 0.0) || lipschitzFloor(in.t_a, fa, in.t_b, fb, speed) >= floor) return r;

  // Golden-section search for the minimum of the convex f; the bracket
  // [l, u] always holds the minimiser, and no sample below the floor has
  // been seen while the Lipschitz bound over the bracket stays below it.
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double l = in.t_a, u = in.t_b, fl = fa, fu = fb;
  double x1 = u - phi * (u - l), x2 = l + phi * (u - l);
  double f1 = f(x1), f2 = f(x2);
  double t_hit = 0.0;
  bool found = false;
  for (int iter = 0; iter < 120; ++iter) {
    const double fmin = std::min({fl, f1, f2, fu});
    const double t_fmin = fmin == f1 ? x1 : fmin == f2 ? x2 : fmin == fl ? l : u;
    if (fmin + in.threshold < r.min_distance) {
      r.min_distance = fmin + in.threshold;
      r.t_min = t_fmin;
    }
    if (fmin < floor) {
      found = true;
      t_hit = t_fmin;
      break;
    }
    const double bound = std::min({lipschitzFloor(l, fl, x1, f1, speed), lipschitzFloor(x1, f1, x2, f2, speed),
                                   lipschitzFloor(x2, f2, u, fu, speed)});
    if (bound >= floor) return r;
    if (f1 < f2) {
      u = x2, fu = f2;
      x2 = x1, f2 = f1;
      x1 = u - phi * (u - l), f1 = f(x1);
    } else {
      l = x1, fl = f1;
      x1 = x2, f1 = f2;
      x2 = l + phi * (u - l), f2 = f(x2);
    }
  }
  if (!found) return r;
  r.hit = true;
  // f is convex and negative at t_hit, so it crosses 0 at most once before
  // t_hit and once after: bisect for both (to 1e-12 s or 60 halvings).
  auto bisect = [&](double lo, double hi, bool falling) {
    for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      const bool below = f(mid) < 0.0;
      if (below == falling) hi = mid; else lo = mid;
    }
    return falling ? hi : lo;
  };
  r.t_enter = fa < 0.0 ? in.t_a : bisect(in.t_a, t_hit, true);
  r.t_exit = fb < 0.0 ? in.t_b : bisect(t_hit, in.t_b, false);
  return r;
}

}  // namespace stplan::sim::internal
