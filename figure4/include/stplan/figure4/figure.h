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
#include "stplan/render/motion.h"
#include "stplan/render/renderer.h"

namespace stplan::figure4 {

using render::Image;
using render::Renderer;
using render::RobotTrack;

/// One of the paper's robots: its speed limit and its planned trajectory.
struct Robot {
  double vmax_mps = 0.0;
  planner::Trajectory trajectory;
};

/// The paper's markers, in the given order: black dots for the first robot
/// (1.5 m/s), grey dots for the second (1.0 m/s), small circles for the
/// third (0.5 m/s); further robots get colours. Labels give the speed.
std::vector<RobotTrack> tracks(const std::vector<Robot>& robots);

struct Options {
  int panel_px = 520;             ///< side of one panel, px
  std::string notes;              ///< appended to the figure caption
  std::vector<double> panel_times_s = {0, 1, 2, 3, 4, 5, 6};  ///< panels (a)-(g)
};

struct Images {
  std::vector<Image> panels;      ///< (a)-(g) at the panel times, then (h)
  std::vector<std::string> panel_names;  ///< "a", "b", ..., "h"
  Image figure;                   ///< all panels in a grid of four columns, with the caption
};

/// Renders the panels and the composed figure.
Images renderFigure(Renderer& renderer, const planner::Scenario& scenario,
                            const std::vector<RobotTrack>& tracks, const Options& options = {});

}  // namespace stplan::figure4
