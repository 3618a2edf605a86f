// Text through FreeType: glyphs of DejaVu Sans rasterised once per pixel size
// into one coverage atlas that the painter uploads as an alpha texture.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace stplan::render::internal {

struct Glyph {
  int atlas_x = 0, atlas_y = 0;  ///< top-left texel of the bitmap in the atlas
  int width = 0, height = 0;     ///< bitmap size, px
  int left = 0, top = 0;         ///< bitmap offset from the pen (top: up from the baseline), px
  int advance = 0;               ///< pen advance, px (hinted, so whole pixels)
};

struct FontMetrics {
  int ascender = 0;    ///< px above the baseline
  int descender = 0;   ///< px below the baseline (positive)
  int line_height = 0; ///< px between baselines
};

/// Decodes UTF-8; malformed bytes become U+FFFD.
std::u32string decodeUtf8(std::string_view text);

class Font {
 public:
  /// Throws std::runtime_error naming the file when FreeType cannot load it.
  explicit Font(const std::string& path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// The glyph of `codepoint` at `size_px` (pixel height of the em),
  /// rasterised on first use.
  const Glyph& glyph(char32_t codepoint, int size_px);
  /// Horizontal kerning between two glyphs, px (0 when the font has none).
  int kerning(char32_t left, char32_t right, int size_px);
  FontMetrics metrics(int size_px);
  /// Width of a single line of text, px.
  int textWidth(std::string_view utf8, int size_px);

  /// Coverage atlas, one byte per texel, rows top-down. Texels (0..1, 0..1)
  /// are fully covered: untextured shapes sample there.
  const std::vector<std::uint8_t>& atlas() const { return atlas_; }
  int atlasWidth() const { return atlas_width_; }
  int atlasHeight() const { return atlas_height_; }
  /// Changes whenever the atlas gains glyphs or grows.
  std::uint64_t generation() const { return generation_; }

 private:
  void setSize(int size_px);
  void place(int w, int h, int& x, int& y);

  void* library_ = nullptr;  // FT_Library, kept opaque so FreeType stays out of this header
  void* face_ = nullptr;     // FT_Face
  int current_size_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> glyphs_;
  std::map<int, FontMetrics> metrics_;
  std::vector<std::uint8_t> atlas_;
  int atlas_width_ = 1024, atlas_height_ = 256;
  int shelf_x_ = 4, shelf_y_ = 0, shelf_h_ = 4;
  std::uint64_t generation_ = 1;
};

/// DejaVu Sans from fonts-dejavu-core.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

}  // namespace stplan::render::internal
