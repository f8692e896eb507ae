// libEGL's start-up sequence as GL ES programs run it, and its errors.
#include <EGL/egl.h>
#include <GLES/gl.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>

#include "cli_run.hpp"
#include "gazelight/gles1/egl_window.h"
#include "gazelight/platform/image_io.hpp"

namespace {

TEST(Egl, StartsUpWithAPbufferAndAnEs1Context) {
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  ASSERT_NE(display, EGL_NO_DISPLAY);
  EGLint major = 0, minor = 0;
  ASSERT_EQ(eglInitialize(display, &major, &minor), EGL_TRUE);
  EXPECT_EQ(major, 1);
  EXPECT_EQ(minor, 4);
  EXPECT_STREQ(eglQueryString(display, EGL_CLIENT_APIS), "OpenGL_ES");
  const EGLint wanted[] = {EGL_RED_SIZE,
                           8,
                           EGL_GREEN_SIZE,
                           8,
                           EGL_BLUE_SIZE,
                           8,
                           EGL_DEPTH_SIZE,
                           16,
                           EGL_SURFACE_TYPE,
                           EGL_PBUFFER_BIT,
                           EGL_RENDERABLE_TYPE,
                           EGL_OPENGL_ES_BIT,
                           EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  ASSERT_EQ(eglChooseConfig(display, wanted, &config, 1, &count), EGL_TRUE);
  ASSERT_EQ(count, 1);
  EGLint depth = 0;
  EXPECT_EQ(eglGetConfigAttrib(display, config, EGL_DEPTH_SIZE, &depth), EGL_TRUE);
  EXPECT_EQ(depth, 24);
  const EGLint size[] = {EGL_WIDTH, 64, EGL_HEIGHT, 32, EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(display, config, size);
  ASSERT_NE(surface, EGL_NO_SURFACE);
  EGLint width = 0;
  EXPECT_EQ(eglQuerySurface(display, surface, EGL_WIDTH, &width), EGL_TRUE);
  EXPECT_EQ(width, 64);
  ASSERT_EQ(eglBindAPI(EGL_OPENGL_ES_API), EGL_TRUE);
  const EGLint version[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, version);
  ASSERT_NE(context, EGL_NO_CONTEXT);
  ASSERT_EQ(eglMakeCurrent(display, surface, surface, context), EGL_TRUE);
  EXPECT_EQ(eglGetCurrentContext(), context);
  EXPECT_EQ(eglGetCurrentSurface(EGL_DRAW), surface);
  EXPECT_EQ(eglSwapBuffers(display, surface), EGL_TRUE);
  EXPECT_EQ(eglGetError(), EGL_SUCCESS);
  EXPECT_EQ(eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT), EGL_TRUE);
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  EXPECT_EQ(eglDestroyContext(display, context), EGL_TRUE);
  EXPECT_EQ(eglDestroySurface(display, surface), EGL_TRUE);
}

TEST(Egl, RefusesWhatItDoesNotHaveWithEglErrors) {
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  ASSERT_EQ(eglInitialize(display, nullptr, nullptr), EGL_TRUE);
  EGLint count = -1;
  const EGLint es2[] = {EGL_RENDERABLE_TYPE, 0x0004 /* EGL_OPENGL_ES2_BIT */, EGL_NONE};
  ASSERT_EQ(eglChooseConfig(display, es2, nullptr, 0, &count), EGL_TRUE);
  EXPECT_EQ(count, 0) << "there is no GL ES 2 configuration";
  const EGLint bogus[] = {0x7777, 1, EGL_NONE};
  EXPECT_EQ(eglChooseConfig(display, bogus, nullptr, 0, &count), EGL_FALSE);
  EXPECT_EQ(eglGetError(), EGL_BAD_ATTRIBUTE);
  EXPECT_EQ(eglInitialize(reinterpret_cast<EGLDisplay>(0x1234), nullptr, nullptr), EGL_FALSE);
  EXPECT_EQ(eglGetError(), EGL_BAD_DISPLAY);
  EGLConfig config = nullptr;
  ASSERT_EQ(eglGetConfigs(display, &config, 1, &count), EGL_TRUE);
  const EGLint version2[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  EXPECT_EQ(eglCreateContext(display, config, EGL_NO_CONTEXT, version2), EGL_NO_CONTEXT);
  EXPECT_EQ(eglGetError(), EGL_BAD_MATCH);
  EXPECT_EQ(eglCreateContext(display, reinterpret_cast<EGLConfig>(0x99), EGL_NO_CONTEXT, nullptr),
            EGL_NO_CONTEXT);
  EXPECT_EQ(eglGetError(), EGL_BAD_CONFIG);
  const EGLint huge[] = {EGL_WIDTH, 100000, EGL_HEIGHT, 10, EGL_NONE};
  EXPECT_EQ(eglCreatePbufferSurface(display, config, huge), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_ALLOC);
  EXPECT_EQ(eglCreateWindowSurface(display, config, 0, nullptr), EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW) << "no gazelight_egl_window";
  gazelight_egl_window missing{"fbdev:/dev/no-such-fb", 64, 48};
  EXPECT_EQ(eglCreateWindowSurface(display, config, gazelight_egl_native_window(&missing), nullptr),
            EGL_NO_SURFACE);
  EXPECT_EQ(eglGetError(), EGL_BAD_NATIVE_WINDOW);
  EXPECT_EQ(eglSwapBuffers(display, reinterpret_cast<EGLSurface>(0x42)), EGL_FALSE);
  EXPECT_EQ(eglGetError(), EGL_BAD_SURFACE);
  EXPECT_EQ(eglBindAPI(0x30A2 /* EGL_OPENGL_API */), EGL_FALSE);
  EXPECT_EQ(eglGetError(), EGL_BAD_PARAMETER);
  EXPECT_EQ(eglGetError(), EGL_SUCCESS) << "reading the error clears it";
}

// A window surface on the PNG display: every eglSwapBuffers writes the frame as it was drawn.
TEST(Egl, WindowSurfacesPresentOnGazelightDisplays) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("egl-window");
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  ASSERT_EQ(eglInitialize(display, nullptr, nullptr), EGL_TRUE);
  const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  ASSERT_EQ(eglChooseConfig(display, wanted, &config, 1, &count), EGL_TRUE);
  ASSERT_EQ(count, 1);
  const std::string spec = "png:" + (dir / "frames").string();
  gazelight_egl_window window{spec.c_str(), 64, 48};
  EGLSurface surface = eglCreateWindowSurface(display, config, gazelight_egl_native_window(&window), nullptr);
  ASSERT_NE(surface, EGL_NO_SURFACE) << eglGetError();
  const EGLint version[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, version);
  ASSERT_EQ(eglMakeCurrent(display, surface, surface, context), EGL_TRUE);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(eglSwapBuffers(display, surface), EGL_TRUE);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(eglSwapBuffers(display, surface), EGL_TRUE);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglDestroySurface(display, surface);
  for (const auto& [name, red, blue] :
       {std::tuple{"frame-000000.png", 255, 0}, std::tuple{"frame-000001.png", 0, 255}}) {
    gazelight::Result<gazelight::platform::RgbaImage> frame =
        gazelight::platform::load_image((dir / "frames" / name).string());
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(frame->width, 64);
    EXPECT_EQ(frame->height, 48);
    EXPECT_EQ(frame->rgba[0], red) << name;
    EXPECT_EQ(frame->rgba[2], blue) << name;
  }
}

}  // namespace
