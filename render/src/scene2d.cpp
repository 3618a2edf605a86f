// The 2D plot of a scenario: obstacles at time t as filled polygons with
// their id, robots as markers with trails, or (paths mode, Figure 4(h)) the
// obstacles' paths and the robots' whole trajectories with time-step markers.
#include <algorithm>
#include <cmath>

#include "plot.h"
#include "scene_draw.h"

namespace stplan::render::internal {
namespace {

using planner::Obstacle;
using planner::Scenario;
using planner::VecX;

const Rgba kWhite{255, 255, 255, 255};
const Rgba kBlack{0, 0, 0, 255};
const Rgba kStartGoal{60, 60, 60, 255};
constexpr float kDotRadius = 6.5f;         // robot marker in snapshots, px at 800 px
constexpr float kStepMarkerRadius = 5.0f;  // time-step markers in paths mode, px at 800 px

/// The body's vertices at time t, translated and in angular order around
/// the centroid (a convex polygon's vertices in any order sort this way).
std::vector<Vec2> obstacleOutline(const Obstacle& o, double t, const PlotFrame& f) {
  const VecX shift = o.offsetAt(t);
  const VecX c = o.body.centroid();
  std::vector<std::pair<double, VecX>> pts;
  for (const VecX& v : o.body.vertices()) pts.emplace_back(std::atan2(v[1] - c[1], v[0] - c[0]), v);
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> out;
  for (const auto& [angle, v] : pts) out.push_back(f.toPixel(v[0] + shift[0], v[1] + shift[1]));
  return out;
}

Vec2 obstacleCenter(const Obstacle& o, double t, const PlotFrame& f) {
  const VecX c = o.body.centroid() + o.offsetAt(t);
  return f.toPixel(c[0], c[1]);
}

/// Black on light fills, white on dark ones.
Rgba labelInk(Rgba fill) {
  const float luma = 0.299f * fill.r + 0.587f * fill.g + 0.114f * fill.b;
  return luma > 150 ? kBlack : kWhite;
}

int labelSize(const std::vector<Vec2>& outline, const PlotSizes& z) {
  float x0 = outline[0].x, x1 = x0, y0 = outline[0].y, y1 = y0;
  for (const Vec2& p : outline) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const float fit = std::min(x1 - x0, y1 - y0) * 0.5f;
  return std::clamp(static_cast<int>(fit), 9, z.label_font);
}

void drawObstacle(Painter& p, const Obstacle& o, std::size_t index, double t, const PlotFrame& f,
                  const PlotSizes& z, const FrameStyle& style, float fill_alpha) {
  const std::vector<Vec2> outline = obstacleOutline(o, t, f);
  const Rgba color = obstacleColor(index);
  p.fillConvex(outline, withAlpha(color, fill_alpha));
  p.polyline(outline, std::max(1.0f, 1.5f * z.scale), mix(color, kBlack, 0.45f), true);
  if (style.obstacle_labels && !o.id.empty()) {
    p.text(o.id, obstacleCenter(o, t, f), labelSize(outline, z), fill_alpha > 0.7f ? labelInk(color) : kBlack,
           HAlign::kCenter, VAlign::kMiddle);
  }
}

void drawStartGoal(Painter& p, const Scenario& s, const PlotFrame& f, const PlotSizes& z) {
  const Vec2 a = f.toPixel(s.robot.start[0], s.robot.start[1]);
  const float h = 5.0f * z.scale, w = std::max(1.0f, 1.5f * z.scale);
  p.strokeRect({a.x - h, a.y - h, a.x + h, a.y + h}, w, kStartGoal);
  const Vec2 g = f.toPixel(s.robot.goal[0], s.robot.goal[1]);
  const float k = 6.5f * z.scale;
  p.line({g.x - k, g.y - k}, {g.x + k, g.y + k}, 2 * w, kStartGoal);
  p.line({g.x - k, g.y + k}, {g.x + k, g.y - k}, 2 * w, kStartGoal);
}

/// The robot's path on [0, t]: the rows before t and its position at t.
std::vector<Vec2> trailUntil(const planner::Trajectory& tr, double t, const PlotFrame& f) {
  std::vector<Vec2> pts;
  for (const planner::Waypoint& w : tr) {
    if (w.t >= t) break;
    pts.push_back(f.toPixel(w.x[0], w.x[1]));
  }
  const VecX now = planner::positionAt(tr, t);
  pts.push_back(f.toPixel(now[0], now[1]));
  return pts;
}

void drawTrail(Painter& p, const RobotTrack& r, const std::vector<Vec2>& pts, float width, float scale) {
  if (r.trail == TrailStyle::kSolid) p.polyline(pts, width, r.color);
  if (r.trail == TrailStyle::kDashed) p.dashedPolyline(pts, width, 7 * scale, 4 * scale, r.color);
}

void drawLegend(Painter& p, const std::vector<RobotTrack>& robots, const PlotFrame& f, const PlotSizes& z) {
  std::vector<const RobotTrack*> named;
  for (const RobotTrack& r : robots) {
    if (!r.label.empty()) named.push_back(&r);
  }
  if (named.empty()) return;
  const FontMetrics m = p.metrics(z.tick_font);
  const float row = static_cast<float>(m.line_height) * 1.25f, pad = 6 * z.scale, swatch = 22 * z.scale;
  int text_w = 0;
  for (const RobotTrack* r : named) text_w = std::max(text_w, p.textWidth(r->label, z.tick_font));
  const PixelRect& pr = f.rect();
  const float w = pad * 3 + swatch + static_cast<float>(text_w), h = pad * 2 + row * static_cast<float>(named.size());
  const PixelRect box{pr.x1 - w - pad, pr.y0 + pad, pr.x1 - pad, pr.y0 + pad + h};
  p.fillRect(box, withAlpha(kWhite, 0.9f));
  p.strokeRect(box, std::max(1.0f, z.scale), Rgba{150, 150, 150, 255});
  for (std::size_t i = 0; i < named.size(); ++i) {
    const float cy = box.y0 + pad + row * (static_cast<float>(i) + 0.5f);
    const Vec2 c{box.x0 + pad + swatch * 0.5f, cy};
    drawTrail(p, *named[i], {{c.x - swatch * 0.5f, cy}, {c.x + swatch * 0.5f, cy}}, 2 * z.scale, z.scale);
    drawMarker(p, *named[i], c, kStepMarkerRadius * z.scale * static_cast<float>(named[i]->marker_scale), z.scale);
    p.text(named[i]->label, {box.x0 + pad * 2 + swatch, cy}, z.tick_font, kBlack, HAlign::kLeft, VAlign::kMiddle);
  }
}

/// Text with a white halo, legible over lines and fills.
void haloText(Painter& p, const std::string& text, Vec2 pos, int size, Rgba ink) {
  const Rgba halo = withAlpha(kWhite, 0.85f);
  for (const Vec2 d : {Vec2{-1, 0}, Vec2{1, 0}, Vec2{0, -1}, Vec2{0, 1}, Vec2{-1, -1}, Vec2{1, 1}, Vec2{-1, 1},
                       Vec2{1, -1}}) {
    p.text(text, {pos.x + d.x, pos.y + d.y}, size, halo, HAlign::kCenter, VAlign::kMiddle);
  }
  p.text(text, pos, size, ink, HAlign::kCenter, VAlign::kMiddle);
}

/// Figure 4(h): every obstacle's path from its position at 0 to the one at
/// `until`, with an arrow on each piece and a dot per time step. Drawn in
/// layers (ends, starts, paths, labels) so that no obstacle hides another's path.
void drawObstaclePaths(Painter& p, const Scenario& s, const PlotFrame& f, const PlotSizes& z, double until,
                       double step, const FrameStyle& style) {
  auto moves = [&](const Obstacle& o) { return (o.offsetAt(until) - o.offsetAt(0)).norm() > 1e-9; };
  auto ink = [](std::size_t i) { return mix(obstacleColor(i), kBlack, 0.45f); };
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (!moves(s.obstacles[i])) continue;
    // The final position: dashed outline, so it reads as "where it ends up".
    const std::vector<Vec2> end = obstacleOutline(s.obstacles[i], until, f);
    p.fillConvex(end, withAlpha(obstacleColor(i), 0.12f));
    p.dashedPolyline(end, std::max(1.0f, 1.4f * z.scale), 6 * z.scale, 4 * z.scale, ink(i), true);
  }
  FrameStyle unlabelled = style;
  unlabelled.obstacle_labels = false;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) drawObstacle(p, s.obstacles[i], i, 0.0, f, z, unlabelled, 0.5f);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    if (!moves(o)) continue;
    std::vector<Vec2> path{obstacleCenter(o, 0.0, f)};
    for (const planner::MotionSpan& span : o.spans()) {
      if (span.t0 > 1e-12 && span.t0 < until - 1e-12) path.push_back(obstacleCenter(o, span.t0, f));
    }
    path.push_back(obstacleCenter(o, until, f));
    p.polyline(path, std::max(1.0f, 1.6f * z.scale), ink(i));
    for (std::size_t k = 1; k < path.size(); ++k) {
      // Arrows mid-piece: the ends are where labels and other obstacles sit.
      const Vec2 d{path[k].x - path[k - 1].x, path[k].y - path[k - 1].y};
      const Vec2 mid{(path[k].x + path[k - 1].x) * 0.5f + d.x * 0.08f, (path[k].y + path[k - 1].y) * 0.5f + d.y * 0.08f};
      if (std::hypot(d.x, d.y) > 30 * z.scale) p.arrowhead(mid, d, 14 * z.scale, ink(i));
    }
    for (int k = 1; k * step < until - 1e-9; ++k) p.fillCircle(obstacleCenter(o, k * step, f), 2.2f * z.scale, ink(i));
  }
  if (!style.obstacle_labels) return;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    if (o.id.empty()) continue;
    haloText(p, o.id, obstacleCenter(o, 0.0, f), labelSize(obstacleOutline(o, 0.0, f), z), kBlack);
  }
}

