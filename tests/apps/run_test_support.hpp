// Shared helpers of the `gazelight run` tests: an in-memory display backend and small HMD profiles.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::apps::test {

/// A display with no device: the frame stays in memory, every present is the next refresh.
class MemoryDisplay final : public platform::DisplayBackend {
 public:
  MemoryDisplay(int width, int height) : frame_(width, height, raster::PixelFormat::kRgba8888) {
    info_.backend = "memory";
    info_.width = width;
    info_.height = height;
    info_.format = raster::PixelFormat::kRgba8888;
  }
  const platform::DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return frame_.view(); }
  Result<platform::PresentResult> present() override {
    return platform::PresentResult{presents_++, platform::monotonic_ns()};
  }
  const raster::ColorBuffer& frame() const { return frame_; }

 private:
  platform::DisplayInfo info_;
  raster::ColorBuffer frame_;
  uint64_t presents_ = 0;
};

/// A built-in profile with a small eye size, so tests render quickly.
inline hmd::HmdProfile small_profile(const std::string& name, int eye_width = 160, int eye_height = 120) {
  Result<hmd::HmdProfile> profile = hmd::find_profile(name);
  EXPECT_TRUE(profile.ok()) << name;
  hmd::HmdProfile small = profile.value();
  small.eye_width = eye_width;
  small.eye_height = eye_height;
  return small;
}

inline std::unique_ptr<engine::FrameLoop> load_scene(const std::string& name) {
  Result<std::unique_ptr<engine::FrameLoop>> loop =
      engine::FrameLoop::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + name);
  EXPECT_TRUE(loop.ok()) << (loop.ok() ? "" : loop.error().message);
  return loop.ok() ? std::move(loop.value()) : nullptr;
}

}  // namespace gazelight::apps::test
