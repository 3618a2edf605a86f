#include "font.h"

#include <algorithm>
#include <stdexcept>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace stplan::render::internal {
namespace {

FT_Face asFace(void* p) { return static_cast<FT_Face>(p); }

constexpr int kMaxAtlasHeight = 4096;
constexpr int kPadding = 1;  // texels between glyphs, so neighbours never bleed

}  // namespace

std::u32string decodeUtf8(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xe ? 2 : (c >> 3) == 0x1e ? 3 : -1;
    if (extra < 0 || i + extra >= text.size()) {  // bad lead byte or cut-off sequence
      out.push_back(0xfffd);
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3f >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(text[i + k]);
      if ((cc & 0xc0) != 0x80) ok = false;
      cp = (cp << 6) | (cc & 0x3f);
    }
    out.push_back(ok ? cp : 0xfffd);
    i += ok ? extra + 1 : 1;
  }
  return out;
}

Font::Font(const std::string& path) {
  atlas_.assign(static_cast<std::size_t>(atlas_width_) * atlas_height_, 0);
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib) != 0) throw std::runtime_error("FreeType: cannot initialise");
  library_ = lib;
  FT_Face face = nullptr;
  if (FT_New_Face(lib, path.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(lib);
    throw std::runtime_error(path + ": FreeType cannot load this font (install fonts-dejavu-core)");
  }
  face_ = face;
  // The solid block that untextured geometry samples.
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) atlas_[y * atlas_width_ + x] = 255;
  }
}

Font::~Font() {
  if (face_) FT_Done_Face(asFace(face_));
  if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

void Font::setSize(int size_px) {
  if (size_px == current_size_) return;
  if (FT_Set_Pixel_Sizes(asFace(face_), 0, static_cast<FT_UInt>(size_px)) != 0) {
    throw std::runtime_error("FreeType: cannot set the size " + std::to_string(size_px) + " px");
  }
  current_size_ = size_px;
}

void Font::place(int w, int h, int& x, int& y) {
  if (w + kPadding > atlas_width_) throw std::runtime_error("FreeType: glyph wider than the atlas");
  if (shelf_x_ + w + kPadding > atlas_width_) {
    shelf_y_ += shelf_h_ + kPadding;
    shelf_x_ = 0;
    shelf_h_ = 0;
  }
  while (shelf_y_ + h + kPadding > atlas_height_) {
    if (atlas_height_ * 2 > kMaxAtlasHeight) throw std::runtime_error("FreeType: glyph atlas is full");
    atlas_height_ *= 2;
    atlas_.resize(static_cast<std::size_t>(atlas_width_) * atlas_height_, 0);
  }
  x = shelf_x_;
  y = shelf_y_;
  shelf_x_ += w + kPadding;
  shelf_h_ = std::max(shelf_h_, h);
}

const Glyph& Font::glyph(char32_t codepoint, int size_px) {
  const auto key = std::make_pair(size_px, codepoint);
  if (auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;
  setSize(size_px);
  FT_Face face = asFace(face_);
  if (FT_Load_Char(face, codepoint, FT_LOAD_RENDER) != 0 && FT_Load_Char(face, 0xfffd, FT_LOAD_RENDER) != 0) {
    throw std::runtime_error("FreeType: cannot render U+" + std::to_string(static_cast<unsigned>(codepoint)));
  }
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bm = slot->bitmap;
  Glyph g;
  g.width = static_cast<int>(bm.width);
  g.height = static_cast<int>(bm.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
  if (g.width > 0 && g.height > 0) {
    place(g.width, g.height, g.atlas_x, g.atlas_y);
    for (int row = 0; row < g.height; ++row) {
      const unsigned char* src = bm.pitch >= 0 ? bm.buffer + row * bm.pitch
                                               : bm.buffer + (g.height - 1 - row) * -bm.pitch;
      std::uint8_t* dst = &atlas_[(static_cast<std::size_t>(g.atlas_y) + row) * atlas_width_ + g.atlas_x];
      if (bm.pixel_mode == FT_PIXEL_MODE_GRAY) {
        std::copy(src, src + g.width, dst);
      } else if (bm.pixel_mode == FT_PIXEL_MODE_MONO) {
        for (int col = 0; col < g.width; ++col) dst[col] = (src[col >> 3] & (0x80 >> (col & 7))) ? 255 : 0;
      }
    }
    ++generation_;
  }
  return glyphs_.emplace(key, g).first->second;
}

int Font::kerning(char32_t left, char32_t right, int size_px) {
  FT_Face face = asFace(face_);
  if (!FT_HAS_KERNING(face)) return 0;
  setSize(size_px);
  FT_Vector delta{0, 0};
  FT_Get_Kerning(face, FT_Get_Char_Index(face, left), FT_Get_Char_Index(face, right), FT_KERNING_DEFAULT, &delta);
  return static_cast<int>((delta.x + 32) >> 6);
}

FontMetrics Font::metrics(int size_px) {
  if (auto it = metrics_.find(size_px); it != metrics_.end()) return it->second;
  setSize(size_px);
  const FT_Size_Metrics& m = asFace(face_)->size->metrics;
  FontMetrics fm;
  fm.ascender = static_cast<int>((m.ascender + 63) >> 6);
  fm.descender = static_cast<int>((-m.descender + 63) >> 6);
  fm.line_height = static_cast<int>((m.height + 32) >> 6);
  return metrics_.emplace(size_px, fm).first->second;
}

int Font::textWidth(std::string_view utf8, int size_px) {
  const std::u32string text = decodeUtf8(utf8);
  int width = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i > 0) width += kerning(text[i - 1], text[i], size_px);
    width += glyph(text[i], size_px).advance;
  }
  return width;
}

}  // namespace stplan::render::internal
