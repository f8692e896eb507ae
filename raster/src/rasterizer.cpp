#include "gazelight/raster/rasterizer.hpp"

#include <algorithm>
#include <cstring>

#include "fill.hpp"
#include "gazelight/raster/clipper.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "triangle_setup.hpp"

namespace gazelight::raster {
namespace {

using detail::ClipRect;
using detail::SetupResult;
using detail::TriangleSetup;

ClipRect intersect(const ClipRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x), std::max(a.y0, b.y), std::min(a.x1, b.x + b.width),
          std::min(a.y1, b.y + b.height)};
}

ClipRect writable_rect(const RenderState& state, const RenderTarget& target) {
  ClipRect rect{0, 0, target.color.width, target.color.height};
  rect = intersect(rect, state.viewport);
  if (state.scissor_enabled) rect = intersect(rect, state.scissor);
  return rect;
}

// Sets up and fills one triangle that lies inside the clip volume. Returns false when it was culled.
bool rasterize(const RenderState& state, const ClipRect& rect, const ClipVertex& a, const ClipVertex& b,
               const ClipVertex& c, const RenderTarget& target, DrawStats& stats) {
  TriangleSetup setup;
  switch (detail::setup_triangle(state, rect, a, b, c, setup)) {
    case SetupResult::kCulled:
      ++stats.triangles_culled;
      return false;
    case SetupResult::kDegenerate:
      ++stats.triangles_degenerate;
      return true;
    case SetupResult::kEmpty:
      return true;
    case SetupResult::kReady:
      ++stats.triangles_rasterized;
      if (state.fill_path == FillPath::kScalar ||
          !detail::fill_triangle_vector(state, setup, target, stats)) {
        detail::fill_triangle_scalar(state, setup, target, stats);
      }
      return true;
  }
  return true;
}

void draw_one(const RenderState& state, const ClipRect& rect, const ClipVertex& a, const ClipVertex& b,
              const ClipVertex& c, const RenderTarget& target, DrawStats& stats) {
  ++stats.triangles_submitted;
  switch (classify_triangle(a.clip, b.clip, c.clip)) {
    case ClipClass::kOutside:
      ++stats.triangles_clipped_away;
      return;
    case ClipClass::kInside:
      rasterize(state, rect, a, b, c, target, stats);
      return;
    case ClipClass::kCrossing:
      break;
  }
  ClippedPolygon polygon;
  if (!clip_triangle(a, b, c, polygon)) {
    ++stats.triangles_clipped_away;
    return;
  }
  // A clipped polygon is convex and keeps the triangle's orientation: fan it from vertex 0. Every
  // fan triangle has the same facing, so one culled means all are.
  for (size_t i = 1; i + 1 < polygon.count; ++i) {
    if (!rasterize(state, rect, polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1], target,
                   stats)) {
      return;
    }
  }
}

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
  const ClipRect rect = writable_rect(state, target);
  if (rect.x0 >= rect.x1 || rect.y0 >= rect.y1) return;
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const uint32_t ia = indices[i];
    const uint32_t ib = indices[i + 1];
    const uint32_t ic = indices[i + 2];
    if (ia >= vertices.size() || ib >= vertices.size() || ic >= vertices.size()) {
      ++counters.triangles_submitted;
      ++counters.triangles_clipped_away;
      continue;
    }
    draw_one(state, rect, vertices[ia], vertices[ib], vertices[ic], target, counters);
  }
}

void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    const RenderTarget& target, DrawStats* stats) {
  DrawStats local;
  DrawStats& counters = stats != nullptr ? *stats : local;
  if (!validate_target(state, target)) return;
  const ClipRect rect = writable_rect(state, target);
  if (rect.x0 >= rect.x1 || rect.y0 >= rect.y1) return;
  for (size_t i = 0; i + 2 < vertices.size(); i += 3) {
    draw_one(state, rect, vertices[i], vertices[i + 1], vertices[i + 2], target, counters);
  }
}

void clear_color(const RenderTarget& target, Rgba8 c, const PixelRect* rect) {
  const ColorView& color = target.color;
  if (color.pixels == nullptr) return;
  ClipRect r{0, 0, color.width, color.height};
  if (rect != nullptr) r = intersect(r, *rect);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  // Store one row's pixels, then copy that row into the others.
  const int bpp = bytes_per_pixel(color.format);
  uint8_t* first = color.row(r.y0) + static_cast<ptrdiff_t>(r.x0) * bpp;
  for (int x = 0; x < r.x1 - r.x0; ++x) store_pixel(color.format, first + static_cast<ptrdiff_t>(x) * bpp, c);
  const auto row_bytes = static_cast<size_t>(r.x1 - r.x0) * bpp;
  for (int y = r.y0 + 1; y < r.y1; ++y)
    std::memcpy(color.row(y) + static_cast<ptrdiff_t>(r.x0) * bpp, first, row_bytes);
}

void clear_depth(const RenderTarget& target, double depth, const PixelRect* rect) {
  const DepthView& d = target.depth;
  if (d.values == nullptr) return;
  ClipRect r{0, 0, d.width, d.height};
  if (rect != nullptr) r = intersect(r, *rect);
  const uint32_t value = depth_to_fixed(depth);
  for (int y = r.y0; y < r.y1; ++y) std::fill(d.row(y) + r.x0, d.row(y) + r.x1, value);
}

}  // namespace gazelight::raster
