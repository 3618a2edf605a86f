#include "painter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace stplan::render::internal {
namespace {

Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
Vec2 operator*(Vec2 a, float s) { return {a.x * s, a.y * s}; }
float length(Vec2 a) { return std::hypot(a.x, a.y); }

}  // namespace

Rgba withAlpha(Rgba c, float alpha) {
  c.a = static_cast<std::uint8_t>(std::lround(std::clamp(alpha, 0.0f, 1.0f) * c.a));
  return c;
}

Rgba mix(Rgba a, Rgba b, float f) {
  auto m = [f](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (static_cast<float>(y) - x) * f));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

Painter::~Painter() {
  if (texture_) glDeleteTextures(1, &texture_);
}

void Painter::begin(int width, int height) {
  width_ = width;
  height_ = height;
  vertices_.clear();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, height, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  // Colour blends over; destination alpha accumulates so the frame stays opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_MULTISAMPLE);
  if (!texture_) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  glBindTexture(GL_TEXTURE_2D, texture_);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  unclip();
}

void Painter::uploadAtlas() {
  if (uploaded_generation_ == font_.generation()) return;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, font_.atlasWidth(), font_.atlasHeight(), 0, GL_ALPHA,
               GL_UNSIGNED_BYTE, font_.atlas().data());
  uploaded_generation_ = font_.generation();
  uploaded_height_ = font_.atlasHeight();
}

void Painter::flush() {
  if (vertices_.empty()) return;
  uploadAtlas();
  // Texture coordinates are stored in texels; the texture matrix normalises
  // them, so an atlas that grows leaves the batched coordinates valid.
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glScalef(1.0f / static_cast<float>(font_.atlasWidth()), 1.0f / static_cast<float>(uploaded_height_), 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  const auto* base = reinterpret_cast<const char*>(vertices_.data());
  glVertexPointer(2, GL_FLOAT, sizeof(Vertex), base + offsetof(Vertex, x));
  glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), base + offsetof(Vertex, u));
  glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), base + offsetof(Vertex, r));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  vertices_.clear();
}

void Painter::clip(const PixelRect& rect) {
  flush();
  const int x0 = static_cast<int>(std::floor(rect.x0)), x1 = static_cast<int>(std::ceil(rect.x1));
  const int y0 = static_cast<int>(std::floor(rect.y0)), y1 = static_cast<int>(std::ceil(rect.y1));
  glEnable(GL_SCISSOR_TEST);
  // The scissor box counts rows from the bottom of the framebuffer.
  glScissor(x0, height_ - y1, std::max(0, x1 - x0), std::max(0, y1 - y0));
}

void Painter::unclip() {
  flush();
  glDisable(GL_SCISSOR_TEST);
}

void Painter::fillRect(const PixelRect& r, Rgba c) {
  const Vec2 q[4] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
  fillConvex(q, c);
}

void Painter::fillTriangle(Vec2 a, Vec2 b, Vec2 c, Rgba color) {
  vertex(a, color);
  vertex(b, color);
  vertex(c, color);
}

void Painter::fillConvex(std::span<const Vec2> p, Rgba c) {
  for (std::size_t i = 1; i + 1 < p.size(); ++i) fillTriangle(p[0], p[i], p[i + 1], c);
}

void Painter::line(Vec2 a, Vec2 b, float width, Rgba c) {
  const Vec2 d = b - a;
  const float len = length(d);
  if (len <= 0) return;
  const Vec2 n = Vec2{-d.y / len, d.x / len} * (width * 0.5f);
  const Vec2 q[4] = {a + n, b + n, b - n, a - n};
  fillConvex(q, c);
}

void Painter::polyline(std::span<const Vec2> p, float width, Rgba c, bool closed) {
  if (p.size() < 2) return;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i + 1 < n; ++i) line(p[i], p[i + 1], width, c);
  if (closed) line(p[n - 1], p[0], width, c);
  if (width <= 1.5f) return;  // joins of hairlines are invisible
  const std::size_t first = closed ? 0 : 1, last = closed ? n : n - 1;
  for (std::size_t i = first; i < last; ++i) fillCircle(p[i], width * 0.5f, c);
}

