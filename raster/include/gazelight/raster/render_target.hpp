// Render targets: non-owning views of colour and depth memory, and owning buffers for them.
//
// Rows are stored top to bottom (row 0 is the top of the image, as fbdev, DRM and PNG store them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::raster {

/// A view of a colour buffer the rasterizer writes into. It may alias a mapped framebuffer.
struct ColorView {
  uint8_t* pixels = nullptr;
  int width = 0;
  int height = 0;
  /// Bytes from the start of one row to the next (at least width × bytes_per_pixel()).
  int stride_bytes = 0;
  PixelFormat format = PixelFormat::kRgba8888;

  uint8_t* row(int y) const { return pixels + static_cast<ptrdiff_t>(y) * stride_bytes; }
};

/// A view of a 32-bit integer depth buffer holding GL window depth scaled to [0, kDepthMax].
struct DepthView {
  uint32_t* values = nullptr;
  int width = 0;
  int height = 0;
  /// Elements (not bytes) from one row to the next.
  int stride = 0;

  uint32_t* row(int y) const { return values + static_cast<ptrdiff_t>(y) * stride; }
};

/// Where a draw call writes: a colour buffer and, optionally, a depth buffer of the same size.
struct RenderTarget {
  ColorView color;
  /// Without depth memory (values == nullptr) depth testing and writing are skipped.
  DepthView depth;
};

/// An owning colour buffer (tightly packed rows).
class ColorBuffer {
 public:
  ColorBuffer() = default;
  ColorBuffer(int width, int height, PixelFormat format);

  ColorView view();
  int width() const { return width_; }
  int height() const { return height_; }
  PixelFormat format() const { return format_; }
  std::span<const uint8_t> bytes() const { return storage_; }

  /// Fills every pixel with `c`.
  void clear(Rgba8 c);
  /// Reads pixel (x, y) as RGBA.
  Rgba8 pixel(int x, int y) const;

 private:
  int width_ = 0;
  int height_ = 0;
  PixelFormat format_ = PixelFormat::kRgba8888;
  std::vector<uint8_t> storage_;
};

/// An owning depth buffer.
class DepthBuffer {
 public:
  DepthBuffer() = default;
  DepthBuffer(int width, int height);

  DepthView view();
  /// Fills every value with window depth `depth` in [0, 1] (GL's glClearDepth).
  void clear(double depth = 1.0);
  uint32_t value(int x, int y) const { return storage_[static_cast<size_t>(y) * width_ + x]; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<uint32_t> storage_;
};

/// Converts window depth in [0, 1] to the stored integer z · kDepthMax (rounded to nearest, clamped;
/// NaN gives 0).
uint32_t depth_to_fixed(double depth);

}  // namespace gazelight::raster
