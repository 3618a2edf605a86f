// A picture of simple charts: text through the project's OSMesa renderer
// (render::Renderer, a Page of TextItems: FreeType glyphs, the same fonts
// as every other picture of stplan), then filled rectangles, lines and dots
// painted onto the rendered image. render's public interface draws scenes
// and text, not free shapes, so the few shapes charts need live here.
#pragma once

#include <string>
#include <vector>

#include "stplan/render/image.h"
#include "stplan/render/renderer.h"

namespace stplan::stress::internal {

class ChartPage {
 public:
  ChartPage(int width, int height);

  int width() const { return page_.width; }
  int height() const { return page_.height; }

  /// A text block in `box` (px), wrapped at its width.
  void text(const render::Box& box, const std::string& text, int size_px, render::Rgba color, bool center = false);
  /// Axis-aligned rectangle between the corners (px, any order), edges
  /// anti-aliased by their pixel coverage.
  void rect(double x0, double y0, double x1, double y1, render::Rgba color);
  /// A segment of `width` px with round ends, anti-aliased.
  void line(double x0, double y0, double x1, double y1, double width, render::Rgba color);
  void disc(double x, double y, double radius, render::Rgba color);

  /// Renders the text, then paints the shapes in the order they were added.
  render::Image render(render::Renderer& renderer) const;

 private:
  struct Shape {
    enum Kind { kRect, kLine } kind;
    double x0, y0, x1, y1, width;
    render::Rgba color;
  };
  render::Page page_;
  std::vector<Shape> shapes_;
};

}  // namespace stplan::stress::internal
