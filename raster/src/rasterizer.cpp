#include "gazelight/raster/rasterizer.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "fill.hpp"
#include "fragment.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "triangle_stream.hpp"

namespace gazelight::raster {
namespace {

using detail::ClipRect;
using detail::TriangleSetup;

// Fills each triangle as soon as it is set up.
class ImmediateFill {
 public:
  ImmediateFill(const RenderState& state, const ClipRect& rect, const RenderTarget& target, DrawStats& stats)
      : state_(state), rect_(rect), target_(target), stats_(stats) {}
  TriangleSetup& slot() { return setup_; }
  void ready(const TriangleSetup& setup) { detail::fill_triangle(state_, setup, rect_, target_, stats_); }

 private:
  const RenderState& state_;
  ClipRect rect_;
  const RenderTarget& target_;
  DrawStats& stats_;
  TriangleSetup setup_;
};

}  // namespace

bool validate_target(const RenderState& state, const RenderTarget& target) {
  const ColorView& c = target.color;
  if (c.pixels == nullptr || c.width <= 0 || c.height <= 0 || c.width > kMaxTargetSize ||
      c.height > kMaxTargetSize || c.stride_bytes < c.width * bytes_per_pixel(c.format)) {
    return false;
  }
  if (target.depth.values != nullptr &&
      (target.depth.width != c.width || target.depth.height != c.height || target.depth.stride < c.width)) {
    return false;
  }
  const PixelRect& v = state.viewport;
  return v.width > 0 && v.height > 0 && v.width <= kMaxViewportSize && v.height <= kMaxViewportSize &&
         v.x >= -kMaxTargetSize && v.x <= kMaxTargetSize && v.y >= -kMaxTargetSize && v.y <= kMaxTargetSize;
}

void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    std::span<const uint32_t> indices, const RenderTarget& target, DrawStats* stats) {
  DrawStats local;
  DrawStats& counters = stats != nullptr ? *stats : local;
  if (!validate_target(state, target)) return;
  const ClipRect rect = detail::writable_rect(state, target);
  if (detail::is_empty(rect)) return;
  ImmediateFill fill(state, rect, target, counters);
  detail::TriangleStream<ImmediateFill>(state, rect, counters, fill).draw(vertices, indices);
}

void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    const RenderTarget& target, DrawStats* stats) {
  DrawStats local;
  DrawStats& counters = stats != nullptr ? *stats : local;
  if (!validate_target(state, target)) return;
  const ClipRect rect = detail::writable_rect(state, target);
  if (detail::is_empty(rect)) return;
  ImmediateFill fill(state, rect, target, counters);
  detail::TriangleStream<ImmediateFill>(state, rect, counters, fill).draw(vertices);
}

void clear_color(const RenderTarget& target, Rgba8 c, const PixelRect* rect) {
  const ColorView& color = target.color;
  if (color.pixels == nullptr) return;
  ClipRect r{0, 0, color.width, color.height};
  if (rect != nullptr) r = detail::intersect(r, *rect);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  // Store one row's pixels, then copy that row into the others.
  const int bpp = bytes_per_pixel(color.format);
  uint8_t* first = color.row(r.y0) + static_cast<ptrdiff_t>(r.x0) * bpp;
  for (int x = 0; x < r.x1 - r.x0; ++x) store_pixel(color.format, first + static_cast<ptrdiff_t>(x) * bpp, c);
  const auto row_bytes = static_cast<size_t>(r.x1 - r.x0) * bpp;
  for (int y = r.y0 + 1; y < r.y1; ++y)
    std::memcpy(color.row(y) + static_cast<ptrdiff_t>(r.x0) * bpp, first, row_bytes);
}

void clear_color_masked(const RenderTarget& target, Rgba8 c, uint8_t write_mask, const PixelRect* rect) {
  if ((write_mask & kWriteAll) == kWriteAll) return clear_color(target, c, rect);
  const ColorView& color = target.color;
  if (color.pixels == nullptr) return;
  ClipRect r{0, 0, color.width, color.height};
  if (rect != nullptr) r = detail::intersect(r, *rect);
  const int bpp = bytes_per_pixel(color.format);
  for (int y = r.y0; y < r.y1; ++y) {
    for (int x = r.x0; x < r.x1; ++x) {
      uint8_t* pixel = color.row(y) + static_cast<ptrdiff_t>(x) * bpp;
      store_pixel(color.format, pixel,
                  detail::apply_color_write_mask(write_mask, c, load_pixel(color.format, pixel)));
    }
  }
}

void clear_depth(const RenderTarget& target, double depth, const PixelRect* rect) {
  const DepthView& d = target.depth;
  if (d.values == nullptr) return;
  ClipRect r{0, 0, d.width, d.height};
  if (rect != nullptr) r = detail::intersect(r, *rect);
  const uint32_t value = depth_to_fixed(depth);
  for (int y = r.y0; y < r.y1; ++y) std::fill(d.row(y) + r.x0, d.row(y) + r.x1, value);
}

}  // namespace gazelight::raster
