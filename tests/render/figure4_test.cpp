// The Figure 4 composition on a hand-made scene shaped like the paper's:
// workspace 5 x 5 m, start (5, 0), goal (0, 2), three square obstacles.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "stplan/figure4/figure.h"
#include "test_util.h"

namespace stplan::test {
namespace {

using render::Image;

const char* kScene = R"({"format": "stplan-scenario/1", "name": "figure4-like",
  "workspace": {"min": [0, 0], "max": [5, 5]},
  "robot": {"start": [5, 0], "goal": [0, 2], "vmax": 1.5},
  "obstacles": [
    {"id": "A", "shape": {"type": "box", "center": [1.5, 3.5], "half_extents": [0.5, 0.5]},
     "motion": [{"duration": 2, "velocity": [1, 0]}, {"duration": 3, "velocity": [0, -1]}]},
    {"id": "B", "shape": {"type": "box", "center": [3.5, 4], "half_extents": [0.4, 0.4]},
     "motion": [{"duration": 6, "velocity": [-0.5, -0.25]}]},
    {"id": "C", "shape": {"type": "box", "center": [0.8, 0.8], "half_extents": [0.4, 0.4]}}]})";

std::vector<figure4::Robot> robots() {
  return {{1.5, traj({{0, 5, 0}, {2, 3, 0.2}, {4, 0, 2}})},
          {1.0, traj({{0, 5, 0}, {3, 3.5, 1.2}, {7, 0, 2}})},
          {0.5, traj({{0, 5, 0}, {8, 4.6, 3.5}, {14, 0, 2}})}};
}

TEST(Figure4, TracksCarryThePapersMarkers) {
  const auto tracks = figure4::tracks(robots());
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_EQ(tracks[0].label, "1.5 m/s");
  EXPECT_EQ(tracks[0].color, (render::Rgba{0, 0, 0, 255}));
  EXPECT_EQ(tracks[0].marker, render::Marker::kDot);
  EXPECT_EQ(tracks[1].marker, render::Marker::kDot);
  EXPECT_GT(tracks[1].color.r, 100);  // grey
  EXPECT_EQ(tracks[2].marker, render::Marker::kCircle);
  EXPECT_DOUBLE_EQ(render::motionEndTime(tracks), 14.0);
}

TEST(Figure4, PanelsFigureAndMarkers) {
  const planner::Scenario scenario = io::parseScenario(kScene);
  const auto tracks = figure4::tracks(robots());
  render::Renderer renderer;
  figure4::Options options;
  options.panel_px = 400;
  options.notes = "Hand-made trajectories.";
  const figure4::Images out = figure4::renderFigure(renderer, scenario, tracks, options);
  ASSERT_EQ(out.panels.size(), 8u);
  EXPECT_EQ(out.panel_names.front(), "a");
  EXPECT_EQ(out.panel_names.back(), "h");
  for (const Image& p : out.panels) {
    EXPECT_EQ(p.width, 400);
    EXPECT_EQ(p.height, 400);
  }
  EXPECT_GT(out.figure.width, 4 * 400);
  EXPECT_GT(out.figure.height, 2 * 400);

  render::FrameStyle panel_style;
  panel_style.show_title = false;
  panel_style.caption = "(b)";
  const render::PlotMapping m = renderer.plotMapping(scenario, {400, 400}, panel_style);
  auto at = [&](const Image& img, const planner::VecX& x) {
    return img.at(static_cast<int>(std::floor(m.xPixel(x[0]))), static_cast<int>(std::floor(m.yPixel(x[1]))));
  };
  // Panel (b), t = 1: the 1.5 m/s robot is a black dot where its plan puts it.
  const render::Rgba b = at(out.panels[1], planner::positionAt(tracks[0].trajectory, 1.0));
  EXPECT_LT(b.r + b.g + b.b, 60) << render::toHex(b);
  // Panel (e), t = 4: the 1.0 m/s robot is a grey dot.
  const render::Rgba e = at(out.panels[4], planner::positionAt(tracks[1].trajectory, 4.0));
  EXPECT_NEAR(e.r, 150, 10);
  EXPECT_EQ(e.r, e.b);
  // Panel (h): a marker per second, black for 1.5 m/s, grey for 1.0 m/s.
  for (double t : {1.0, 3.0}) {
    const render::Rgba h = at(out.panels[7], planner::positionAt(tracks[0].trajectory, t));
    EXPECT_LT(h.r + h.g + h.b, 60) << "t = " << t << ": " << render::toHex(h);
  }
  const render::Rgba grey = at(out.panels[7], planner::positionAt(tracks[1].trajectory, 5.0));
  EXPECT_NEAR(grey.r, 150, 10) << render::toHex(grey);

  // The figure holds the panels: (a) at its top-left slot, (h) at the bottom right.
  const int margin = std::max(8, 400 / 26);
  for (auto [index, x0, y0] : {std::tuple{0, margin, margin}, {7, margin + 3 * 400, margin + 400}}) {
    int differing = 0;
    for (int y = 0; y < 400; ++y) {
      for (int x = 0; x < 400; ++x) differing += out.figure.at(x0 + x, y0 + y) != out.panels[index].at(x, y);
    }
    EXPECT_EQ(differing, 0) << "panel " << index;
  }
  // The caption is drawn below the panels.
  int ink = 0;
  for (int y = margin + 800; y < out.figure.height; ++y) {
    for (int x = 0; x < out.figure.width; ++x) ink += out.figure.at(x, y).r < 128;
  }
  EXPECT_GT(ink, 2000);
  // Deterministic.
  EXPECT_EQ(figure4::renderFigure(renderer, scenario, tracks, options).figure.pixels, out.figure.pixels);
}

}  // namespace
}  // namespace stplan::test
