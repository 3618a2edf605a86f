#include "geometry/segment_distance.h"

#include <cmath>

namespace stplan::planner::internal {

namespace {
constexpr int kIterations = 100;  // 0.618^100 ~ 1e-21 of the interval
}

LinearSweep sweepLinear(const ConvexPolytope& body, const VecX& q0, const VecX& w, double s_end,
                        double threshold, double touch) {
  auto f = [&](double s) { return body.signedDistance(q0 + s * w); };
  LinearSweep out;
  if (!(s_end > 0.0) || w.isZero(0.0)) {
    out.min_distance = f(0.0);
    out.s_min = 0.0;
  } else {
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = 0.0, b = s_end;
    double c = b - phi * (b - a), d = a + phi * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < kIterations && b - a > 0.0; ++i) {
      if (fc <= fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - phi * (b - a);
        fc = f(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + phi * (b - a);
        fd = f(d);
      }
    }
    // The ends are candidates too (the minimum of a monotone piece).
    out.s_min = 0.5 * (a + b);
    out.min_distance = f(out.s_min);
    for (double s : {0.0, s_end}) {
      const double v = f(s);
      if (v < out.min_distance) {
        out.min_distance = v;
        out.s_min = s;
      }
    }
  }
  out.overlaps = out.min_distance < threshold;
  if (!out.overlaps) return out;
  // Bisection for the crossings on either side of the minimum.
  auto cross = [&](double inside, double outside) {
    if (f(outside) < touch) return outside;
    for (int i = 0; i < kIterations; ++i) {
      const double mid = 0.5 * (inside + outside);
      if (mid == inside || mid == outside) break;
      (f(mid) < touch ? inside : outside) = mid;
    }
    return inside;
  };
  out.s_enter = cross(out.s_min, 0.0);
  out.s_exit = s_end > 0.0 ? cross(out.s_min, s_end) : 0.0;
  return out;
}

}  // namespace stplan::planner::internal
