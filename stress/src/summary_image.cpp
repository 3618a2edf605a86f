// summary.png: four charts on one page (report.h).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "charts.h"
#include "stplan/sim/replay.h"
#include "stplan/stress/report.h"

namespace stplan::stress {

namespace {

using internal::AxisSpec;
using internal::ChartPage;

const render::Rgba kBlue{44, 110, 180, 255};
const render::Rgba kOrange{230, 135, 40, 255};
const render::Rgba kRed{200, 50, 45, 255};
const render::Rgba kGreen{60, 150, 80, 255};
const render::Rgba kGrey{165, 165, 165, 255};
const render::Rgba kPurple{120, 80, 170, 255};
constexpr int kHeader = 60;  // px above the charts

std::string percent(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * f);
  return buf;
}

void timeChart(ChartPage& page, const render::Box& box, const Summary& s) {
  const std::string title = "Planning time vs obstacle count";
  if (s.by_obstacles.empty()) return internal::emptyChart(page, box, title, "no scenario finished");
  internal::Series p50{"median", kBlue, {}, {}}, p90{"90th percentile", kOrange, {}, {}}, max{"max", kRed, {}, {}};
  double top = 0;
  for (const ObstacleGroup& g : s.by_obstacles) {
    for (internal::Series* series : {&p50, &p90, &max}) series->x.push_back(g.obstacles);
    p50.y.push_back(g.plan_seconds.p50 * 1e3);
    p90.y.push_back(g.plan_seconds.p90 * 1e3);
    max.y.push_back(g.plan_seconds.max * 1e3);
    top = std::max(top, g.plan_seconds.max * 1e3);
  }
  double lo = s.by_obstacles.front().obstacles, hi = s.by_obstacles.back().obstacles;
  if (hi - lo < 2) {  // one or two counts: room on both sides
    lo -= 1;
    hi += 1;
  }
  // Obstacle counts are whole numbers: ticks on whole numbers only.
  AxisSpec x{lo, hi, "obstacles", {}};
  const int step = std::max(1, static_cast<int>(std::ceil((hi - lo) / 10)));
  for (int n = static_cast<int>(lo); n <= static_cast<int>(hi); n += step) x.ticks.push_back({double(n), std::to_string(n)});
  internal::lineChart(page, box, title, x,
                      {0, internal::niceCeil(top), "planning time, ms (wall-clock)", {}}, {max, p90, p50});
}

void outcomeChart(ChartPage& page, const render::Box& box, const Summary& s) {
  const std::string title = "Success rate by obstacle count (all: " + percent(s.success_rate) + ")";
  if (s.by_obstacles.empty()) return internal::emptyChart(page, box, title, "no scenario finished");
  std::vector<internal::StackedBar> bars;
  for (const ObstacleGroup& g : s.by_obstacles) {
    const double n = static_cast<double>(g.count);
    bars.push_back({std::to_string(g.obstacles),
                    {100.0 * g.solved / n, 100.0 * g.infeasible / n, 100.0 * g.failed / n}});
  }
  internal::stackedBarChart(page, box, title, {0, 100, "share of scenarios, %", {}}, "obstacles",
                            {{"solved", kGreen}, {"infeasible", kGrey}, {"failed (limit)", kOrange}}, bars);
}

void gapChart(ChartPage& page, const render::Box& box, const Summary& s) {
  const std::string title = "Optimality gap of solved plans";
  if (s.gap_histogram.counts.empty()) return internal::emptyChart(page, box, title, "no solved min-time plan");
  Histogram percent = s.gap_histogram;
  percent.lo *= 100;
  percent.bin_width *= 100;
  internal::histogramChart(page, box, title, "(arrival - lower bound) / arrival, %", percent, kPurple);
}

void clearanceChart(ChartPage& page, const render::Box& box, const RunInfo& info, const Summary& s) {
  const std::string title = "Minimum clearance of solved plans (exact checker)";
  if (s.clearance_histogram.counts.empty()) {
    return internal::emptyChart(page, box, title, "no solved plan near an obstacle");
  }
  std::vector<internal::Marker> markers{{sim::kPolygonSkin, "Box2D skin", kRed}};
  if (info.options.field.safety_margin > 0) {
    markers.push_back({info.options.field.safety_margin, "safety margin", kGreen});
  }
  internal::histogramChart(page, box, title, "clearance, m", s.clearance_histogram, kBlue, markers);
}

}  // namespace

double clearanceReach(const StressOptions& options) {
  // The bins near the margin and the skin stay readable.
  return 4 * std::max(options.field.safety_margin, sim::kPolygonSkin);
}

render::Image summaryImage(render::Renderer& renderer, const RunInfo& info, const Summary& s) {
  ChartPage page(kSummaryWidth, kSummaryHeight);
  const StressOptions& o = info.options;
  std::string head = "stplan stress: " + std::to_string(s.done) + " of " + std::to_string(info.expected) +
                     " scenarios (shard " + info.shard + "), " + obstacleListLabel(o.obstacles) +
                     " obstacles, speed ratio " + formatNumber(o.field.speed_ratio);
  if (info.interrupted) head += ", INTERRUPTED";
  const std::string verdict = std::string(s.passed() ? "PASSED" : "FAILED") + ": " + std::to_string(s.collisions) +
                              " collisions, " + std::to_string(s.disagreements) + " disagreements, " +
                              std::to_string(s.invalid) + " invalid, " + std::to_string(s.errors) + " errors";
  page.text({0, 8, kSummaryWidth, 24}, head, 20, {20, 20, 20, 255}, true);
  page.text({0, 34, kSummaryWidth, 22}, verdict, 17, s.passed() ? kGreen : kRed, true);
  const int w = kSummaryWidth / 2, h = (kSummaryHeight - kHeader) / 2;
  timeChart(page, {0, kHeader, w, h}, s);
  outcomeChart(page, {w, kHeader, w, h}, s);
  gapChart(page, {0, kHeader + h, w, h}, s);
  clearanceChart(page, {w, kHeader + h, w, h}, info, s);
  return page.render(renderer);
}

}  // namespace stplan::stress
