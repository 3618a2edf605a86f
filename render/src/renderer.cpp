#include "stplan/render/renderer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "font.h"
#include "gl_context.h"
#include "painter.h"
#include "scene_draw.h"

namespace stplan::render {

using internal::PixelRect;

Rgba obstacleColor(std::size_t index) {
  // Tableau's colour-blind-friendly palette without its grey (the robots use greys).
  static const Rgba kPalette[] = {{78, 121, 167, 255},  {242, 142, 43, 255}, {225, 87, 89, 255},
                                  {118, 183, 178, 255}, {89, 161, 79, 255},  {237, 201, 72, 255},
                                  {176, 122, 161, 255}, {255, 157, 167, 255}, {156, 117, 95, 255}};
  constexpr std::size_t kFixed = sizeof kPalette / sizeof kPalette[0];
  if (index < kFixed) return kPalette[index];
  // Golden-angle hues never repeat and stay far apart for neighbours.
  const double h = std::fmod(static_cast<double>(index - kFixed) * 137.50776405, 360.0) / 60.0;
  const double s = 0.55, v = 0.85, c = v * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  auto byte = [m](double u) { return static_cast<std::uint8_t>(std::lround((u + m) * 255)); };
  return {byte(r), byte(g), byte(b), 255};
}

std::string timeLabel(double t_s, int max_decimals) {
  int decimals = std::max(1, max_decimals);
  for (int d = 1; d < max_decimals; ++d) {
    const double p = std::pow(10.0, d);
    if (std::fabs(std::round(t_s * p) / p - t_s) < 1e-9) {
      decimals = d;
      break;
    }
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.*f s", decimals, t_s);
  return buf;
}

namespace {
constexpr float kLineSpacing = 1.15f;  // of the font's line height, for wrapped text
}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& o) : context(o.samples), font(o.font_path), painter(font) {}
  // Members are destroyed in reverse: the painter's texture goes while the context lives.
  internal::GlContext context;
  internal::Font font;
  internal::Painter painter;
};

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

PlotMapping Renderer::plotMapping(const planner::Scenario& scenario, Size size, const FrameStyle& style) {
  if (scenario.dim() != 2) throw std::invalid_argument("plotMapping: only 2D scenarios are plotted");
  const PixelRect box{0, 0, static_cast<float>(size.width), static_cast<float>(size.height)};
  const internal::PlotFrame f = internal::plotFrame(impl_->painter, box, scenario, style);
  PlotMapping m;
  m.left_px = f.rect().x0;
  m.bottom_px = f.rect().y1;
  m.px_per_m = f.pixelsPerMetre();
  m.min_x_m = scenario.workspace.min[0];
  m.min_y_m = scenario.workspace.min[1];
  return m;
}

int Renderer::textHeight(const std::string& text, int size_px, int width_px) {
  internal::Painter& p = impl_->painter;
  const internal::FontMetrics m = p.metrics(size_px);
  const std::size_t lines = p.wrap(text, size_px, static_cast<float>(width_px)).size();
  if (lines == 0) return 0;
  return m.ascender + m.descender +
         static_cast<int>(std::ceil(static_cast<float>(m.line_height) * kLineSpacing * static_cast<float>(lines - 1)));
}

int Renderer::samples() const { return impl_->context.samples(); }
std::string Renderer::description() const { return impl_->context.description(); }

Image Renderer::render(const planner::Scenario& scenario, const std::vector<RobotTrack>& robots, double t_s,
                       Size size, const FrameStyle& style) {
  Page page;
  page.width = size.width;
  page.height = size.height;
  page.panels.push_back({{0, 0, size.width, size.height}, &scenario, &robots, t_s, style});
  return render(page);
}

Image Renderer::render(const Page& page) {
  constexpr int kMinSize = 16;
  if (page.width < kMinSize || page.height < kMinSize) {
    throw std::invalid_argument("image size " + std::to_string(page.width) + "x" + std::to_string(page.height) +
                                " is below the minimum of " + std::to_string(kMinSize) + " px");
  }
  for (const PanelItem& panel : page.panels) {
    if (!panel.scenario || !panel.robots) throw std::invalid_argument("render: a panel has no scenario or robots");
    if (!(panel.t_s >= 0) || !std::isfinite(panel.t_s)) {
      throw std::invalid_argument("render: time must be finite and >= 0, not " + std::to_string(panel.t_s));
    }
    const int dim = panel.scenario->dim();
    if (dim != 2 && dim != 3) throw std::invalid_argument("render: scenarios are 2D or 3D");
    for (const RobotTrack& r : *panel.robots) {
      for (const planner::Waypoint& w : r.trajectory) {
        if (w.x.size() != dim) throw std::invalid_argument("render: a trajectory's dimension differs from the scenario's");
      }
    }
  }
  internal::GlContext& ctx = impl_->context;
  internal::Painter& p = impl_->painter;
  ctx.begin(page.width, page.height, page.background);
  p.begin(page.width, page.height);
  for (const PanelItem& panel : page.panels) {
    const PixelRect box{static_cast<float>(panel.box.x), static_cast<float>(panel.box.y),
                        static_cast<float>(panel.box.x + panel.box.width),
                        static_cast<float>(panel.box.y + panel.box.height)};
    if (panel.scenario->dim() == 3) {
      internal::drawScene3D(p, box, page.width, page.height, *panel.scenario, *panel.robots, panel.t_s, panel.style);
    } else {
      internal::drawScene2D(p, box, *panel.scenario, *panel.robots, panel.t_s, panel.style);
    }
  }
  for (const TextItem& item : page.texts) {
    const internal::FontMetrics m = p.metrics(item.size_px);
    float y = static_cast<float>(item.box.y + m.ascender);
    for (const std::string& line : p.wrap(item.text, item.size_px, static_cast<float>(item.box.width))) {
      const float x = item.center ? static_cast<float>(item.box.x) + static_cast<float>(item.box.width) * 0.5f
                                  : static_cast<float>(item.box.x);
      p.text(line, {x, y}, item.size_px, item.color, item.center ? internal::HAlign::kCenter : internal::HAlign::kLeft);
      y += static_cast<float>(m.line_height) * kLineSpacing;
    }
  }
  p.flush();
  return ctx.finish();
}

}  // namespace stplan::render
