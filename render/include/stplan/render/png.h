// PNG files through libpng. Encoding is deterministic (fixed compression
// settings, no time chunk), so the same image always gives the same bytes.
#pragma once

#include <string>

#include "stplan/render/image.h"

namespace stplan::render {

/// The PNG bytes of `image` (RGB when the image is opaque, RGBA otherwise).
std::string encodePng(const Image& image);
/// Writes atomically (temporary file and rename); io::InputError naming the
/// path when it cannot.
void writePng(const std::string& path, const Image& image);

/// Decodes any 8-bit PNG to RGBA; std::runtime_error for bad data.
Image decodePng(const std::string& bytes);
Image readPng(const std::string& path);

}  // namespace stplan::render
