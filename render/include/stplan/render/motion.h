// The motion of planned robots as frames: when it ends, the frame times of a
// video, and one frame with every robot, its trail, a legend and the time.
#pragma once

#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/render/image.h"
#include "stplan/render/renderer.h"

namespace stplan::render {

/// The latest arrival of the tracks, s (0 for none).
double motionEndTime(const std::vector<RobotTrack>& tracks);
/// Frame times 0, 1/fps, 2/fps, ... up to and including `end_s`.
std::vector<double> frameTimes(double end_s, int fps);
/// One frame of the motion video: every robot with its trail, a legend and
/// the time to two decimals.
Image renderMotionFrame(Renderer& renderer, const planner::Scenario& scenario, const std::vector<RobotTrack>& tracks,
                        double t_s, Size size);

}  // namespace stplan::render
