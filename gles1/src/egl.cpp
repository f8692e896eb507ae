// An EGL 1.4 subset over gazelight's GL ES 1.1 contexts: one display, one configuration (RGBA8888
// with a 24-bit depth buffer, pbuffer and window surfaces, OpenGL ES 1.x), pbuffer surfaces in
// memory, window surfaces on gazelight's display backends (gazelight/gles1/egl_window.h),
// contexts, eglMakeCurrent and eglSwapBuffers. Errors follow EGL: every call sets the thread's
// error (EGL_SUCCESS when it succeeds), read by eglGetError().
#include <EGL/egl.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <mutex>
#include <type_traits>
#include <vector>

#include "context.hpp"
#include "gazelight/gles1/egl_window.h"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_convert.hpp"

namespace gazelight::gles1::egl {
namespace {

constexpr EGLint kConfigId = 1;
constexpr EGLint kMaxPbufferSize = 4096;

struct SurfaceRecord {
  std::unique_ptr<Surface> surface;
  EGLint width = 0, height = 0;
  /// Set for a window surface: where eglSwapBuffers presents.
  std::unique_ptr<platform::DisplayBackend> display;
};

struct ContextRecord {
  std::unique_ptr<Context> context;
  bool current_elsewhere = false;
};

struct Display {
  bool initialized = false;
  std::mutex lock;
  std::vector<std::unique_ptr<SurfaceRecord>> surfaces;
  std::vector<std::unique_ptr<ContextRecord>> contexts;
};

Display g_display;
int g_config_tag = 0;  // the one EGLConfig is the address of this
thread_local EGLint t_error = EGL_SUCCESS;
thread_local EGLenum t_api = EGL_OPENGL_ES_API;
thread_local ContextRecord* t_context = nullptr;
thread_local SurfaceRecord* t_draw = nullptr;
thread_local SurfaceRecord* t_read = nullptr;

template <typename T>
T fail(EGLint error, T result) {
  t_error = error;
  return result;
}

bool ok() {
  t_error = EGL_SUCCESS;
  return true;
}

Display* display_of(EGLDisplay dpy) {
  return dpy == static_cast<EGLDisplay>(&g_display) ? &g_display : nullptr;
}

/// The display if it is ours and initialised; otherwise sets the error and returns null.
Display* ready_display(EGLDisplay dpy) {
  Display* d = display_of(dpy);
  if (d == nullptr) return fail<Display*>(EGL_BAD_DISPLAY, nullptr);
  if (!d->initialized) return fail<Display*>(EGL_NOT_INITIALIZED, nullptr);
  return d;
}

/// The window gazelight_egl_native_window() made (EGLNativeWindowType is an integer or a pointer,
/// as the platform header decides).
template <typename Native>
const gazelight_egl_window* window_of(Native native) {
  if constexpr (std::is_pointer_v<Native>) {
    return static_cast<const gazelight_egl_window*>(native);
  } else {
    // The platform's native window type is an integer here: the pointer travels in it.
    return reinterpret_cast<const gazelight_egl_window*>(  // NOLINT(performance-no-int-to-ptr)
        static_cast<uintptr_t>(native));
  }
}

bool is_config(EGLConfig config) {
  return config == static_cast<EGLConfig>(&g_config_tag);
}

SurfaceRecord* surface_of(Display& d, EGLSurface s) {
  for (const auto& r : d.surfaces) {
    if (r.get() == s) return r.get();
  }
  return nullptr;
}

ContextRecord* context_of(Display& d, EGLContext c) {
  for (const auto& r : d.contexts) {
    if (r.get() == c) return r.get();
  }
  return nullptr;
}

bool config_attribute(EGLint attribute, EGLint& value) {
  switch (attribute) {
    case EGL_BUFFER_SIZE:
      value = 32;
      return true;
    case EGL_RED_SIZE:
    case EGL_GREEN_SIZE:
    case EGL_BLUE_SIZE:
    case EGL_ALPHA_SIZE:
      value = 8;
      return true;
    case EGL_DEPTH_SIZE:
      value = 24;
      return true;
    case EGL_STENCIL_SIZE:
    case EGL_SAMPLES:
    case EGL_SAMPLE_BUFFERS:
    case EGL_LUMINANCE_SIZE:
    case EGL_ALPHA_MASK_SIZE:
    case EGL_LEVEL:
    case EGL_NATIVE_VISUAL_ID:
    case EGL_NATIVE_VISUAL_TYPE:
    case EGL_MIN_SWAP_INTERVAL:
    case EGL_BIND_TO_TEXTURE_RGB:
    case EGL_BIND_TO_TEXTURE_RGBA:
    case EGL_NATIVE_RENDERABLE:
    case EGL_TRANSPARENT_RED_VALUE:
    case EGL_TRANSPARENT_GREEN_VALUE:
    case EGL_TRANSPARENT_BLUE_VALUE:
      value = 0;
      return true;
    case EGL_MAX_SWAP_INTERVAL:
      value = 1;
      return true;
    case EGL_COLOR_BUFFER_TYPE:
      value = EGL_RGB_BUFFER;
      return true;
    case EGL_CONFIG_CAVEAT:
      value = EGL_NONE;
      return true;
    case EGL_CONFIG_ID:
      value = kConfigId;
      return true;
    case EGL_CONFORMANT:
    case EGL_RENDERABLE_TYPE:
      value = EGL_OPENGL_ES_BIT;
      return true;
    case EGL_SURFACE_TYPE:
      value = EGL_PBUFFER_BIT | EGL_WINDOW_BIT;
      return true;
    case EGL_MAX_PBUFFER_WIDTH:
    case EGL_MAX_PBUFFER_HEIGHT:
      value = kMaxPbufferSize;
      return true;
    case EGL_MAX_PBUFFER_PIXELS:
      value = kMaxPbufferSize * kMaxPbufferSize;
      return true;
    case EGL_TRANSPARENT_TYPE:
      value = EGL_NONE;
      return true;
    default:
      return false;
  }
}

/// Whether the one configuration meets `attributes` (EGL 1.4 table 3.4's matching rules).
bool config_matches(const EGLint* attributes, bool& bad_attribute) {
  bad_attribute = false;
  if (attributes == nullptr) return true;
  for (const EGLint* a = attributes; a[0] != EGL_NONE; a += 2) {
    const EGLint attribute = a[0];
    const EGLint wanted = a[1];
    EGLint have = 0;
    if (!config_attribute(attribute, have)) {
      bad_attribute = true;
      return false;
    }
    if (wanted == EGL_DONT_CARE) continue;
    switch (attribute) {
      case EGL_BUFFER_SIZE:
      case EGL_RED_SIZE:
      case EGL_GREEN_SIZE:
      case EGL_BLUE_SIZE:
      case EGL_ALPHA_SIZE:
      case EGL_DEPTH_SIZE:
      case EGL_STENCIL_SIZE:
      case EGL_SAMPLES:
      case EGL_SAMPLE_BUFFERS:
      case EGL_LUMINANCE_SIZE:
      case EGL_ALPHA_MASK_SIZE:
        if (have < wanted) return false;  // "at least"
        break;
      case EGL_SURFACE_TYPE:
      case EGL_RENDERABLE_TYPE:
      case EGL_CONFORMANT:
        if ((have & wanted) != wanted) return false;  // every bit asked for
        break;
      case EGL_MAX_PBUFFER_WIDTH:
      case EGL_MAX_PBUFFER_HEIGHT:
      case EGL_MAX_PBUFFER_PIXELS:
      case EGL_NATIVE_VISUAL_ID:
        break;  // ignored when choosing
      default:
        if (have != wanted) return false;  // exact
    }
  }
  return true;
}

}  // namespace
}  // namespace gazelight::gles1::egl

