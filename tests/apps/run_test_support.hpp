// Shared helpers of the `gazelight run` tests: an in-memory display backend, small HMD profiles and
// the eye workers of a scene.
#pragma once

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::apps::test {

/// A display with no device: the frame stays in memory, every present is the next refresh. XRGB8888
/// unless asked otherwise, like a scan-out.
class MemoryDisplay final : public platform::DisplayBackend {
 public:
  MemoryDisplay(int width, int height, raster::PixelFormat format = raster::PixelFormat::kXrgb8888)
      : frame_(width, height, format) {
    info_.backend = "memory";
    info_.width = width;
    info_.height = height;
    info_.format = format;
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

/// Both eyes' loops of a scene, rendering into `profile`'s eye size in the format `gazelight run`
/// renders for a display of `display_format`.
inline std::unique_ptr<engine::EyeWorkers> load_eye_workers(
    const std::string& name, const hmd::HmdProfile& profile, int threads = 1,
    raster::PixelFormat display_format = raster::PixelFormat::kXrgb8888) {
  Result<std::unique_ptr<engine::EyeWorkers>> workers =
      engine::EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + name, profile.eye_width,
                               profile.eye_height, threads, engine::eye_format_for_display(display_format));
  EXPECT_TRUE(workers.ok()) << (workers.ok() ? "" : workers.error().message);
  return workers.ok() ? std::move(workers.value()) : nullptr;
}

/// The colour of pixel (x, y) of an eye image, as RGBA.
inline raster::Rgba8 pixel_at(const raster::ColorView& view, int x, int y) {
  return raster::load_pixel(view.format,
                            view.row(y) + static_cast<ptrdiff_t>(x) * raster::bytes_per_pixel(view.format));
}

}  // namespace gazelight::apps::test
