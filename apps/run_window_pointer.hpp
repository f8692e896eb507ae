// Mouse-look's pointer input taken from the preview window (platform/display_sdl.hpp), which knows
// nothing of trackers.
#pragma once

#include "gazelight/hmd/tracking/mouse_look.hpp"
#include "gazelight/platform/display_sdl.hpp"

namespace gazelight::apps {

class WindowPointer final : public hmd::tracking::PointerInput {
 public:
  explicit WindowPointer(platform::WindowInput& window) : window_(window) {}
  hmd::tracking::PointerMotion take_motion() override {
    const platform::WindowPointerMotion motion = window_.take_pointer_motion();
    return {motion.dx_px, motion.dy_px};
  }

 private:
  platform::WindowInput& window_;
};

}  // namespace gazelight::apps
