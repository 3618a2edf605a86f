#include "charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

namespace stplan::stress::internal {

namespace {

const render::Rgba kInk{30, 30, 30, 255};
const render::Rgba kGrid{225, 225, 225, 255};
const render::Rgba kMuted{90, 90, 90, 255};
constexpr int kTitlePx = 19, kTickPx = 13, kLabelPx = 14;
constexpr int kLeft = 62, kRight = 18, kTop = 56, kBottom = 52;  // plot margins in the box, px

std::string format(double v, double step) {
  // As many decimals as the tick step needs, no more.
  const int decimals = step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-9 ? 0.0 : v);
  return buf;
}

}  // namespace

double niceCeil(double v) {
  if (!(v > 0) || !std::isfinite(v)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0}) {
    if (m * p >= v * (1 - 1e-12)) return m * p;
  }
  return 10 * p;
}

std::vector<Tick> niceTicks(double lo, double hi, int target) {
  std::vector<Tick> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {{lo, format(lo, 1)}};
  const double raw = (hi - lo) / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * p;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  }
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; ++k) {
    ticks.push_back({k * step, format(k * step, step)});
  }
  return ticks;
}

std::pair<double, double> niceRange(double lo, double hi) {
  if (!(hi > lo)) return {lo, lo + 1};
  const std::vector<Tick> t = niceTicks(lo, hi);
  const double step = t.size() >= 2 ? t[1].value - t[0].value : hi - lo;
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

ChartFrame::ChartFrame(ChartPage& page, const render::Box& box, const std::string& title, AxisSpec x, AxisSpec y)
    : page_(page), x_(std::move(x)), y_(std::move(y)) {
  plot_ = {box.x + kLeft, box.y + kTop, box.width - kLeft - kRight, box.height - kTop - kBottom};
  if (!(x_.hi > x_.lo)) x_.hi = x_.lo + 1;
  if (!(y_.hi > y_.lo)) y_.hi = y_.lo + 1;
  if (x_.ticks.empty()) x_.ticks = niceTicks(x_.lo, x_.hi);
  if (y_.ticks.empty()) y_.ticks = niceTicks(y_.lo, y_.hi);
  page_.text({box.x, box.y + 4, box.width, 26}, title, kTitlePx, kInk, true);
  page_.text({box.x + 8, box.y + 32, box.width - 16, 20}, y_.label, kLabelPx, kMuted);
  const double left = plot_.x, right = plot_.x + plot_.width, top = plot_.y, bottom = plot_.y + plot_.height;
  for (const Tick& t : y_.ticks) {
    const double py = this->y(t.value);
    page_.line(left, py, right, py, 1, kGrid);
    page_.text({box.x, static_cast<int>(py) - 9, kLeft - 8, 18}, t.label, kTickPx, kInk, true);
  }
  for (const Tick& t : x_.ticks) {
    const double px = this->x(t.value);
    page_.line(px, bottom, px, bottom + 5, 1, kInk);
    page_.text({static_cast<int>(px) - 40, static_cast<int>(bottom) + 7, 80, 18}, t.label, kTickPx, kInk, true);
  }
  page_.text({plot_.x, static_cast<int>(bottom) + 28, plot_.width, 20}, x_.label, kLabelPx, kMuted, true);
  page_.line(left, bottom, right, bottom, 1.5, kInk);
  page_.line(left, top, left, bottom, 1.5, kInk);
}

double ChartFrame::x(double v) const {
  const double f = std::clamp((v - x_.lo) / (x_.hi - x_.lo), 0.0, 1.0);
  return plot_.x + f * plot_.width;
}

double ChartFrame::y(double v) const {
  const double f = std::clamp((v - y_.lo) / (y_.hi - y_.lo), 0.0, 1.0);
  return plot_.y + plot_.height - f * plot_.height;
}

void ChartFrame::legend(const std::vector<std::pair<std::string, render::Rgba>>& entries) {
  // In the row above the plot, right-aligned: never over the data, and the
  // text (rendered first) never under a shape. Widths are estimated from
  // DejaVu Sans' average advance (about 0.56 em at 13 px).
  const int swatch = 12, gap = 6, spacing = 16;
  int x = plot_.x + plot_.width;
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
    const int text_w = static_cast<int>(it->first.size() * kTickPx * 0.58) + 4;
    x -= text_w;
    page_.text({x, plot_.y - 24, text_w, 18}, it->first, kTickPx, kInk);
    x -= gap + swatch;
    page_.rect(x, plot_.y - 20, x + swatch, plot_.y - 8, it->second);
    x -= spacing;
  }
}

