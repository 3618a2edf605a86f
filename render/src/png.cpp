// PNG through libpng: the classic API for writing (one compression pass,
// fixed settings, so bytes are reproducible) and the simplified API for reading.
#include "stplan/render/png.h"

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include <png.h>

#include "stplan/io/io.h"

namespace stplan::render {
namespace {

void appendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void flushNothing(png_structp) {}

}  // namespace

std::string encodePng(const Image& image) {
  if (image.empty()) throw std::invalid_argument("encodePng: empty image");
  const bool rgb = image.opaque();
  std::vector<std::uint8_t> packed;
  if (rgb) {
    // Dropping the constant alpha channel makes the file about a quarter smaller.
    packed.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t i = 0, j = 0; i < image.pixels.size(); i += 4, j += 3) {
      packed[j] = image.pixels[i];
      packed[j + 1] = image.pixels[i + 1];
      packed[j + 2] = image.pixels[i + 2];
    }
  }
  const std::uint8_t* data = rgb ? packed.data() : image.pixels.data();
  const std::size_t stride = static_cast<std::size_t>(image.width) * (rgb ? 3 : 4);
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) rows[y] = const_cast<png_bytep>(data + y * stride);

  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) throw std::runtime_error("encodePng: out of memory");
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("encodePng: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("encodePng: libpng failed");
  }
  png_set_write_fn(png, &out, appendToString, flushNothing);
  png_set_IHDR(png, info, image.width, image.height, 8, rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void writePng(const std::string& path, const Image& image) { io::writeFileAtomic(path, encodePng(image)); }

Image decodePng(const std::string& bytes) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size())) {
    throw std::runtime_error(std::string("decodePng: ") + img.message);
  }
  img.format = PNG_FORMAT_RGBA;
  Image out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.pixels.data(), 0, nullptr)) {
    const std::string message = img.message;
    png_image_free(&img);
    throw std::runtime_error("decodePng: " + message);
  }
  return out;
}

Image readPng(const std::string& path) { return decodePng(io::readFile(path)); }

}  // namespace stplan::render
