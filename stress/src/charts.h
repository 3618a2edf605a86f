// Line, stacked bar and histogram charts on a ChartPage: a title, axes with
// round-number ticks and grid lines, and a legend.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "chart_page.h"
#include "stplan/stress/summary.h"

namespace stplan::stress::internal {

struct Tick {
  double value = 0;
  std::string label;
};

struct AxisSpec {
  double lo = 0, hi = 1;
  std::string label;        ///< with its unit, e.g. "planning time, ms"
  std::vector<Tick> ticks;  ///< empty: round-number ticks over [lo, hi]
};

/// About `target` ticks at 1, 2 or 5 times a power of ten within [lo, hi].
std::vector<Tick> niceTicks(double lo, double hi, int target = 5);
/// The smallest round number >= v (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 times a
/// power of ten), for axis ends.
double niceCeil(double v);

/// [lo, hi] widened to the round-number ticks around it.
std::pair<double, double> niceRange(double lo, double hi);

/// A chart's title, axes and plot area inside `box` on `page`.
class ChartFrame {
 public:
  ChartFrame(ChartPage& page, const render::Box& box, const std::string& title, AxisSpec x, AxisSpec y);
  double x(double v) const;  ///< px of an x value (clamped to the axis)
  double y(double v) const;  ///< px of a y value (clamped to the axis)
  const render::Box& plot() const { return plot_; }
  /// Legend entries stacked at the plot's top right.
  void legend(const std::vector<std::pair<std::string, render::Rgba>>& entries);

 private:
  ChartPage& page_;
  render::Box plot_;
  AxisSpec x_, y_;
};

struct Series {
  std::string name;
  render::Rgba color;
  std::vector<double> x, y;
};

void lineChart(ChartPage& page, const render::Box& box, const std::string& title, const AxisSpec& x,
               const AxisSpec& y, const std::vector<Series>& series);

struct StackedBar {
  std::string label;          ///< under the bar
  std::vector<double> parts;  ///< bottom to top
};

void stackedBarChart(ChartPage& page, const render::Box& box, const std::string& title, const AxisSpec& y,
                     const std::string& x_label, const std::vector<std::pair<std::string, render::Rgba>>& parts,
                     const std::vector<StackedBar>& bars);

/// A vertical line marking a value, e.g. the safety margin.
struct Marker {
  double x = 0;
  std::string label;
  render::Rgba color;
};

void histogramChart(ChartPage& page, const render::Box& box, const std::string& title, const std::string& x_label,
                    const Histogram& h, render::Rgba color, const std::vector<Marker>& markers = {});

/// "No data" in place of a chart (nothing to draw, e.g. no plan solved).
void emptyChart(ChartPage& page, const render::Box& box, const std::string& title, const std::string& why);

}  // namespace stplan::stress::internal
