#include "stplan/render/image.h"

#include <algorithm>
#include <cstdio>

namespace stplan::render {

std::string toHex(const Rgba& c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

Image::Image(int w, int h, Rgba fill) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4) {
  for (std::size_t i = 0; i < pixels.size(); i += 4) {
    pixels[i] = fill.r;
    pixels[i + 1] = fill.g;
    pixels[i + 2] = fill.b;
    pixels[i + 3] = fill.a;
  }
}

Rgba Image::at(int x, int y) const {
  const std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba c) {
  std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 4];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

bool Image::opaque() const {
  for (std::size_t i = 3; i < pixels.size(); i += 4) {
    if (pixels[i] != 255) return false;
  }
  return true;
}

void blit(const Image& src, Image& dst, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(dst.width, x + src.width);
  if (x0 >= x1) return;
  for (int row = std::max(0, y); row < std::min(dst.height, y + src.height); ++row) {
    const std::uint8_t* from = &src.pixels[(static_cast<std::size_t>(row - y) * src.width + (x0 - x)) * 4];
    std::uint8_t* to = &dst.pixels[(static_cast<std::size_t>(row) * dst.width + x0) * 4];
    std::copy(from, from + static_cast<std::size_t>(x1 - x0) * 4, to);
  }
}

}  // namespace stplan::render