/// A robot's whole trajectory with one marker per time step and one at arrival.
void drawTrajectoryWithMarkers(Painter& p, const RobotTrack& r, const PlotFrame& f, const PlotSizes& z,
                               double step) {
  if (r.trajectory.empty()) return;
  std::vector<Vec2> pts;
  for (const planner::Waypoint& w : r.trajectory) pts.push_back(f.toPixel(w.x[0], w.x[1]));
  drawTrail(p, r, pts, std::max(1.0f, 1.3f * z.scale), z.scale);
  const double t0 = r.trajectory.front().t, t1 = r.trajectory.back().t;
  const float radius = kStepMarkerRadius * z.scale * static_cast<float>(r.marker_scale);
  for (long k = static_cast<long>(std::ceil(t0 / step - 1e-9)); k * step <= t1 + 1e-9; ++k) {
    const VecX x = planner::positionAt(r.trajectory, k * step);
    drawMarker(p, r, f.toPixel(x[0], x[1]), radius, z.scale);
  }
  const VecX end = r.trajectory.back().x;
  drawMarker(p, r, f.toPixel(end[0], end[1]), radius, z.scale);
}

}  // namespace

float uiScale(const PixelRect& box, const FrameStyle& style) {
  if (style.ui_scale > 0) return static_cast<float>(style.ui_scale);
  return std::max(0.25f, std::min(box.width(), box.height()) / 800.0f);
}