void lineChart(ChartPage& page, const render::Box& box, const std::string& title, const AxisSpec& x,
               const AxisSpec& y, const std::vector<Series>& series) {
  ChartFrame f(page, box, title, x, y);
  std::vector<std::pair<std::string, render::Rgba>> legend;
  for (const Series& s : series) {
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
      page.line(f.x(s.x[i]), f.y(s.y[i]), f.x(s.x[i + 1]), f.y(s.y[i + 1]), 2.5, s.color);
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) page.disc(f.x(s.x[i]), f.y(s.y[i]), 3.5, s.color);
    legend.emplace_back(s.name, s.color);
  }
  f.legend(legend);
}

void stackedBarChart(ChartPage& page, const render::Box& box, const std::string& title, const AxisSpec& y,
                     const std::string& x_label, const std::vector<std::pair<std::string, render::Rgba>>& parts,
                     const std::vector<StackedBar>& bars) {
  AxisSpec x{0, static_cast<double>(std::max<std::size_t>(1, bars.size())), x_label, {}};
  // Label every bar while they fit (about 28 px each), else every k-th.
  const std::size_t every = std::max<std::size_t>(1, (bars.size() * 28 + box.width - 1) / std::max(1, box.width - 80));
  for (std::size_t i = 0; i < bars.size(); i += every) x.ticks.push_back({i + 0.5, bars[i].label});
  ChartFrame f(page, box, title, x, y);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    double base = 0;
    const double x0 = f.x(i + 0.15), x1 = f.x(i + 0.85);
    for (std::size_t k = 0; k < bars[i].parts.size() && k < parts.size(); ++k) {
      const double top = base + bars[i].parts[k];
      if (top > base) page.rect(x0, f.y(base), x1, f.y(top), parts[k].second);
      base = top;
    }
  }
  f.legend(parts);
}

void histogramChart(ChartPage& page, const render::Box& box, const std::string& title, const std::string& x_label,
                    const Histogram& h, render::Rgba color, const std::vector<Marker>& markers) {
  const long peak = h.counts.empty() ? 1 : std::max(1L, *std::max_element(h.counts.begin(), h.counts.end()));
  double lo = h.lo, hi = h.lo + h.bin_width * static_cast<double>(std::max<std::size_t>(1, h.counts.size()));
  for (const Marker& m : markers) {
    lo = std::min(lo, m.x);
    hi = std::max(hi, m.x);
  }
  std::tie(lo, hi) = niceRange(lo, hi);
  ChartFrame f(page, box, title, {lo, hi, x_label, {}}, {0, niceCeil(static_cast<double>(peak)), "scenarios", {}});
  for (std::size_t i = 0; i < h.counts.size(); ++i) {
    if (h.counts[i] == 0) continue;
    const double a = h.lo + h.bin_width * static_cast<double>(i);
    // One pixel apart, so that neighbouring bars read as bars.
    page.rect(f.x(a) + 0.5, f.y(static_cast<double>(h.counts[i])), f.x(a + h.bin_width) - 0.5, f.y(0), color);
  }
  std::vector<std::pair<std::string, render::Rgba>> legend;
  for (const Marker& m : markers) {
    page.line(f.x(m.x), f.plot().y, f.x(m.x), f.plot().y + f.plot().height, 2, m.color);
    legend.emplace_back(m.label, m.color);
  }
  if (h.above > 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%ld more above %.3g", h.above, h.lo + h.bin_width * static_cast<double>(h.counts.size()));
    legend.emplace_back(buf, render::Rgba{200, 200, 200, 255});
  }
  if (!legend.empty()) f.legend(legend);
}

void emptyChart(ChartPage& page, const render::Box& box, const std::string& title, const std::string& why) {
  page.text({box.x, box.y + 4, box.width, 26}, title, kTitlePx, kInk, true);
  page.text({box.x, box.y + box.height / 2 - 10, box.width, 22}, why, kLabelPx, kMuted, true);
  page.rect(box.x + 10, box.y + 40, box.x + box.width - 10, box.y + 41, kGrid);
}

}  // namespace stplan::stress::internal
