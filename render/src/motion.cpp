#include "stplan/render/motion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stplan::render {

double motionEndTime(const std::vector<RobotTrack>& tracks) {
  double end = 0;
  for (const RobotTrack& t : tracks) {
    if (!t.trajectory.empty()) end = std::max(end, t.trajectory.back().t);
  }
  return end;
}

std::vector<double> frameTimes(double end_s, int fps) {
  std::vector<double> times;
  if (fps < 1 || !(end_s >= 0) || !std::isfinite(end_s)) return times;
  const long n = static_cast<long>(std::floor(end_s * fps + 1e-9));
  for (long k = 0; k <= n; ++k) times.push_back(static_cast<double>(k) / fps);
  if (times.back() < end_s - 1e-9) times.push_back(end_s);
  return times;
}

Image renderMotionFrame(Renderer& renderer, const planner::Scenario& scenario, const std::vector<RobotTrack>& tracks,
                        double t_s, Size size) {
  FrameStyle style;
  style.legend = true;
  char title[48];
  std::snprintf(title, sizeof title, "t = %.2f s", t_s);
  style.title = title;
  return renderer.render(scenario, tracks, t_s, size, style);
}

}  // namespace stplan::render
