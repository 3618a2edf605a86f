// Figure 4 of Shih, Lee & Gruver (1990), "Motion Planning with Time-varying
// Polyhedral Obstacles Based on Graph Search and Mathematical Programming":
// seven snapshots, the trajectories in the x-y plane, and the caption.
#include "stplan/figure4/figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stplan::figure4 {

using namespace render;  // the renderer's types
namespace {

std::string speedLabel(double vmax) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f m/s", vmax);
  return buf;
}

std::string numberWord(std::size_t n) {
  static const char* kWords[] = {"no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"};
  return n <= 10 ? kWords[n] : std::to_string(n);
}

/// "A", "A and B", "A, B and C".
std::string listing(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += i + 1 == items.size() ? " and " : ", ";
    out += items[i];
  }
  return out;
}

std::string markerName(std::size_t index) {
  static const char* kNames[] = {"black dots", "grey dots", "small circles"};
  return index < 3 ? kNames[index] : "a coloured line";
}

std::string panelTimeCaption(char letter, double t) {
  char buf[96];
  if (t == 0) {
    std::snprintf(buf, sizeof buf, "(%c) initial positions at t = 0", letter);
  } else {
    std::snprintf(buf, sizeof buf, "(%c) positions at t = %s", letter, timeLabel(t).substr(4).c_str());
  }
  return buf;
}

std::string figureCaption(const planner::Scenario& s, const std::vector<RobotTrack>& tracks, std::size_t snapshots,
                          const std::string& notes) {
  std::vector<std::string> ids, speeds;
  for (const planner::Obstacle& o : s.obstacles) ids.push_back(o.id);
  for (std::size_t i = 0; i < tracks.size(); ++i) speeds.push_back(tracks[i].label + " (" + markerName(i) + ")");
  const char last = static_cast<char>('a' + snapshots - 1);
  std::string text = "Figure 4. An illustrated 2-dimensional example consisting of " + numberWord(ids.size()) +
                     " moving obstacles, " + listing(ids) + ". The " + numberWord(tracks.size()) +
                     " point robots have a maximum speed of " + listing(speeds) +
                     " in both coordinate directions. (a) the initial configuration, (b)-(" + std::string(1, last) +
                     ") intermediate configurations during motion, and (" + std::string(1, char(last + 1)) +
                     ") trajectories for the point robots and the obstacles " + listing(ids) + ".";
  if (!notes.empty()) text += " " + notes;
  return text;
}

}  // namespace

std::vector<RobotTrack> tracks(const std::vector<Robot>& robots) {
  std::vector<RobotTrack> tracks;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotTrack t;
    t.trajectory = robots[i].trajectory;
    t.label = speedLabel(robots[i].vmax_mps);
    if (i == 0) {
      t.color = {0, 0, 0, 255};
    } else if (i == 1) {
      t.color = {150, 150, 150, 255};
      t.marker_scale = 1.25;  // so a grey dot still shows round a black one at the same spot
    } else if (i == 2) {
      t.color = {0, 0, 0, 255};
      t.marker = Marker::kCircle;
      t.trail = TrailStyle::kDashed;
      t.marker_scale = 1.45;
    } else {
      t.color = obstacleColor(i + 5);
    }
    tracks.push_back(std::move(t));
  }
  return tracks;
}

Images renderFigure(Renderer& renderer, const planner::Scenario& scenario,
                            const std::vector<RobotTrack>& tracks, const Options& options) {
  const int side = options.panel_px;
  std::vector<std::pair<double, FrameStyle>> panels;
  for (std::size_t i = 0; i < options.panel_times_s.size(); ++i) {
    FrameStyle style;
    style.show_title = false;
    style.caption = panelTimeCaption(static_cast<char>('a' + i), options.panel_times_s[i]);
    panels.emplace_back(options.panel_times_s[i], style);
  }
  FrameStyle paths;
  paths.show_title = false;
  paths.paths = true;
  paths.legend = true;
  paths.paths_until_s = motionEndTime(tracks);
  paths.caption = "(" + std::string(1, static_cast<char>('a' + panels.size())) + ") trajectories in x-y space";
  panels.emplace_back(0.0, paths);

  Images out;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    out.panels.push_back(renderer.render(scenario, tracks, panels[i].first, {side, side}, panels[i].second));
    out.panel_names.emplace_back(1, static_cast<char>('a' + i));
  }

  // The figure: the panel images in a grid of four columns (copied, not drawn
  // again: half the rendering), and the caption drawn below them.
  constexpr int kColumns = 4;
  const int margin = std::max(8, side / 26);
  const int rows = static_cast<int>((panels.size() + kColumns - 1) / kColumns);
  const int caption_px = std::max(12, side * 22 / 520);
  const int width = kColumns * side + 2 * margin;
  TextItem caption;
  caption.text = figureCaption(scenario, tracks, panels.size() - 1, options.notes);
  caption.size_px = caption_px;
  caption.box = {margin * 2, margin, width - margin * 4, 0};
  caption.box.height = renderer.textHeight(caption.text, caption_px, caption.box.width);
  Page strip;
  strip.width = width;
  strip.height = caption.box.height + margin * 3;
  strip.texts.push_back(caption);
  const Image caption_image = renderer.render(strip);
  const int grid_bottom = margin + rows * side;
  out.figure = Image(width, grid_bottom + caption_image.height);
  for (std::size_t i = 0; i < out.panels.size(); ++i) {
    const int col = static_cast<int>(i) % kColumns, row = static_cast<int>(i) / kColumns;
    blit(out.panels[i], out.figure, margin + col * side, margin + row * side);
  }
  blit(caption_image, out.figure, 0, grid_bottom);
  return out;
}

}  // namespace stplan::figure4
