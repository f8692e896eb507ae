/* The native window gazelight's EGL takes in eglCreateWindowSurface: one of gazelight's display
 * backends, named as `gazelight run --display` names them — "png:DIR" (a PNG file per
 * eglSwapBuffers, the headless choice), "fbdev[:/dev/fbN][,...]" or "kms[:/dev/dri/cardN][,...]"
 * (docs/hmd-setup.md) — and the size the program draws. Each eglSwapBuffers converts the frame to
 * the display's format and presents it at the display's next refresh.
 *
 *   struct gazelight_egl_window window = {"png:out", 1280, 480};
 *   EGLSurface surface = eglCreateWindowSurface(display, config, gazelight_egl_native_window(&window), NULL);
 *
 * A display that cannot be opened makes eglCreateWindowSurface fail with EGL_BAD_NATIVE_WINDOW and
 * prints why on stderr ("gazelight EGL: fbdev /dev/fb0: ..."). The struct must stay alive while the
 * surface exists. */
#ifndef GAZELIGHT_GLES1_EGL_WINDOW_H
#define GAZELIGHT_GLES1_EGL_WINDOW_H

#include <EGL/egl.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct gazelight_egl_window { /* NOLINT(readability-identifier-naming): a C API's name */
  /** A display spec: "png:DIR", "fbdev..." or "kms...". */
  const char* display;
  /** The frame's size in pixels (16 … 4096 each). */
  int width;
  int height;
};

/** `window` as the EGLNativeWindowType eglCreateWindowSurface takes. */
static inline EGLNativeWindowType gazelight_egl_native_window(struct gazelight_egl_window* window) {
  return (EGLNativeWindowType)(uintptr_t)window;
}

#ifdef __cplusplus
}
#endif

#endif
