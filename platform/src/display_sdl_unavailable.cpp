// The window backend of a build without SDL2: opening it says how to get it.
#include "gazelight/platform/display_sdl.hpp"

namespace gazelight::platform {

bool window_display_available() {
  return false;
}

Result<OpenedWindow> open_window_display(std::string_view spec, const DisplayRequest& /*request*/) {
  return Error{"--display '" + std::string(spec) +
               "': this gazelight was built without SDL2, so it has no preview window (install "
               "libsdl2-dev, e.g. with tools/install-deps.sh, and configure the build again)"};
}

}  // namespace gazelight::platform
