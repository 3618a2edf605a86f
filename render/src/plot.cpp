#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stplan::render::internal {
namespace {

const Rgba kInk{0, 0, 0, 255};
const Rgba kGrid{228, 228, 228, 255};

int tickTarget(float length_px, float scale) {
  return std::clamp(static_cast<int>(length_px / (85.0f * scale)), 2, 10);
}

}  // namespace

Ticks niceTicks(double lo, double hi, int target) {
  Ticks t;
  const double span = hi - lo;
  if (!(span > 0) || target < 1) {
    t.values = {lo};
    return t;
  }
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * mag >= raw * (1 - 1e-9)) {
      step = m * mag;
      break;
    }
  }
  t.step = step;
  // Whole multiples of the step, counted as integers so that no value drifts.
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) t.values.push_back(static_cast<double>(k) * step);
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return t;
}

std::string formatNumber(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);
  return s;
}

PlotSizes::PlotSizes(float s)
    : scale(s),
      tick_font(std::max(9, static_cast<int>(std::lround(15 * s)))),
      axis_font(std::max(9, static_cast<int>(std::lround(16 * s)))),
      title_font(std::max(10, static_cast<int>(std::lround(21 * s)))),
      label_font(std::max(9, static_cast<int>(std::lround(19 * s)))),
      caption_font(std::max(10, static_cast<int>(std::lround(19 * s)))),
      tick_len(std::max(3.0f, 6 * s)),
      frame_width(std::max(1.0f, 1.6f * s)),
      grid_width(std::max(1.0f, 1.0f * s)) {}

PlotFrame::PlotFrame(const PixelRect& area, double min_x, double min_y, double max_x, double max_y)
    : min_x_(min_x), min_y_(min_y) {
  const double w = std::max(max_x - min_x, 1e-9), h = std::max(max_y - min_y, 1e-9);
  scale_ = static_cast<float>(std::min(area.width() / w, area.height() / h));
  const float pw = static_cast<float>(w) * scale_, ph = static_cast<float>(h) * scale_;
  const float x0 = area.x0 + (area.width() - pw) * 0.5f, y0 = area.y0 + (area.height() - ph) * 0.5f;
  rect_ = {x0, y0, x0 + pw, y0 + ph};
}

Vec2 PlotFrame::toPixel(double x, double y) const {
  return {rect_.x0 + static_cast<float>((x - min_x_) * scale_), rect_.y1 - static_cast<float>((y - min_y_) * scale_)};
}

PixelRect plotArea(Painter& painter, const PixelRect& box, const PlotSizes& z, double min_y, double max_y,
                   bool title, bool caption) {
  const Ticks yt = niceTicks(min_y, max_y, tickTarget(box.height() * 0.8f, z.scale));
  int label_w = 0;
  for (double v : yt.values) label_w = std::max(label_w, painter.textWidth(formatNumber(v, yt.decimals), z.tick_font));
  const float top = title ? static_cast<float>(z.title_font) * 2.1f : static_cast<float>(z.tick_font) * 1.2f;
  float bottom = z.tick_len + static_cast<float>(z.tick_font) * 1.5f + static_cast<float>(z.axis_font) * 1.7f;
  if (caption) bottom += static_cast<float>(z.caption_font) * 1.9f;
  const float left = z.tick_len + static_cast<float>(label_w) + static_cast<float>(z.tick_font) * 0.5f +
                     static_cast<float>(z.axis_font) * 1.6f;
  const float right = static_cast<float>(z.tick_font) * 1.6f;
  return {box.x0 + left, box.y0 + top, box.x1 - right, box.y1 - bottom};
}

void drawAxes(Painter& p, const PlotFrame& f, const PlotSizes& z, double min_x, double min_y, double max_x,
              double max_y) {
  const PixelRect& r = f.rect();
  const Ticks xt = niceTicks(min_x, max_x, tickTarget(r.width(), z.scale));
  const Ticks yt = niceTicks(min_y, max_y, tickTarget(r.height(), z.scale));
  for (double x : xt.values) {
    const float px = f.toPixel(x, min_y).x;
    p.line({px, r.y0}, {px, r.y1}, z.grid_width, kGrid);
  }
  for (double y : yt.values) {
    const float py = f.toPixel(min_x, y).y;
    p.line({r.x0, py}, {r.x1, py}, z.grid_width, kGrid);
  }
  p.strokeRect(r, z.frame_width, kInk);
  const float gap = static_cast<float>(z.tick_font) * 0.35f;
  int label_w = 0;
  for (double x : xt.values) {
    const float px = f.toPixel(x, min_y).x;
    p.line({px, r.y1}, {px, r.y1 + z.tick_len}, z.frame_width, kInk);
    p.text(formatNumber(x, xt.decimals), {px, r.y1 + z.tick_len + gap}, z.tick_font, kInk, HAlign::kCenter,
           VAlign::kTop);
  }
  for (double y : yt.values) {
    const float py = f.toPixel(min_x, y).y;
    const std::string label = formatNumber(y, yt.decimals);
    label_w = std::max(label_w, p.textWidth(label, z.tick_font));
    p.line({r.x0 - z.tick_len, py}, {r.x0, py}, z.frame_width, kInk);
    p.text(label, {r.x0 - z.tick_len - gap, py}, z.tick_font, kInk, HAlign::kRight, VAlign::kMiddle);
  }
  const float x_label_y = r.y1 + z.tick_len + gap + static_cast<float>(z.tick_font) * 1.25f;
  p.text("x (m)", {(r.x0 + r.x1) * 0.5f, x_label_y}, z.axis_font, kInk, HAlign::kCenter, VAlign::kTop);
  const float y_label_x = r.x0 - z.tick_len - gap * 2 - static_cast<float>(label_w);
  p.textUp("y (m)", {y_label_x, (r.y0 + r.y1) * 0.5f}, z.axis_font, kInk);
}

}  // namespace stplan::render::internal