void Painter::dashedPolyline(std::span<const Vec2> p, float width, float dash, float gap, Rgba c, bool closed) {
  if (p.size() < 2 || dash <= 0) return;
  std::vector<Vec2> pts(p.begin(), p.end());
  if (closed) pts.push_back(p[0]);
  float phase = 0;  // distance into the current dash+gap period
  const float period = dash + std::max(gap, 0.0f);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i], d = pts[i + 1] - a;
    const float len = length(d);
    float s = 0;
    while (s < len) {
      const bool on = phase < dash;
      const float step = std::min(len - s, on ? dash - phase : period - phase);
      if (on) line(a + d * (s / len), a + d * ((s + step) / len), width, c);
      s += step;
      phase += step;
      if (phase >= period) phase -= period;
    }
  }
}

int Painter::circleSegments(float radius) {
  return std::clamp(static_cast<int>(std::ceil(2 * std::numbers::pi_v<float> * radius / 3.0f)), 12, 128);
}

void Painter::fillCircle(Vec2 center, float radius, Rgba c) {
  const int n = circleSegments(radius);
  Vec2 prev{center.x + radius, center.y};
  for (int i = 1; i <= n; ++i) {
    const float a = 2 * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(n);
    const Vec2 next{center.x + radius * std::cos(a), center.y + radius * std::sin(a)};
    fillTriangle(center, prev, next, c);
    prev = next;
  }
}

void Painter::ring(Vec2 center, float radius, float width, Rgba c) {
  const int n = circleSegments(radius);
  const float r0 = std::max(0.0f, radius - width * 0.5f), r1 = radius + width * 0.5f;
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(n);
    const float a1 = 2 * std::numbers::pi_v<float> * static_cast<float>(i + 1) / static_cast<float>(n);
    const Vec2 u0{std::cos(a0), std::sin(a0)}, u1{std::cos(a1), std::sin(a1)};
    const Vec2 q[4] = {center + u0 * r0, center + u0 * r1, center + u1 * r1, center + u1 * r0};
    fillConvex(q, c);
  }
}

void Painter::arrowhead(Vec2 tip, Vec2 direction, float len, Rgba c) {
  const float d = length(direction);
  if (d <= 0) return;
  const Vec2 u = direction * (1.0f / d), n{-u.y, u.x};
  const Vec2 base = tip - u * len;
  fillTriangle(tip, base + n * (len * 0.45f), base - n * (len * 0.45f), c);
}

void Painter::strokeRect(const PixelRect& r, float width, Rgba c) {
  const float h = width * 0.5f;
  fillRect({r.x0 - h, r.y0 - h, r.x1 + h, r.y0 + h}, c);
  fillRect({r.x0 - h, r.y1 - h, r.x1 + h, r.y1 + h}, c);
  fillRect({r.x0 - h, r.y0 + h, r.x0 + h, r.y1 - h}, c);
  fillRect({r.x1 - h, r.y0 + h, r.x1 + h, r.y1 - h}, c);
}

