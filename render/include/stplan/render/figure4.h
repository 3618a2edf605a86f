// The reproduction of Figure 4 of Shih, Lee & Gruver (1990): panels (a)-(g)
// with the obstacles and the three robots at t = 0, 1, ..., 6 s, panel (h)
// with all obstacle paths and robot trajectories in the x-y plane, the
// captioned figure of all eight, and the frames of the motion video.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"
#include "stplan/render/image.h"
#include "stplan/render/renderer.h"

namespace stplan::render {

/// One of the paper's robots: its speed limit and its planned trajectory.
struct Figure4Robot {
  double vmax_mps = 0.0;
  planner::Trajectory trajectory;
};

/// The paper's markers, in the given order: black dots for the first robot
/// (1.5 m/s), grey dots for the second (1.0 m/s), small circles for the
/// third (0.5 m/s); further robots get colours. Labels give the speed.
std::vector<RobotTrack> figure4Tracks(const std::vector<Figure4Robot>& robots);

struct Figure4Options {
  int panel_px = 520;             ///< side of one panel, px
  std::string notes;              ///< appended to the figure caption
  std::vector<double> panel_times_s = {0, 1, 2, 3, 4, 5, 6};  ///< panels (a)-(g)
};

struct Figure4Images {
  std::vector<Image> panels;      ///< (a)-(g) at the panel times, then (h)
  std::vector<std::string> panel_names;  ///< "a", "b", ..., "h"
  Image figure;                   ///< all panels in a grid of four columns, with the caption
};

/// Renders the panels and the composed figure.
Figure4Images renderFigure4(Renderer& renderer, const planner::Scenario& scenario,
                            const std::vector<RobotTrack>& tracks, const Figure4Options& options = {});

/// The latest arrival of the tracks, s (0 for none).
double motionEndTime(const std::vector<RobotTrack>& tracks);
/// Frame times 0, 1/fps, 2/fps, ... up to and including `end_s`.
std::vector<double> frameTimes(double end_s, int fps);
/// One frame of the motion video: every robot with its trail, a legend and
/// the time to two decimals.
Image renderMotionFrame(Renderer& renderer, const planner::Scenario& scenario, const std::vector<RobotTrack>& tracks,
                        double t_s, Size size);

}  // namespace stplan::render
