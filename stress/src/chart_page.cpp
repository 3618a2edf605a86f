#include "chart_page.h"

#include <algorithm>
#include <cmath>

namespace stplan::stress::internal {

namespace {

/// Blends `c` over the pixel with coverage `a` (0..1).
void blend(render::Image& img, int x, int y, render::Rgba c, double a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || a <= 0.0) return;
  const double f = std::min(1.0, a) * (c.a / 255.0);
  std::uint8_t* p = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 4];
  const auto mix = [f](std::uint8_t dst, std::uint8_t src) {
    return static_cast<std::uint8_t>(std::lround(dst + (src - dst) * f));
  };
  p[0] = mix(p[0], c.r);
  p[1] = mix(p[1], c.g);
  p[2] = mix(p[2], c.b);
  p[3] = 255;
}

/// Length of [lo, hi] inside the pixel span [p, p + 1].
double overlap(double lo, double hi, int p) {
  return std::max(0.0, std::min(hi, p + 1.0) - std::max(lo, static_cast<double>(p)));
}

void paintRect(render::Image& img, double x0, double y0, double x1, double y1, render::Rgba c) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  const int ya = static_cast<int>(std::floor(y0)), yb = static_cast<int>(std::ceil(y1));
  const int xa = static_cast<int>(std::floor(x0)), xb = static_cast<int>(std::ceil(x1));
  for (int y = ya; y < yb; ++y) {
    const double fy = overlap(y0, y1, y);
    for (int x = xa; x < xb; ++x) blend(img, x, y, c, fy * overlap(x0, x1, x));
  }
}

/// Coverage from the distance of the pixel centre to the segment: a one
/// pixel wide ramp at the edge is enough to hide the staircase.
void paintLine(render::Image& img, double x0, double y0, double x1, double y1, double width, render::Rgba c) {
  const double r = width / 2;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - r - 1));
  const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + r + 1));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - r - 1));
  const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + r + 1));
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  for (int y = ya; y <= yb; ++y) {
    for (int x = xa; x <= xb; ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      blend(img, x, y, c, std::clamp(r + 0.5 - d, 0.0, 1.0));
    }
  }
}

}  // namespace

ChartPage::ChartPage(int width, int height) {
  page_.width = width;
  page_.height = height;
}

void ChartPage::text(const render::Box& box, const std::string& text, int size_px, render::Rgba color, bool center) {
  page_.texts.push_back({box, text, size_px, color, center});
}

void ChartPage::rect(double x0, double y0, double x1, double y1, render::Rgba color) {
  shapes_.push_back({Shape::kRect, x0, y0, x1, y1, 0.0, color});
}

void ChartPage::line(double x0, double y0, double x1, double y1, double width, render::Rgba color) {
  shapes_.push_back({Shape::kLine, x0, y0, x1, y1, width, color});
}

void ChartPage::disc(double x, double y, double radius, render::Rgba color) {
  // A zero-length round-ended segment is a disc.
  shapes_.push_back({Shape::kLine, x, y, x, y, 2 * radius, color});
}

render::Image ChartPage::render(render::Renderer& renderer) const {
  render::Image img = renderer.render(page_);
  for (const Shape& s : shapes_) {
    if (s.kind == Shape::kRect) paintRect(img, s.x0, s.y0, s.x1, s.y1, s.color);
    else paintLine(img, s.x0, s.y0, s.x1, s.y1, s.width, s.color);
  }
  return img;
}

}  // namespace stplan::stress::internal