void Painter::text(std::string_view utf8, Vec2 pos, int size_px, Rgba c, HAlign h, VAlign v) {
  const std::u32string s = decodeUtf8(utf8);
  if (s.empty()) return;
  float x = pos.x, y = pos.y;
  if (h != HAlign::kLeft) {
    const float w = static_cast<float>(font_.textWidth(utf8, size_px));
    x -= h == HAlign::kCenter ? w * 0.5f : w;
  }
  const FontMetrics m = font_.metrics(size_px);
  if (v == VAlign::kTop) y += static_cast<float>(m.ascender);
  if (v == VAlign::kBottom) y -= static_cast<float>(m.descender);
  // Centre on the height of the digits and capitals, which is what the eye aligns.
  if (v == VAlign::kMiddle) y += static_cast<float>(font_.glyph(U'0', size_px).top) * 0.5f;
  int pen = static_cast<int>(std::lround(x));
  const int baseline = static_cast<int>(std::lround(y));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) pen += font_.kerning(s[i - 1], s[i], size_px);
    const Glyph& g = font_.glyph(s[i], size_px);
    if (g.width > 0 && g.height > 0) {
      const float x0 = static_cast<float>(pen + g.left), y0 = static_cast<float>(baseline - g.top);
      const float x1 = x0 + static_cast<float>(g.width), y1 = y0 + static_cast<float>(g.height);
      const float u0 = static_cast<float>(g.atlas_x), v0 = static_cast<float>(g.atlas_y);
      const float u1 = u0 + static_cast<float>(g.width), v1 = v0 + static_cast<float>(g.height);
      const Vertex q[4] = {{x0, y0, u0, v0, c.r, c.g, c.b, c.a},
                           {x1, y0, u1, v0, c.r, c.g, c.b, c.a},
                           {x1, y1, u1, v1, c.r, c.g, c.b, c.a},
                           {x0, y1, u0, v1, c.r, c.g, c.b, c.a}};
      for (int k : {0, 1, 2, 0, 2, 3}) vertices_.push_back(q[k]);
    }
    pen += g.advance;
  }
}

void Painter::textUp(std::string_view utf8, Vec2 pos, int size_px, Rgba c) {
  const std::u32string s = decodeUtf8(utf8);
  // A glyph point (dx right, dy down) of horizontal text lands at
  // (x + dy, y - dx): a quarter turn keeps texels aligned with pixels.
  int pen = static_cast<int>(std::lround(pos.y + static_cast<float>(font_.textWidth(utf8, size_px)) * 0.5f));
  const int baseline = static_cast<int>(std::lround(pos.x));
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i > 0) pen -= font_.kerning(s[i - 1], s[i], size_px);
    const Glyph& g = font_.glyph(s[i], size_px);
    if (g.width > 0 && g.height > 0) {
      const float xa = static_cast<float>(baseline - g.top), xb = xa + static_cast<float>(g.height);
      const float ya = static_cast<float>(pen - g.left), yb = ya - static_cast<float>(g.width);
      const float u0 = static_cast<float>(g.atlas_x), v0 = static_cast<float>(g.atlas_y);
      const float u1 = u0 + static_cast<float>(g.width), v1 = v0 + static_cast<float>(g.height);
      // Corners: glyph top-left, top-right, bottom-right, bottom-left.
      const Vertex q[4] = {{xa, ya, u0, v0, c.r, c.g, c.b, c.a},
                           {xa, yb, u1, v0, c.r, c.g, c.b, c.a},
                           {xb, yb, u1, v1, c.r, c.g, c.b, c.a},
                           {xb, ya, u0, v1, c.r, c.g, c.b, c.a}};
      for (int k : {0, 1, 2, 0, 2, 3}) vertices_.push_back(q[k]);
    }
    pen -= g.advance;
  }
}

std::vector<std::string> Painter::wrap(std::string_view utf8, int size_px, float width_px) {
  std::vector<std::string> lines;
  std::string current;
  std::size_t i = 0;
  while (i < utf8.size()) {
    std::size_t j = utf8.find(' ', i);
    if (j == std::string_view::npos) j = utf8.size();
    const std::string word(utf8.substr(i, j - i));
    const std::string candidate = current.empty() ? word : current + " " + word;
    if (!current.empty() && static_cast<float>(font_.textWidth(candidate, size_px)) > width_px) {
      lines.push_back(current);
      current = word;
    } else {
      current = candidate;
    }
    i = j + 1;
  }
  if (!current.empty()) lines.push_back(current);
  return lines;
}

}  // namespace stplan::render::internal
