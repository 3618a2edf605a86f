// The 3D view of a scenario: a perspective camera looking at the workspace
// box from above and in front, obstacles as shaded polytopes with depth
// testing, robots as spheres with their trails, and 2D labels on top.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "gl.h"
#include "plot.h"
#include "scene_draw.h"

namespace stplan::render::internal {
namespace {

using planner::VecX;
using Mat4 = std::array<float, 16>;  // column-major, as OpenGL loads it
using V3 = std::array<double, 3>;

V3 sub(V3 a, V3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 cross(V3 a, V3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 normalized(V3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? V3{a[0] / n, a[1] / n, a[2] / n} : a;
}
V3 v3(const VecX& v) { return {v[0], v[1], v[2]}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c) {
    for (int row = 0; row < 4; ++row) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  }
  return r;
}

Mat4 lookAt(V3 eye, V3 center, V3 up) {
  const V3 f = normalized(sub(center, eye));
  const V3 s = normalized(cross(f, up));
  const V3 u = cross(s, f);
  Mat4 m{};
  m[0] = float(s[0]), m[4] = float(s[1]), m[8] = float(s[2]);
  m[1] = float(u[0]), m[5] = float(u[1]), m[9] = float(u[2]);
  m[2] = float(-f[0]), m[6] = float(-f[1]), m[10] = float(-f[2]);
  m[12] = float(-dot(s, eye)), m[13] = float(-dot(u, eye)), m[14] = float(dot(f, eye));
  m[15] = 1;
  return m;
}

Mat4 perspective(double fovy_rad, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fovy_rad / 2);
  Mat4 m{};
  m[0] = float(f / aspect);
  m[5] = float(f);
  m[10] = float((far + near) / (near - far));
  m[11] = -1;
  m[14] = float(2 * far * near / (near - far));
  return m;
}

struct Camera {
  Mat4 projection, view, both;
  PixelRect box;
  V3 eye;
  /// Window position of a world point (px, top-left origin of the frame).
  Vec2 project(V3 p) const {
    float c[4];
    for (int row = 0; row < 4; ++row) {
      c[row] = both[row] * float(p[0]) + both[4 + row] * float(p[1]) + both[8 + row] * float(p[2]) + both[12 + row];
    }
    const float x = c[0] / c[3], y = c[1] / c[3];
    return {box.x0 + (x + 1) * 0.5f * box.width(), box.y0 + (1 - y) * 0.5f * box.height()};
  }
};

Camera makeCamera(const PixelRect& box, const VecX& lo, const VecX& hi) {
  const V3 center{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const double radius = std::max(1e-6, (hi - lo).norm() / 2);
  const double fovy = 32.0 * std::numbers::pi / 180, az = -58.0 * std::numbers::pi / 180,
               el = 26.0 * std::numbers::pi / 180;
  const double aspect = box.width() / std::max(1.0f, box.height());
  // Far enough that the bounding sphere fits the narrower of the two angles.
  const double half = std::min(fovy / 2, std::atan(std::tan(fovy / 2) * aspect));
  const double dist = radius / std::sin(half) * 1.02;
  Camera cam;
  cam.box = box;
  cam.eye = {center[0] + dist * std::cos(el) * std::cos(az), center[1] + dist * std::cos(el) * std::sin(az),
             center[2] + dist * std::sin(el)};
  cam.view = lookAt(cam.eye, center, {0, 0, 1});
  cam.projection = perspective(fovy, aspect, std::max(1e-3, dist - 2 * radius), dist + 2 * radius);
  cam.both = multiply(cam.projection, cam.view);
  return cam;
}

void color(Rgba c, double shade = 1.0) {
  auto f = [shade](std::uint8_t v) { return static_cast<GLubyte>(std::clamp(v * shade, 0.0, 255.0)); };
  glColor4ub(f(c.r), f(c.g), f(c.b), c.a);
}

const V3 kLight = normalized({0.35, -0.45, 0.82});

double lambert(V3 normal) { return 0.45 + 0.55 * std::max(0.0, dot(normalized(normal), kLight)); }

void drawSphere(V3 c, double r, Rgba rgba) {
  constexpr int kStacks = 10, kSlices = 16;
  for (int i = 0; i < kStacks; ++i) {
    const double a0 = std::numbers::pi * i / kStacks - std::numbers::pi / 2;
    const double a1 = std::numbers::pi * (i + 1) / kStacks - std::numbers::pi / 2;
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= kSlices; ++j) {
      const double b = 2 * std::numbers::pi * j / kSlices;
      for (double a : {a1, a0}) {
        const V3 n{std::cos(a) * std::cos(b), std::cos(a) * std::sin(b), std::sin(a)};
        color(rgba, lambert(n));
        glVertex3d(c[0] + r * n[0], c[1] + r * n[1], c[2] + r * n[2]);
      }
    }
    glEnd();
  }
}

void drawWorkspace(const VecX& lo, const VecX& hi, const Ticks& xt, const Ticks& yt, float scale) {
  glLineWidth(std::max(1.0f, scale));
  glBegin(GL_LINES);
  color({220, 220, 220, 255});
  for (double x : xt.values) glVertex3d(x, lo[1], lo[2]), glVertex3d(x, hi[1], lo[2]);
  for (double y : yt.values) glVertex3d(lo[0], y, lo[2]), glVertex3d(hi[0], y, lo[2]);
  color({90, 90, 90, 255});
  for (int axis = 0; axis < 3; ++axis) {
    for (int corner = 0; corner < 4; ++corner) {
      V3 a{lo[0], lo[1], lo[2]};
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      a[u] = (corner & 1) ? hi[u] : lo[u];
      a[v] = (corner & 2) ? hi[v] : lo[v];
      V3 b = a;
      b[axis] = hi[axis];
      glVertex3d(a[0], a[1], a[2]);
      glVertex3d(b[0], b[1], b[2]);
    }
  }
  glEnd();
}

void drawObstacle3D(const planner::Obstacle& o, std::size_t index, double t, float scale) {
  const VecX shift = o.offsetAt(t);
  const Rgba c = obstacleColor(index);
  const auto& vs = o.body.vertices();
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1, 1);  // edges drawn afterwards stay on top of their faces
  for (const planner::Face& f : o.body.faces()) {
    color(c, lambert(v3(f.normal)));
    glBegin(GL_TRIANGLE_FAN);
    for (int k : f.loop) glVertex3d(vs[k][0] + shift[0], vs[k][1] + shift[1], vs[k][2] + shift[2]);
    glEnd();
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glLineWidth(std::max(1.0f, 1.2f * scale));
  color(mix(c, {0, 0, 0, 255}, 0.5f));
  for (const planner::Face& f : o.body.faces()) {
    glBegin(GL_LINE_LOOP);
    for (int k : f.loop) glVertex3d(vs[k][0] + shift[0], vs[k][1] + shift[1], vs[k][2] + shift[2]);
    glEnd();
  }
}

}  // namespace

void drawScene3D(Painter& p, const PixelRect& box, int frame_width, int frame_height, const planner::Scenario& s,
                 const std::vector<RobotTrack>& robots, double t, const FrameStyle& style) {
  const PlotSizes z(uiScale(box, style));
  const VecX& lo = s.workspace.min;
  const VecX& hi = s.workspace.max;
  const float top = style.show_title ? static_cast<float>(z.title_font) * 2.1f : 0.0f;
  const float bottom = style.caption.empty() ? 0.0f : static_cast<float>(z.caption_font) * 1.9f;
  const PixelRect view{box.x0, box.y0 + top, box.x1, box.y1 - bottom};
  const Camera cam = makeCamera(view, lo, hi);
  const Ticks xt = niceTicks(lo[0], hi[0], 5), yt = niceTicks(lo[1], hi[1], 5), zt = niceTicks(lo[2], hi[2], 5);

  p.flush();
  const GLint vx = static_cast<GLint>(std::lround(view.x0)), vy = frame_height - static_cast<GLint>(std::lround(view.y1));
  const GLsizei vw = static_cast<GLsizei>(std::lround(view.width())), vh = static_cast<GLsizei>(std::lround(view.height()));
  glViewport(vx, vy, vw, vh);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vx, vy, vw, vh);
  glClear(GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(cam.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(cam.view.data());
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);

  drawWorkspace(lo, hi, xt, yt, z.scale);
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) drawObstacle3D(s.obstacles[i], i, t, z.scale);
  const double dot_r = std::max(0.012 * (hi - lo).norm(), 0.0);
  for (auto it = robots.rbegin(); it != robots.rend(); ++it) {
    if (it->trajectory.empty()) continue;
    const VecX x = planner::positionAt(it->trajectory, t);
    if (style.trails && it->trail != TrailStyle::kNone) {
      glLineWidth(std::max(1.0f, 2.0f * z.scale));
      color(it->color);
      glBegin(GL_LINE_STRIP);
      for (const planner::Waypoint& w : it->trajectory) {
        if (w.t >= t) break;
        glVertex3d(w.x[0], w.x[1], w.x[2]);
      }
      glVertex3d(x[0], x[1], x[2]);
      glEnd();
    }
    // A drop line to the floor tells height apart from depth.
    glLineWidth(std::max(1.0f, z.scale));
    color({150, 150, 150, 255});
    glBegin(GL_LINES);
    glVertex3d(x[0], x[1], x[2]);
    glVertex3d(x[0], x[1], lo[2]);
    glEnd();
    const Rgba body = it->marker == Marker::kCircle ? Rgba{235, 235, 235, 255} : it->color;
    drawSphere(v3(x), std::max(it->radius_m, dot_r * it->marker_scale), body);
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, frame_width, frame_height);
  p.begin(frame_width, frame_height);  // back to the 2D state for the labels