void drawMarker(Painter& p, const RobotTrack& r, Vec2 c, float radius, float scale) {
  const float halo = std::max(1.0f, 1.2f * scale);
  if (r.marker == Marker::kDot) {
    p.fillCircle(c, radius + halo, withAlpha(kWhite, 0.9f));
    p.fillCircle(c, radius, r.color);
  } else {
    const float w = std::max(1.2f, 1.6f * scale);
    p.ring(c, radius, w + 2 * halo, withAlpha(kWhite, 0.9f));
    p.ring(c, radius, w, r.color);
  }
}

PlotFrame plotFrame(Painter& p, const PixelRect& box, const Scenario& s, const FrameStyle& style) {
  const PlotSizes z(uiScale(box, style));
  const VecX& lo = s.workspace.min;
  const VecX& hi = s.workspace.max;
  const PixelRect area = plotArea(p, box, z, lo[1], hi[1], style.show_title, !style.caption.empty());
  return PlotFrame(area, lo[0], lo[1], hi[0], hi[1]);
}

void drawScene2D(Painter& p, const PixelRect& box, const Scenario& s, const std::vector<RobotTrack>& robots,
                 double t, const FrameStyle& style) {
  const PlotSizes z(uiScale(box, style));
  const VecX& lo = s.workspace.min;
  const VecX& hi = s.workspace.max;
  const bool title = style.show_title;
  const PlotFrame f = plotFrame(p, box, s, style);
  // No fill behind the plot: it shows the page background, and a large
  // blended quad is the most expensive thing llvmpipe draws with MSAA.
  drawAxes(p, f, z, lo[0], lo[1], hi[0], hi[1]);
  if (title) {
    const std::string text = style.title.empty() ? timeLabel(t) : style.title;
    p.text(text, {(box.x0 + box.x1) * 0.5f, box.y0 + static_cast<float>(z.title_font) * 1.45f}, z.title_font, kBlack,
           HAlign::kCenter, VAlign::kBaseline);
  }
  if (!style.caption.empty()) {
    p.text(style.caption, {(box.x0 + box.x1) * 0.5f, box.y1 - static_cast<float>(z.caption_font) * 0.6f},
           z.caption_font, kBlack, HAlign::kCenter, VAlign::kBottom);
  }

  const double until = style.paths_until_s > 0 ? style.paths_until_s : [&] {
    double end = 0;
    for (const RobotTrack& r : robots) end = std::max(end, r.trajectory.empty() ? 0.0 : r.trajectory.back().t);
    return end;
  }();
  // Snapshots draw the trails below the obstacles: an obstacle now standing
  // where a robot passed earlier covers that history instead of looking
  // like a collision. The first robot is drawn last, so it ends up on top.
  if (!style.paths && style.trails) {
    for (auto it = robots.rbegin(); it != robots.rend(); ++it) {
      if (it->trajectory.empty()) continue;
      drawTrail(p, *it, trailUntil(it->trajectory, t, f), std::max(1.0f, 2.0f * z.scale), z.scale);
    }
  }
  // Obstacles may leave the workspace: clip them to the plot, not the robots,
  // which may sit on its border (the paper's start is a corner).
  p.clip(f.rect());
  if (style.paths) {
    drawObstaclePaths(p, s, f, z, until, style.marker_step_s, style);
  } else {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) drawObstacle(p, s.obstacles[i], i, t, f, z, style, 1.0f);
  }
  p.unclip();
  if (style.start_goal) drawStartGoal(p, s, f, z);
  if (style.paths) {
    for (auto it = robots.rbegin(); it != robots.rend(); ++it) drawTrajectoryWithMarkers(p, *it, f, z, style.marker_step_s);
  }
  if (!style.paths) {
    for (auto it = robots.rbegin(); it != robots.rend(); ++it) {
      if (it->trajectory.empty()) continue;
      const VecX x = planner::positionAt(it->trajectory, t);
      const Vec2 c = f.toPixel(x[0], x[1]);
      const float disc = static_cast<float>(it->radius_m) * f.pixelsPerMetre();
      const float dot = kDotRadius * z.scale * static_cast<float>(it->marker_scale);
      if (disc > dot) {
        // A disc robot big enough to see: its true extent, then a small marker.
        p.fillCircle(c, disc, withAlpha(it->color, 0.3f));
        p.ring(c, disc, std::max(1.0f, 1.2f * z.scale), it->color);
        drawMarker(p, *it, c, 3.5f * z.scale, z.scale);
      } else {
        drawMarker(p, *it, c, dot, z.scale);
      }
    }
  }
  if (style.legend) drawLegend(p, robots, f, z);
}

}  // namespace stplan::render::internal