namespace egl = gazelight::gles1::egl;

// EGL's entry points keep EGL's names.
// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

EGLAPI EGLint EGLAPIENTRY eglGetError() {
  const EGLint error = egl::t_error;
  egl::t_error = EGL_SUCCESS;
  return error;
}

EGLAPI EGLDisplay EGLAPIENTRY eglGetDisplay(EGLNativeDisplayType display_id) {
  if (display_id != EGL_DEFAULT_DISPLAY) return egl::fail(EGL_BAD_PARAMETER, EGL_NO_DISPLAY);
  egl::ok();
  return static_cast<EGLDisplay>(&egl::g_display);
}

EGLAPI EGLBoolean EGLAPIENTRY eglInitialize(EGLDisplay dpy, EGLint* major, EGLint* minor) {
  egl::Display* d = egl::display_of(dpy);
  if (d == nullptr) return egl::fail(EGL_BAD_DISPLAY, EGL_FALSE);
  d->initialized = true;
  if (major != nullptr) *major = 1;
  if (minor != nullptr) *minor = 4;
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglTerminate(EGLDisplay dpy) {
  egl::Display* d = egl::display_of(dpy);
  if (d == nullptr) return egl::fail(EGL_BAD_DISPLAY, EGL_FALSE);
  d->initialized = false;  // surfaces and contexts go when no longer current (kept until then)
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI const char* EGLAPIENTRY eglQueryString(EGLDisplay dpy, EGLint name) {
  if (egl::ready_display(dpy) == nullptr) return nullptr;
  egl::ok();
  switch (name) {
    case EGL_VENDOR:
      return "gazelight";
    case EGL_VERSION:
      return "1.4 gazelight";
    case EGL_EXTENSIONS:
      return "";
    case EGL_CLIENT_APIS:
      return "OpenGL_ES";
    default:
      return egl::fail<const char*>(EGL_BAD_PARAMETER, nullptr);
  }
}

EGLAPI EGLBoolean EGLAPIENTRY eglGetConfigs(EGLDisplay dpy, EGLConfig* configs, EGLint config_size,
                                            EGLint* num_config) {
  if (egl::ready_display(dpy) == nullptr) return EGL_FALSE;
  if (num_config == nullptr) return egl::fail(EGL_BAD_PARAMETER, EGL_FALSE);
  *num_config = 1;
  if (configs != nullptr) {
    *num_config = std::min<EGLint>(1, std::max<EGLint>(config_size, 0));
    if (*num_config > 0) configs[0] = static_cast<EGLConfig>(&egl::g_config_tag);
  }
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglChooseConfig(EGLDisplay dpy, const EGLint* attrib_list, EGLConfig* configs,
                                              EGLint config_size, EGLint* num_config) {
  if (egl::ready_display(dpy) == nullptr) return EGL_FALSE;
  if (num_config == nullptr) return egl::fail(EGL_BAD_PARAMETER, EGL_FALSE);
  bool bad_attribute = false;
  const bool matches = egl::config_matches(attrib_list, bad_attribute);
  if (bad_attribute) return egl::fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  *num_config = matches ? 1 : 0;
  if (configs != nullptr) {
    *num_config = matches && config_size > 0 ? 1 : 0;
    if (*num_config > 0) configs[0] = static_cast<EGLConfig>(&egl::g_config_tag);
  }
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglGetConfigAttrib(EGLDisplay dpy, EGLConfig config, EGLint attribute,
                                                 EGLint* value) {
  if (egl::ready_display(dpy) == nullptr) return EGL_FALSE;
  if (!egl::is_config(config)) return egl::fail(EGL_BAD_CONFIG, EGL_FALSE);
  EGLint v = 0;
  if (!egl::config_attribute(attribute, v)) return egl::fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  if (value != nullptr) *value = v;
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePbufferSurface(EGLDisplay dpy, EGLConfig config,
                                                      const EGLint* attrib_list) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_NO_SURFACE;
  if (!egl::is_config(config)) return egl::fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  EGLint width = 0, height = 0;
  for (const EGLint* a = attrib_list; a != nullptr && a[0] != EGL_NONE; a += 2) {
    switch (a[0]) {
      case EGL_WIDTH:
        width = a[1];
        break;
      case EGL_HEIGHT:
        height = a[1];
        break;
      case EGL_LARGEST_PBUFFER:
      case EGL_TEXTURE_FORMAT:
      case EGL_TEXTURE_TARGET:
      case EGL_MIPMAP_TEXTURE:
        if (a[0] != EGL_LARGEST_PBUFFER && a[1] != EGL_NO_TEXTURE && a[1] != EGL_FALSE) {
          return egl::fail(EGL_BAD_MATCH, EGL_NO_SURFACE);  // no pbuffers bound as textures
        }
        break;
      default:
        return egl::fail(EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
    }
  }
  if (width < 0 || height < 0) return egl::fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
  if (width > egl::kMaxPbufferSize || height > egl::kMaxPbufferSize) {
    return egl::fail(EGL_BAD_ALLOC, EGL_NO_SURFACE);
  }
  auto record = std::make_unique<egl::SurfaceRecord>();
  record->surface = gazelight::gles1::create_surface(width, height);
  record->width = width;
  record->height = height;
  const std::lock_guard<std::mutex> guard(d->lock);
  d->surfaces.push_back(std::move(record));
  egl::ok();
  return static_cast<EGLSurface>(d->surfaces.back().get());
}

EGLAPI EGLSurface EGLAPIENTRY eglCreateWindowSurface(EGLDisplay dpy, EGLConfig config,
                                                     EGLNativeWindowType win, const EGLint* attrib_list) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_NO_SURFACE;
  if (!egl::is_config(config)) return egl::fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  for (const EGLint* a = attrib_list; a != nullptr && a[0] != EGL_NONE; a += 2) {
    if (a[0] != EGL_RENDER_BUFFER) return egl::fail(EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
  }
  const gazelight_egl_window* window = egl::window_of(win);
  if (window == nullptr || window->display == nullptr || window->width < 16 || window->height < 16 ||
      window->width > egl::kMaxPbufferSize || window->height > egl::kMaxPbufferSize) {
    std::fprintf(stderr,
                 "gazelight EGL: eglCreateWindowSurface needs a struct gazelight_egl_window with a "
                 "display spec and a size of 16 to 4096 pixels each\n");
    return egl::fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
  }
  gazelight::platform::DisplayRequest request;
  request.width = window->width;
  request.height = window->height;
  gazelight::Result<std::unique_ptr<gazelight::platform::DisplayBackend>> opened =
      gazelight::platform::open_display(window->display, request);
  if (!opened) {
    std::fprintf(stderr, "gazelight EGL: %s\n", opened.error().message.c_str());
    return egl::fail(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
  }
  auto record = std::make_unique<egl::SurfaceRecord>();
  record->surface = gazelight::gles1::create_surface(window->width, window->height);
  record->width = window->width;
  record->height = window->height;
  record->display = std::move(opened.value());
  const std::lock_guard<std::mutex> guard(d->lock);
  d->surfaces.push_back(std::move(record));
  egl::ok();
  return static_cast<EGLSurface>(d->surfaces.back().get());
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePixmapSurface(EGLDisplay dpy, EGLConfig config,
                                                     EGLNativePixmapType /*pixmap*/,
                                                     const EGLint* /*attrib_list*/) {
  if (egl::ready_display(dpy) == nullptr) return EGL_NO_SURFACE;
  if (!egl::is_config(config)) return egl::fail(EGL_BAD_CONFIG, EGL_NO_SURFACE);
  return egl::fail(EGL_BAD_MATCH, EGL_NO_SURFACE);
}

EGLAPI EGLBoolean EGLAPIENTRY eglDestroySurface(EGLDisplay dpy, EGLSurface surface) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  const std::lock_guard<std::mutex> guard(d->lock);
  egl::SurfaceRecord* record = egl::surface_of(*d, surface);
  if (record == nullptr) return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  if (record == egl::t_draw || record == egl::t_read)
    return egl::ok() ? EGL_TRUE : EGL_FALSE;  // kept while current
  std::erase_if(d->surfaces, [&](const auto& r) { return r.get() == record; });
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglQuerySurface(EGLDisplay dpy, EGLSurface surface, EGLint attribute,
                                              EGLint* value) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  egl::SurfaceRecord* record = egl::surface_of(*d, surface);
  if (record == nullptr) return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  EGLint v = 0;
  switch (attribute) {
    case EGL_WIDTH:
      v = record->width;
      break;
    case EGL_HEIGHT:
      v = record->height;
      break;
    case EGL_CONFIG_ID:
      v = egl::kConfigId;
      break;
    case EGL_LARGEST_PBUFFER:
    case EGL_MIPMAP_TEXTURE:
    case EGL_MIPMAP_LEVEL:
      v = 0;
      break;
    case EGL_TEXTURE_FORMAT:
    case EGL_TEXTURE_TARGET:
      v = EGL_NO_TEXTURE;
      break;
    case EGL_RENDER_BUFFER:
      v = EGL_BACK_BUFFER;
      break;
    case EGL_SWAP_BEHAVIOR:
      v = EGL_BUFFER_PRESERVED;
      break;
    default:
      return egl::fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  }
  if (value != nullptr) *value = v;
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglSurfaceAttrib(EGLDisplay dpy, EGLSurface surface, EGLint /*attribute*/,
                                               EGLint /*value*/) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  if (egl::surface_of(*d, surface) == nullptr) return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  return egl::fail(EGL_BAD_MATCH, EGL_FALSE);
}

EGLAPI EGLBoolean EGLAPIENTRY eglBindTexImage(EGLDisplay dpy, EGLSurface /*surface*/, EGLint /*buffer*/) {
  if (egl::ready_display(dpy) == nullptr) return EGL_FALSE;
  return egl::fail(EGL_BAD_MATCH, EGL_FALSE);
}

EGLAPI EGLBoolean EGLAPIENTRY eglReleaseTexImage(EGLDisplay dpy, EGLSurface /*surface*/, EGLint /*buffer*/) {
  if (egl::ready_display(dpy) == nullptr) return EGL_FALSE;
  return egl::fail(EGL_BAD_MATCH, EGL_FALSE);
}

EGLAPI EGLBoolean EGLAPIENTRY eglSwapInterval(EGLDisplay dpy, EGLint /*interval*/) {
  if (egl::ready_display(dpy) == nullptr) return EGL_FALSE;
  if (egl::t_context == nullptr) return egl::fail(EGL_BAD_CONTEXT, EGL_FALSE);
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglBindAPI(EGLenum api) {
  if (api != EGL_OPENGL_ES_API) return egl::fail(EGL_BAD_PARAMETER, EGL_FALSE);
  egl::t_api = api;
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLenum EGLAPIENTRY eglQueryAPI() {
  return egl::t_api;
}

EGLAPI EGLContext EGLAPIENTRY eglCreateContext(EGLDisplay dpy, EGLConfig config, EGLContext share_context,
                                               const EGLint* attrib_list) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_NO_CONTEXT;
  if (!egl::is_config(config)) return egl::fail(EGL_BAD_CONFIG, EGL_NO_CONTEXT);
  if (share_context != EGL_NO_CONTEXT) return egl::fail(EGL_BAD_MATCH, EGL_NO_CONTEXT);  // no sharing
  for (const EGLint* a = attrib_list; a != nullptr && a[0] != EGL_NONE; a += 2) {
    if (a[0] != EGL_CONTEXT_CLIENT_VERSION) return egl::fail(EGL_BAD_ATTRIBUTE, EGL_NO_CONTEXT);
    if (a[1] != 1) return egl::fail(EGL_BAD_MATCH, EGL_NO_CONTEXT);  // OpenGL ES 1.x only
  }
  auto record = std::make_unique<egl::ContextRecord>();
  record->context = gazelight::gles1::create_context();
  const std::lock_guard<std::mutex> guard(d->lock);
  d->contexts.push_back(std::move(record));
  egl::ok();
  return static_cast<EGLContext>(d->contexts.back().get());
}

EGLAPI EGLBoolean EGLAPIENTRY eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  const std::lock_guard<std::mutex> guard(d->lock);
  egl::ContextRecord* record = egl::context_of(*d, ctx);
  if (record == nullptr) return egl::fail(EGL_BAD_CONTEXT, EGL_FALSE);
  if (record == egl::t_context || record->current_elsewhere) return egl::ok() ? EGL_TRUE : EGL_FALSE;
  std::erase_if(d->contexts, [&](const auto& r) { return r.get() == record; });
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read,
                                             EGLContext ctx) {
  egl::Display* d = egl::display_of(dpy);
  if (d == nullptr) return egl::fail(EGL_BAD_DISPLAY, EGL_FALSE);
  if (ctx == EGL_NO_CONTEXT) {
    if (draw != EGL_NO_SURFACE || read != EGL_NO_SURFACE) return egl::fail(EGL_BAD_MATCH, EGL_FALSE);
    if (egl::t_context != nullptr) egl::t_context->current_elsewhere = false;
    egl::t_context = nullptr, egl::t_draw = nullptr, egl::t_read = nullptr;
    gazelight::gles1::make_current(nullptr, nullptr);
    return egl::ok() ? EGL_TRUE : EGL_FALSE;
  }
  if (!d->initialized) return egl::fail(EGL_NOT_INITIALIZED, EGL_FALSE);
  const std::lock_guard<std::mutex> guard(d->lock);
  egl::ContextRecord* context = egl::context_of(*d, ctx);
  if (context == nullptr) return egl::fail(EGL_BAD_CONTEXT, EGL_FALSE);
  egl::SurfaceRecord* draw_record = draw == EGL_NO_SURFACE ? nullptr : egl::surface_of(*d, draw);
  egl::SurfaceRecord* read_record = read == EGL_NO_SURFACE ? nullptr : egl::surface_of(*d, read);
  if ((draw != EGL_NO_SURFACE && draw_record == nullptr) ||
      (read != EGL_NO_SURFACE && read_record == nullptr)) {
    return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  }
  if ((draw_record == nullptr) != (read_record == nullptr)) return egl::fail(EGL_BAD_MATCH, EGL_FALSE);
  if (context->current_elsewhere && context != egl::t_context) return egl::fail(EGL_BAD_ACCESS, EGL_FALSE);
  if (egl::t_context != nullptr) egl::t_context->current_elsewhere = false;
  context->current_elsewhere = true;
  egl::t_context = context, egl::t_draw = draw_record, egl::t_read = read_record;
  gazelight::gles1::make_current(context->context.get(),
                                 draw_record != nullptr ? draw_record->surface.get() : nullptr);
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLContext EGLAPIENTRY eglGetCurrentContext() {
  return egl::t_context != nullptr ? static_cast<EGLContext>(egl::t_context) : EGL_NO_CONTEXT;
}

EGLAPI EGLSurface EGLAPIENTRY eglGetCurrentSurface(EGLint readdraw) {
  if (readdraw != EGL_DRAW && readdraw != EGL_READ) return egl::fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
  egl::SurfaceRecord* s = readdraw == EGL_DRAW ? egl::t_draw : egl::t_read;
  return s != nullptr ? static_cast<EGLSurface>(s) : EGL_NO_SURFACE;
}

EGLAPI EGLDisplay EGLAPIENTRY eglGetCurrentDisplay() {
  return egl::t_context != nullptr ? static_cast<EGLDisplay>(&egl::g_display) : EGL_NO_DISPLAY;
}

EGLAPI EGLBoolean EGLAPIENTRY eglQueryContext(EGLDisplay dpy, EGLContext ctx, EGLint attribute,
                                              EGLint* value) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  if (egl::context_of(*d, ctx) == nullptr) return egl::fail(EGL_BAD_CONTEXT, EGL_FALSE);
  EGLint v = 0;
  switch (attribute) {
    case EGL_CONFIG_ID:
      v = egl::kConfigId;
      break;
    case EGL_CONTEXT_CLIENT_TYPE:
      v = EGL_OPENGL_ES_API;
      break;
    case EGL_CONTEXT_CLIENT_VERSION:
      v = 1;
      break;
    case EGL_RENDER_BUFFER:
      v = EGL_BACK_BUFFER;
      break;
    default:
      return egl::fail(EGL_BAD_ATTRIBUTE, EGL_FALSE);
  }
  if (value != nullptr) *value = v;
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglWaitClient() {
  return egl::ok() ? EGL_TRUE : EGL_FALSE;  // drawing is finished when each call returns
}

EGLAPI EGLBoolean EGLAPIENTRY eglWaitGL() {
  return eglWaitClient();
}

EGLAPI EGLBoolean EGLAPIENTRY eglWaitNative(EGLint engine) {
  if (engine != EGL_CORE_NATIVE_ENGINE) return egl::fail(EGL_BAD_PARAMETER, EGL_FALSE);
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglReleaseThread() {
  eglMakeCurrent(static_cast<EGLDisplay>(&egl::g_display), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  egl::SurfaceRecord* record = egl::surface_of(*d, surface);
  if (record == nullptr) return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  if (record != egl::t_draw) return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  if (!record->display) return egl::ok() ? EGL_TRUE : EGL_FALSE;  // a pbuffer: nothing to exchange
  gazelight::platform::blit(record->surface->color.view(), record->display->back_buffer(), 0, 0);
  const gazelight::Result<gazelight::platform::PresentResult> shown = record->display->present();
  if (!shown) {
    std::fprintf(stderr, "gazelight EGL: %s\n", shown.error().message.c_str());
    return egl::fail(EGL_BAD_NATIVE_WINDOW, EGL_FALSE);  // the display went away
  }
  return egl::ok() ? EGL_TRUE : EGL_FALSE;
}

EGLAPI EGLBoolean EGLAPIENTRY eglCopyBuffers(EGLDisplay dpy, EGLSurface surface,
                                             EGLNativePixmapType /*target*/) {
  egl::Display* d = egl::ready_display(dpy);
  if (d == nullptr) return EGL_FALSE;
  if (egl::surface_of(*d, surface) == nullptr) return egl::fail(EGL_BAD_SURFACE, EGL_FALSE);
  return egl::fail(EGL_BAD_NATIVE_PIXMAP, EGL_FALSE);
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePbufferFromClientBuffer(EGLDisplay dpy, EGLenum /*buftype*/,
                                                               EGLClientBuffer /*buffer*/,
                                                               EGLConfig /*config*/,
                                                               const EGLint* /*attrib_list*/) {
  if (egl::ready_display(dpy) == nullptr) return EGL_NO_SURFACE;
  return egl::fail(EGL_BAD_PARAMETER, EGL_NO_SURFACE);  // no client buffer types
}

EGLAPI __eglMustCastToProperFunctionPointerType EGLAPIENTRY eglGetProcAddress(const char* /*procname*/) {
  return nullptr;  // no extension functions
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
