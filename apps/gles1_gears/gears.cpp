// Three meshing gears, lit by one light, drawn in stereo through plain OpenGL ES 1.1 and EGL: a
// classic fixed-function program, built once against gazelight's libGLESv1_CM/libEGL (window
// surfaces on its displays) and once against Mesa's (pbuffer only) for comparisons.
//
//   gazelight-gears [--hmd NAME|FILE] [--display SPEC] [--frames N] [--pbuffer] [--times]
//
// --display: "png:DIR" (default png:out/gears), "fbdev[...]", "kms[...]" (gazelight only);
// --pbuffer: draw off-screen (no display); --times: print the frames' p50/p99/max in ms.
#include <EGL/egl.h>
#include <GLES/gl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "gazelight/gles1/stereo.h"
#include "gears_frame.hpp"
#ifdef GEARS_GAZELIGHT_WINDOW
#include "gazelight/gles1/egl_window.h"
#endif

namespace {

struct Options {
  std::string hmd = "v8";
  std::string display = "png:out/gears";
  int frames = 120;
  bool pbuffer = false;
  bool times = false;
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--hmd" && has_value) {
      o.hmd = argv[++i];
    } else if (arg == "--display" && has_value) {
      o.display = argv[++i];
    } else if (arg == "--frames" && has_value) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || n < 1 || n > 1000000) {
        std::fprintf(stderr, "gazelight-gears: --frames takes 1 to 1000000\n");
        return false;
      }
      o.frames = static_cast<int>(n);
    } else if (arg == "--pbuffer") {
      o.pbuffer = true;
    } else if (arg == "--times") {
      o.times = true;
    } else {
      std::fprintf(
          stderr,
          "usage: gazelight-gears [--hmd NAME|FILE] [--display SPEC] [--frames N] [--pbuffer] [--times]\n");
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) return 2;
  gazelight_stereo stereo{};
  if (gazelight_stereo_for_hmd(options.hmd.c_str(), 1.0f, 60.0f, &stereo) != 0) return 2;

  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY || eglInitialize(display, nullptr, nullptr) != EGL_TRUE) {
    std::fprintf(stderr, "gazelight-gears: eglInitialize failed (0x%04x)\n", eglGetError());
    return 1;
  }
  const EGLint surface_type = options.pbuffer ? EGL_PBUFFER_BIT : EGL_WINDOW_BIT;
  const EGLint wanted[] = {EGL_RED_SIZE,
                           8,
                           EGL_GREEN_SIZE,
                           8,
                           EGL_BLUE_SIZE,
                           8,
                           EGL_DEPTH_SIZE,
                           16,
                           EGL_SURFACE_TYPE,
                           surface_type,
                           EGL_RENDERABLE_TYPE,
                           EGL_OPENGL_ES_BIT,
                           EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (eglChooseConfig(display, wanted, &config, 1, &configs) != EGL_TRUE || configs < 1) {
    std::fprintf(stderr, "gazelight-gears: no RGBA8 + depth GL ES 1 configuration\n");
    return 1;
  }
  EGLSurface surface = EGL_NO_SURFACE;
#ifdef GEARS_GAZELIGHT_WINDOW
  gazelight_egl_window window{options.display.c_str(), stereo.frame_width, stereo.frame_height};
  if (!options.pbuffer)
    surface = eglCreateWindowSurface(display, config, gazelight_egl_native_window(&window), nullptr);
#else
  if (!options.pbuffer) {
    std::fprintf(stderr, "gazelight-gears: this build draws to a pbuffer only (--pbuffer)\n");
    return 2;
  }
#endif
  if (options.pbuffer) {
    const EGLint size[] = {EGL_WIDTH, stereo.frame_width, EGL_HEIGHT, stereo.frame_height, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, size);
  }
  if (surface == EGL_NO_SURFACE) {
    std::fprintf(stderr, "gazelight-gears: no surface (0x%04x)\n", eglGetError());
    return 2;
  }
  eglBindAPI(EGL_OPENGL_ES_API);
  const EGLint version[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, version);
  if (context == EGL_NO_CONTEXT || eglMakeCurrent(display, surface, surface, context) != EGL_TRUE) {
    std::fprintf(stderr, "gazelight-gears: no GL ES 1 context (0x%04x)\n", eglGetError());
    return 1;
  }

  const std::vector<gazelight::gears::Gear> gears = gazelight::gears::make_gears();
  gazelight::gears::set_up_gl_state();

  std::vector<double> frame_ms;
  frame_ms.reserve(static_cast<size_t>(options.frames));
  const bool progress = isatty(2) != 0 && options.frames > 60;
  for (int frame = 0; frame < options.frames; ++frame) {
    const auto start = std::chrono::steady_clock::now();
    const float angle = 2.0f * static_cast<float>(frame);  // degrees: 120 degrees per second at 60 Hz
    const int eyes_this_frame = stereo.frame_sequential != 0 ? 1 : 2;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < eyes_this_frame; ++k) {
      const gazelight_stereo_eye& eye = stereo.eyes[stereo.frame_sequential != 0 ? frame % 2 : k];
      gazelight::gears::draw_eye(gears, eye, angle);
    }
    if (eglSwapBuffers(display, surface) != EGL_TRUE) {
      std::fprintf(stderr, "gazelight-gears: eglSwapBuffers failed (0x%04x) at frame %d\n", eglGetError(),
                   frame);
      return 1;
    }
    glFinish();
    frame_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    if (progress && frame % 30 == 0) std::fprintf(stderr, "\rframe %d/%d", frame, options.frames);
  }
  if (progress) std::fprintf(stderr, "\r%30s\r", "");
  const GLenum error = glGetError();
  std::sort(frame_ms.begin(), frame_ms.end());
  const auto rank = [&](size_t percent) {
    return frame_ms[std::min(frame_ms.size() - 1, percent * frame_ms.size() / 100)];
  };
  std::printf("gazelight-gears: %d frames of %dx%d (%s), GL error 0x%04x\n", options.frames,
              stereo.frame_width, stereo.frame_height, options.hmd.c_str(), error);
  if (options.times)
    std::printf("frame ms: p50 %.3f p99 %.3f max %.3f\n", rank(50), rank(99), frame_ms.back());
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglDestroySurface(display, surface);
  eglTerminate(display);
  return error == GL_NO_ERROR ? 0 : 1;
}
