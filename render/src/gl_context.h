// An OSMesa context (no X, no EGL) with an offscreen multisample framebuffer.
#pragma once

#include <string>
#include <vector>

#include "gl.h"
#include "stplan/render/image.h"

namespace stplan::render::internal {

/// Owns the OSMesa context and the framebuffer objects. Drawing goes into a
/// multisample FBO (OSMesa's own buffer has no samples), which finish()
/// resolves with a blit and reads back. Not thread-safe; one frame at a time.
class GlContext {
 public:
  /// `samples` <= 1 disables multisampling; larger values are clamped to
  /// GL_MAX_SAMPLES. Throws std::runtime_error when OSMesa fails.
  explicit GlContext(int samples);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes the context current and binds a framebuffer of width x height px
  /// (colour + depth), cleared to `background` with depth 1.
  void begin(int width, int height, Rgba background);
  /// Resolves the samples, waits for the rasteriser and returns the frame
  /// with its top row first.
  Image finish();

  /// Samples per pixel actually granted by the driver (1: none).
  int samples() const { return samples_; }
  /// GL_RENDERER and GL_VERSION, for reports.
  std::string description() const;
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void makeCurrent();
  void allocate(int width, int height);
  void release();

  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> dummy_;  // OSMesa needs a buffer; drawing never touches it
  int requested_samples_ = 1;
  int samples_ = 1;
  int width_ = 0, height_ = 0;
  GLuint draw_fbo_ = 0, draw_color_ = 0, draw_depth_ = 0;
  GLuint resolve_fbo_ = 0, resolve_color_ = 0;
  std::vector<std::uint8_t> readback_;
};

}  // namespace stplan::render::internal
