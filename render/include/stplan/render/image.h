// RGBA images as the renderer hands them out: 8 bits per channel, rows from
// top to bottom (the OpenGL buffer is bottom-up; the renderer flips it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace stplan::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

/// "#rrggbb" for messages and test output.
std::string toHex(const Rgba& c);

struct Image {
  int width = 0;   ///< px
  int height = 0;  ///< px
  std::vector<std::uint8_t> pixels;  ///< width * height * 4 bytes, RGBA, top row first

  Image() = default;
  Image(int w, int h, Rgba fill = {255, 255, 255, 255});

  bool empty() const { return width == 0 || height == 0; }
  /// Pixel (x, y), x to the right and y downwards from the top-left corner.
  /// Precondition: 0 <= x < width, 0 <= y < height.
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
  /// True when every pixel has alpha 255.
  bool opaque() const;
};

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped.
void blit(const Image& src, Image& dst, int x, int y);

}  // namespace stplan::render
