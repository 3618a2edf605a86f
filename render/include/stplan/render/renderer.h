// Headless rendering of scenarios and plans with OSMesa (no X, no EGL): the
// workspace with axes in metres, the obstacles at time t (filled polygons
// with their id), the robots as dots with the trail of their path so far,
// and a time label. 2D scenarios draw as a plot; 3D scenarios as a
// perspective view with depth testing. Output is byte-identical on every
// run: fixed tessellation, hinted glyphs at whole pixels, llvmpipe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "stplan/planner/scenario.h"
#include "stplan/planner/trajectory.h"
#include "stplan/render/image.h"

namespace stplan::render {

enum class Marker {
  kDot,     ///< filled disc in the robot's colour
  kCircle,  ///< hollow circle: white inside, ring in the robot's colour
};

enum class TrailStyle { kSolid, kDashed, kNone };

/// One robot to draw: its trajectory and how it looks.
struct RobotTrack {
  planner::Trajectory trajectory;
  std::string label;              ///< legend text, e.g. "1.5 m/s"
  Rgba color{0, 0, 0, 255};
  Marker marker = Marker::kDot;
  TrailStyle trail = TrailStyle::kSolid;
  double radius_m = 0.0;          ///< disc radius, m (0: a point, drawn as a dot of fixed size)
  double marker_scale = 1.0;      ///< marker size relative to the default
};

/// What a frame shows besides obstacles and robots.
struct FrameStyle {
  std::string title;            ///< above the plot; empty: the time label, e.g. "t = 2.0 s"
  bool show_title = true;
  std::string caption;          ///< below the plot (panel captions of a figure); empty: none
  bool trails = true;           ///< the path of each robot up to t
  bool legend = false;          ///< a box naming the robots (RobotTrack::label)
  bool start_goal = true;       ///< the robot's start and goal points
  bool obstacle_labels = true;  ///< obstacle ids at their centres
  /// Paths mode (Figure 4(h)): instead of a snapshot, every obstacle's path
  /// and every robot's whole trajectory over [0, paths_until_s], with one
  /// marker per `marker_step_s` on the robot trajectories.
  bool paths = false;
  double paths_until_s = 0.0;   ///< s
  double marker_step_s = 1.0;   ///< s
  /// Scale of lines and text relative to an 800 px frame (0: from the size).
  double ui_scale = 0.0;
};

/// A frame size in pixels.
struct Size {
  int width = 800;
  int height = 800;
};

/// A rectangle of a page, px from its top-left corner.
struct Box {
  int x = 0, y = 0, width = 0, height = 0;
};

/// A scene drawn into part of a page. The scenario and robots must outlive
/// the call that renders the page.
struct PanelItem {
  Box box;
  const planner::Scenario* scenario = nullptr;
  const std::vector<RobotTrack>* robots = nullptr;
  double t_s = 0.0;
  FrameStyle style;
};

/// A block of text on a page, wrapped at spaces to the box width.
struct TextItem {
  Box box;
  std::string text;
  int size_px = 16;
  Rgba color{0, 0, 0, 255};
  bool center = false;  ///< centre each line (otherwise left-aligned)
};

/// A picture made of panels and text, e.g. a captioned multi-panel figure.
struct Page {
  int width = 800, height = 800;  ///< px
  Rgba background{255, 255, 255, 255};
  std::vector<PanelItem> panels;
  std::vector<TextItem> texts;
};

/// The distinct colour of obstacle number `index` (a fixed palette, then
/// golden-angle hues).
Rgba obstacleColor(std::size_t index);
/// "t = 2.0 s": one decimal unless t needs more (up to `max_decimals`).
std::string timeLabel(double t_s, int max_decimals = 3);

/// Where the workspace of a 2D frame lands: pixel = corner + metres * scale,
/// with y upwards in metres and downwards in pixels.
struct PlotMapping {
  double left_px = 0, bottom_px = 0;  ///< pixel position of the workspace's min corner
  double px_per_m = 1;
  double min_x_m = 0, min_y_m = 0;
  double xPixel(double x_m) const { return left_px + (x_m - min_x_m) * px_per_m; }
  double yPixel(double y_m) const { return bottom_px - (y_m - min_y_m) * px_per_m; }
};

struct RendererOptions {
  int samples = 4;  ///< MSAA samples per pixel (1: none); clamped to what the driver grants
  std::string font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
};

/// Owns an OSMesa context, its framebuffers and the font. Not thread-safe:
/// use one Renderer per thread.
class Renderer {
 public:
  /// Throws std::runtime_error when OSMesa or the font cannot be loaded.
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The scenario at time `t_s` (>= 0) with the robots, filling a frame of
  /// `size` px. std::invalid_argument for a size below 16 px or above the
  /// OpenGL limit.
  Image render(const planner::Scenario& scenario, const std::vector<RobotTrack>& robots, double t_s,
               Size size = {}, const FrameStyle& style = {});
  /// A page of several panels and text blocks, in one OpenGL frame.
  Image render(const Page& page);

  /// The mapping render() uses for this 2D scenario, size and style
  /// (std::invalid_argument for a 3D scenario).
  PlotMapping plotMapping(const planner::Scenario& scenario, Size size, const FrameStyle& style = {});

  /// Height in px that a TextItem with this text, size and box width needs.
  int textHeight(const std::string& text, int size_px, int width_px);

  /// MSAA samples per pixel granted by the driver (1: none).
  int samples() const;
  /// The OpenGL renderer and version string.
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stplan::render
