// Shared helpers of the engine tests: loading the shipped scenes, rendering one frame, luminance.
#pragma once

#include <algorithm>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine::test {

inline std::unique_ptr<FrameLoop> load_shipped(const std::string& name) {
  Result<std::unique_ptr<FrameLoop>> loop =
      FrameLoop::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + name);
  EXPECT_TRUE(loop.ok()) << (loop.ok() ? "" : loop.error().message);
  return loop.ok() ? std::move(loop.value()) : nullptr;
}

/// A colour + depth target of one eye.
struct EyeTarget {
  EyeTarget(int w, int h, raster::PixelFormat format = raster::PixelFormat::kRgba8888)
      : color(w, h, format), depth(w, h) {}
  raster::RenderTarget target() { return {color.view(), depth.view()}; }
  raster::PixelRect viewport() const { return {0, 0, color.width(), color.height()}; }
  raster::ColorBuffer color;
  raster::DepthBuffer depth;
};

/// Rec. 601 luma of a pixel, 0..255.
inline double luma(const raster::Rgba8& c) {
  return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}

/// Mean luma over the rectangle [x0, x1) × [y0, y1), clamped to the buffer.
inline double mean_luma(const raster::ColorBuffer& buffer, int x0, int y0, int x1, int y1) {
  x0 = std::clamp(x0, 0, buffer.width()), x1 = std::clamp(x1, 0, buffer.width());
  y0 = std::clamp(y0, 0, buffer.height()), y1 = std::clamp(y1, 0, buffer.height());
  double sum = 0.0;
  int count = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x, ++count) sum += luma(buffer.pixel(x, y));
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace gazelight::engine::test
