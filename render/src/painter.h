// 2D drawing primitives on the GL context, in pixel coordinates (origin at
// the top-left corner, y downwards). Everything is batched into one
// triangle list that samples the font atlas: untextured shapes sample its
// solid block, so shapes and text keep their drawing order in one draw call.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "font.h"
#include "gl.h"
#include "stplan/render/image.h"

namespace stplan::render::internal {

struct Vec2 {
  float x = 0, y = 0;
};

struct PixelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< px, top-left and bottom-right corners
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kBaseline, kTop, kMiddle, kBottom };

/// Colour with its alpha scaled by `alpha` (0..1).
Rgba withAlpha(Rgba c, float alpha);
/// Linear mix: 0 gives `a`, 1 gives `b`.
Rgba mix(Rgba a, Rgba b, float f);

class Painter {
 public:
  explicit Painter(Font& font) : font_(font) {}
  ~Painter();
  Painter(const Painter&) = delete;
  Painter& operator=(const Painter&) = delete;

  /// Starts drawing on the bound framebuffer of width x height px.
  void begin(int width, int height);
  /// Draws everything batched so far (call before reading the frame).
  void flush();

  /// Restricts drawing to `rect` (px); flushes first.
  void clip(const PixelRect& rect);
  void unclip();

  void fillRect(const PixelRect& rect, Rgba c);
  void fillTriangle(Vec2 a, Vec2 b, Vec2 c, Rgba color);
  /// Convex polygon, vertices in order (either winding).
  void fillConvex(std::span<const Vec2> points, Rgba c);
  void line(Vec2 a, Vec2 b, float width, Rgba c);
  /// Segments with round joins (overlaps blend twice: use opaque colours).
  void polyline(std::span<const Vec2> points, float width, Rgba c, bool closed = false);
  /// Dashed polyline; the dash pattern runs on across vertices.
  void dashedPolyline(std::span<const Vec2> points, float width, float dash, float gap, Rgba c,
                      bool closed = false);
  void fillCircle(Vec2 center, float radius, Rgba c);
  void ring(Vec2 center, float radius, float width, Rgba c);
  /// Filled arrowhead with its tip at `tip`, pointing along `direction`.
  void arrowhead(Vec2 tip, Vec2 direction, float length, Rgba c);
  void strokeRect(const PixelRect& rect, float width, Rgba c);

  /// One line of text with its anchor at `pos`; the anchor is snapped to
  /// whole pixels so glyph bitmaps map 1:1 onto pixels (crisp text).
  void text(std::string_view utf8, Vec2 pos, int size_px, Rgba c, HAlign h = HAlign::kLeft,
            VAlign v = VAlign::kBaseline);
  /// Text reading upwards (rotated a quarter turn counter-clockwise), centred
  /// on `pos` along its length; the baseline is the vertical line x = pos.x
  /// and the glyphs stand to its left.
  void textUp(std::string_view utf8, Vec2 pos, int size_px, Rgba c);
  int textWidth(std::string_view utf8, int size_px) { return font_.textWidth(utf8, size_px); }
  FontMetrics metrics(int size_px) { return font_.metrics(size_px); }
  /// Splits `utf8` into lines no wider than `width_px` at spaces.
  std::vector<std::string> wrap(std::string_view utf8, int size_px, float width_px);

  Font& font() { return font_; }

 private:
  struct Vertex {
    float x, y, u, v;
    std::uint8_t r, g, b, a;
  };
  void vertex(Vec2 p, Rgba c) { vertices_.push_back({p.x, p.y, 1.0f, 1.0f, c.r, c.g, c.b, c.a}); }
  void uploadAtlas();
  static int circleSegments(float radius);

  Font& font_;
  std::vector<Vertex> vertices_;
  int width_ = 0, height_ = 0;
  GLuint texture_ = 0;
  std::uint64_t uploaded_generation_ = 0;
  int uploaded_height_ = 0;
};

}  // namespace stplan::render::internal
