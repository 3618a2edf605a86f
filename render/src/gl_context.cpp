#include "gl_context.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#if defined(__SANITIZE_ADDRESS__)  // GCC
#define STPLAN_RENDER_ASAN 1
#elif defined(__has_feature)  // Clang
#if __has_feature(address_sanitizer)
#define STPLAN_RENDER_ASAN 1
#endif
#endif
#ifdef STPLAN_RENDER_ASAN
// OSMesa keeps the records of the buffers passed to OSMesaMakeCurrent in a
// global list that nothing frees (Mesa 22), about 1 KB per process. It lives
// here, in an object every renderer links, so every program using the
// renderer gets it; a program of its own suppressions must list this too.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
// And without the "Suppressions used" table at exit: a command's stderr
// stays the one line it printed.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace stplan::render::internal {

GlContext::GlContext(int samples) : dummy_(4 * 4 * 4), requested_samples_(std::max(1, samples)) {
  loadOpenGl();
  // The compatibility profile keeps the fixed-function pipeline, which is all
  // a 2D plot needs; OSMesa on llvmpipe grants a 4.5 compatibility context.
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.0 compatibility context");
  makeCurrent();
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(requested_samples_, 1, std::max(1, static_cast<int>(max_samples)));
}

GlContext::~GlContext() {
  if (ctx_) {
    makeCurrent();
    release();
    OSMesaDestroyContext(ctx_);
  }
}

void GlContext::makeCurrent() {
  if (OSMesaGetCurrentContext() == ctx_) return;
  if (!OSMesaMakeCurrent(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

std::string GlContext::description() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

void GlContext::release() {
  if (draw_fbo_) glDeleteFramebuffers(1, &draw_fbo_);
  if (resolve_fbo_) glDeleteFramebuffers(1, &resolve_fbo_);
  if (draw_color_) glDeleteRenderbuffers(1, &draw_color_);
  if (draw_depth_) glDeleteRenderbuffers(1, &draw_depth_);
  if (resolve_color_) glDeleteRenderbuffers(1, &resolve_color_);
  draw_fbo_ = resolve_fbo_ = draw_color_ = draw_depth_ = resolve_color_ = 0;
  width_ = height_ = 0;
}

void GlContext::allocate(int width, int height) {
  release();
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " exceeds the OpenGL limit of " + std::to_string(max_size) + " px");
  }
  const int samples = samples_ > 1 ? samples_ : 0;
  glGenRenderbuffers(1, &draw_color_);
  glBindRenderbuffer(GL_RENDERBUFFER, draw_color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &draw_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, draw_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &draw_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draw_depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw std::runtime_error("OpenGL: the multisample framebuffer is incomplete");
  }
  if (samples > 0) {
    // The driver may round the sample count; what it granted is what counts.
    GLint granted = 0;
    glBindRenderbuffer(GL_RENDERBUFFER, draw_color_);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &granted);
    samples_ = std::max(1, static_cast<int>(granted));
    glGenRenderbuffers(1, &resolve_color_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &resolve_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release();
      throw std::runtime_error("OpenGL: the resolve framebuffer is incomplete");
    }
  }
  width_ = width;
  height_ = height;
}

void GlContext::begin(int width, int height, Rgba background) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  makeCurrent();
  if (width != width_ || height != height_) allocate(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f, background.a / 255.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Image GlContext::finish() {
  makeCurrent();
  glDisable(GL_SCISSOR_TEST);
  GLuint read_fbo = draw_fbo_;
  if (resolve_fbo_) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    read_fbo = resolve_fbo_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  readback_.resize(row * height_);
  // glReadPixels waits for the rasteriser (llvmpipe fills buffers lazily).
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, readback_.data());
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL: reading the frame back failed");
  Image image;
  image.width = width_;
  image.height = height_;
  image.pixels.resize(readback_.size());
  // OpenGL rows run bottom-up; images here run top-down.
  for (int y = 0; y < height_; ++y) {
    std::memcpy(&image.pixels[y * row], &readback_[(height_ - 1 - y) * row], row);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  return image;
}

}  // namespace stplan::render::internal
