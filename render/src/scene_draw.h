// Drawing a scenario with its robots into a rectangle of the frame.
#pragma once

#include <vector>

#include "painter.h"
#include "plot.h"
#include "stplan/render/renderer.h"

namespace stplan::render::internal {

/// The scale of plot furniture for a panel of this size (1 at 800 px).
float uiScale(const PixelRect& box, const FrameStyle& style);

/// The plot frame drawScene2D uses for this box.
PlotFrame plotFrame(Painter& painter, const PixelRect& box, const planner::Scenario& scenario,
                    const FrameStyle& style);

/// 2D scenarios: the plot of the workspace at time t (or the paths, in
/// paths mode). Leaves the painter unclipped.
void drawScene2D(Painter& painter, const PixelRect& box, const planner::Scenario& scenario,
                 const std::vector<RobotTrack>& robots, double t_s, const FrameStyle& style);

/// 3D scenarios: a perspective view with depth testing, then the 2D labels.
/// `frame_height` is the framebuffer height (the viewport counts from the bottom).
void drawScene3D(Painter& painter, const PixelRect& box, int frame_width, int frame_height,
                 const planner::Scenario& scenario, const std::vector<RobotTrack>& robots, double t_s,
                 const FrameStyle& style);

/// Robot markers shared by the 2D and 3D views: the marker of a track at
/// `center` with radius `r` px.
void drawMarker(Painter& painter, const RobotTrack& track, Vec2 center, float r, float scale);

}  // namespace stplan::render::internal
