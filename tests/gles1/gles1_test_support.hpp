// An EGL pbuffer with a current GL ES 1.1 context for the tests of libGLESv1_CM / libEGL, and the
// surface read back with glReadPixels.
#pragma once

#include <EGL/egl.h>
#include <GLES/gl.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace gazelight::gles1::test {

class PbufferContext {
 public:
  PbufferContext(int width, int height) : width_(width), height_(height) {
    display_ = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    eglInitialize(display_, nullptr, nullptr);
    const EGLint attributes[] = {EGL_RED_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 16,
                                 EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_ES_BIT,
                                 EGL_NONE};
    EGLint count = 0;
    eglChooseConfig(display_, attributes, &config_, 1, &count);
    const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(display_, config_, size);
    const EGLint version[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    context_ = eglCreateContext(display_, config_, EGL_NO_CONTEXT, version);
    made_current_ = eglMakeCurrent(display_, surface_, surface_, context_) == EGL_TRUE;
  }
  ~PbufferContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglDestroySurface(display_, surface_);
  }
  PbufferContext(const PbufferContext&) = delete;
  PbufferContext& operator=(const PbufferContext&) = delete;

  bool ready() const { return made_current_; }
  /// Pixel (x, y) in GL's window coordinates (origin bottom left).
  std::array<uint8_t, 4> pixel(int x, int y) const {
    std::array<uint8_t, 4> p{};
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p.data());
    return p;
  }
  std::vector<uint8_t> read_all() const {
    std::vector<uint8_t> rgba(static_cast<size_t>(width_) * height_ * 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    return rgba;
  }
  EGLDisplay display() const { return display_; }
  EGLSurface surface() const { return surface_; }

 private:
  int width_, height_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLConfig config_ = nullptr;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
  bool made_current_ = false;
};

}  // namespace gazelight::gles1::test
