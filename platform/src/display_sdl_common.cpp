// The parts of the window backend that do not need SDL2.
#include "gazelight/platform/display_sdl.hpp"

namespace gazelight::platform {

bool is_window_display_spec(std::string_view spec) {
  return spec == "window" || spec.rfind("window,", 0) == 0 || spec.rfind("window:", 0) == 0;
}

}  // namespace gazelight::platform