  const Rgba ink{0, 0, 0, 255};
  for (double x : xt.values) {
    p.text(formatNumber(x, xt.decimals), cam.project({x, lo[1], lo[2]}), z.tick_font, ink, HAlign::kCenter,
           VAlign::kTop);
  }
  for (double y : yt.values) {
    if (y == yt.values.front() && y <= lo[1] + 1e-9) continue;  // the corner already shows the last x label
    p.text(formatNumber(y, yt.decimals), cam.project({hi[0], y, lo[2]}), z.tick_font, ink, HAlign::kLeft,
           VAlign::kTop);
  }
  for (double zv : zt.values) {
    p.text(formatNumber(zv, zt.decimals), cam.project({lo[0], lo[1], zv}), z.tick_font, ink, HAlign::kRight,
           VAlign::kMiddle);
  }
  const float off = static_cast<float>(z.axis_font) * 1.6f;
  const Vec2 xa = cam.project({(lo[0] + hi[0]) / 2, lo[1], lo[2]});
  p.text("x (m)", {xa.x, xa.y + off}, z.axis_font, ink, HAlign::kCenter, VAlign::kTop);
  const Vec2 ya = cam.project({hi[0], (lo[1] + hi[1]) / 2, lo[2]});
  p.text("y (m)", {ya.x + off, ya.y + off * 0.6f}, z.axis_font, ink, HAlign::kLeft, VAlign::kTop);
  const Vec2 za = cam.project({lo[0], lo[1], hi[2]});
  p.text("z (m)", {za.x, za.y - off * 0.5f}, z.axis_font, ink, HAlign::kCenter, VAlign::kBottom);
  if (style.obstacle_labels) {
    for (const planner::Obstacle& o : s.obstacles) {
      if (o.id.empty()) continue;
      const VecX c = o.body.centroid() + o.offsetAt(t);
      p.text(o.id, cam.project(v3(c)), z.label_font, ink, HAlign::kCenter, VAlign::kMiddle);
    }
  }
  if (style.show_title) {
    const std::string text = style.title.empty() ? timeLabel(t) : style.title;
    p.text(text, {(box.x0 + box.x1) * 0.5f, box.y0 + static_cast<float>(z.title_font) * 1.45f}, z.title_font, ink,
           HAlign::kCenter, VAlign::kBaseline);
  }
  if (!style.caption.empty()) {
    p.text(style.caption, {(box.x0 + box.x1) * 0.5f, box.y1 - static_cast<float>(z.caption_font) * 0.6f},
           z.caption_font, ink, HAlign::kCenter, VAlign::kBottom);
  }
}

}  // namespace stplan::render::internal
