#include "gazelight/raster/render_target.hpp"

#include <algorithm>
#include <cmath>

#include "gazelight/raster/fixed_point.hpp"

namespace gazelight::raster {

ColorBuffer::ColorBuffer(int width, int height, PixelFormat format)
    : width_(width),
      height_(height),
      format_(format),
      storage_(static_cast<size_t>(width) * height * bytes_per_pixel(format)) {}

ColorView ColorBuffer::view() {
  return {storage_.data(), width_, height_, width_ * bytes_per_pixel(format_), format_};
}

void ColorBuffer::clear(Rgba8 c) {
  const int bpp = bytes_per_pixel(format_);
  for (size_t offset = 0; offset < storage_.size(); offset += bpp) {
    store_pixel(format_, storage_.data() + offset, c);
  }
}

Rgba8 ColorBuffer::pixel(int x, int y) const {
  const int bpp = bytes_per_pixel(format_);
  return load_pixel(format_, storage_.data() + (static_cast<size_t>(y) * width_ + x) * bpp);
}

DepthBuffer::DepthBuffer(int width, int height)
    : width_(width), height_(height), storage_(static_cast<size_t>(width) * height, kDepthMax) {}

DepthView DepthBuffer::view() {
  return {storage_.data(), width_, height_, width_};
}

void DepthBuffer::clear(double depth) {
  std::fill(storage_.begin(), storage_.end(), depth_to_fixed(depth));
}

uint32_t depth_to_fixed(double depth) {
  // Same mapping as a fragment's depth: z · 2^30 rounded to nearest (halves up), which is what a
  // triangle of constant depth z stores; NaN and values at or below 0 give 0, at or above 1 kDepthMax.
  if (!(depth > 0.0)) return 0;
  if (depth >= 1.0) return kDepthMax;
  // NOLINTNEXTLINE(bugprone-incorrect-roundings): the value is positive here
  return static_cast<uint32_t>(depth * static_cast<double>(kDepthMax) + 0.5);
}

}  // namespace gazelight::raster
