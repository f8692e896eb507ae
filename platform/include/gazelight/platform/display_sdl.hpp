// The desktop preview window (`--display window`): an SDL2 window showing the scan-out (both eyes
// side by side, or the frame-sequential eye of each refresh), paced by a CLOCK_MONOTONIC timer at the
// requested refresh. Pointer drags are collected for mouse-look (hmd/tracking/mouse_look.hpp).
//
// Loaded at run time: the window is the module gazelight-display-sdl.so (display_sdl.cpp, built
// when pkg-config finds sdl2), which open_window_display() loads from next to the executable or
// from <prefix>/lib/gazelight the first time it is called; the CLI itself does not link SDL2. When
// the module or SDL2 is missing, or the build has no SDL2, the open fails saying so.
// Closing the window stops the run as Ctrl-C does.
#pragma once

#include <memory>
#include <string_view>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/display.hpp"

namespace gazelight::platform {

/// True when `spec` names the window backend ("window" or "window,...").
bool is_window_display_spec(std::string_view spec);

/// Pointer drag motion collected by a window display while it handled its events (in present()).
struct WindowPointerMotion {
  double dx_px = 0.0;
  double dy_px = 0.0;
};

/// The extra interface of the window display.
class WindowInput {
 public:
  virtual ~WindowInput() = default;
  /// Motion while a mouse button was held, since the previous call.
  virtual WindowPointerMotion take_pointer_motion() = 0;
};

struct OpenedWindow {
  std::unique_ptr<DisplayBackend> display;
  /// The same object as `display`, seen as its pointer input.
  WindowInput* input = nullptr;
};

/// Opens a window of the requested size from a spec "window" (no options yet). Errors say why SDL
/// could not open one (no DISPLAY, no X server), which module file was not found or did not load,
/// or that the build has no SDL2.
Result<OpenedWindow> open_window_display(std::string_view spec, const DisplayRequest& request);

}  // namespace gazelight::platform
