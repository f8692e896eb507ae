// The interface between the CLI and the preview window module, gazelight-display-sdl.so
// (display_sdl.cpp), which the CLI loads with dlopen() only for `--display window` so that it does
// not link SDL2 and, through it, X11, Wayland and the sound libraries.
#pragma once

#include <string_view>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/display_sdl.hpp"

namespace gazelight::platform {

inline constexpr const char* kWindowModuleFile = "gazelight-display-sdl.so";
inline constexpr const char* kWindowModuleEntry = "gazelight_window_module";
/// Changes whenever WindowModule or a type it passes changes, so that a stale module is refused.
inline constexpr int kWindowModuleVersion = 1;

struct WindowModule {
  int version = kWindowModuleVersion;
  /// The window backend's open_window_display(); the CLI has already installed its signal handlers.
  Result<OpenedWindow> (*open)(std::string_view spec, const DisplayRequest& request) = nullptr;
};

}  // namespace gazelight::platform

/// The module's one exported symbol (kWindowModuleEntry).
extern "C" const gazelight::platform::WindowModule* gazelight_window_module();
