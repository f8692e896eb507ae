#include "gazelight/raster/rasterizer.hpp"

#include <algorithm>

#include "fragment.hpp"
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

// Window depth to the stored integer: floor(z · 2^32) (exact: scaling by 2^32 is exact in float),
// clamped to [0, kDepthMax]. Plane evaluation may land a rounding step outside [0, 1].
uint32_t depth_to_stored(float depth) {
  if (!(depth > 0.0f)) return 0;
  if (depth >= 1.0f) return kDepthMax;
  return static_cast<uint32_t>(depth * 4294967296.0f);
}

// Offset of pixel index `pixel`'s centre from a subpixel anchor, in pixels. Exact: the subpixel
// difference is below 2^24 and the scale is a power of two.
float centre_offset(int pixel, int32_t anchor) {
  constexpr float kToPixels = 1.0f / static_cast<float>(kSubpixelOne);
  return static_cast<float>(static_cast<int32_t>(pixel * kSubpixelOne + kPixelCentre - anchor)) * kToPixels;
}

// Fills one set-up triangle. At each covered pixel centre every interpolant is its plane evaluated
// as (f0 + dfdy·oy) + dfdx·ox (detail::Plane); depth is used as is, every other attribute is
// perspective-corrected by one division: value = plane(a·q) · (1 / plane(q)). The operation order
// is fixed: faster paths reproduce it exactly.
void fill_triangle(const RenderState& state, const TriangleSetup& t, const RenderTarget& target,
                   DrawStats& stats) {
  using detail::Interpolant;
  const ColorView& color = target.color;
  const bool use_depth = state.depth_test && target.depth.values != nullptr;
  const int bytes_per_px = bytes_per_pixel(color.format);

  int64_t row_e0 = t.edges[0].value;
  int64_t row_e1 = t.edges[1].value;
  int64_t row_e2 = t.edges[2].value;
  for (int row = 0; row < t.height; ++row) {
    const int y = t.y + row;
    const float oy = centre_offset(y, t.anchor_y);
    float row_base[detail::kInterpolantCount];
    for (int i = 0; i < detail::kInterpolantCount; ++i) row_base[i] = t.planes[i].f0 + t.planes[i].dfdy * oy;
    auto evaluate = [&](Interpolant i, float ox) { return row_base[i] + t.planes[i].dfdx * ox; };

    int64_t e0 = row_e0;
    int64_t e1 = row_e1;
    int64_t e2 = row_e2;
    uint8_t* color_row = color.row(y);
    uint32_t* depth_row = use_depth ? target.depth.row(y) : nullptr;
    for (int column = 0; column < t.width; ++column) {
      if ((e0 | e1 | e2) >= 0) {  // all three biased edge values non-negative
        const int x = t.x + column;
        const float ox = centre_offset(x, t.anchor_x);
        bool passes = true;
        if (use_depth) {
          const float z = evaluate(detail::kDepth, ox);
          const uint32_t fragment_depth = depth_to_stored(z);
          passes = detail::depth_passes(state.depth_func, fragment_depth, depth_row[x]);
          if (passes && state.depth_write) depth_row[x] = fragment_depth;
        }
        if (passes) {
          const float w = 1.0f / evaluate(detail::kQ, ox);
          Rgba8 fragment{detail::to_unorm8(evaluate(detail::kColorR, ox) * w),
                         detail::to_unorm8(evaluate(detail::kColorG, ox) * w),
                         detail::to_unorm8(evaluate(detail::kColorB, ox) * w),
                         detail::to_unorm8(evaluate(detail::kColorA, ox) * w)};
          if (state.texture != nullptr) {
            const float s = evaluate(detail::kTexS, ox) * w;
            const float tc = evaluate(detail::kTexT, ox) * w;
            fragment =
                detail::apply_tex_env(state.tex_env, fragment, sample(*state.texture, state.sampler, s, tc));
          }
          if (state.secondary_color) {
            fragment = detail::add_secondary(fragment,
                                             {detail::to_unorm8(evaluate(detail::kSecondaryR, ox) * w),
                                              detail::to_unorm8(evaluate(detail::kSecondaryG, ox) * w),
                                              detail::to_unorm8(evaluate(detail::kSecondaryB, ox) * w), 0});
          }
          uint8_t* pixel = color_row + static_cast<ptrdiff_t>(x) * bytes_per_px;
          if (state.blend != BlendMode::kOff) {
            fragment = detail::blend(state.blend, fragment, load_pixel(color.format, pixel));
          }
          store_pixel(color.format, pixel, fragment);
          ++stats.fragments_written;
        }
      }
      e0 += t.edges[0].step_x;
      e1 += t.edges[1].step_x;
      e2 += t.edges[2].step_x;
    }
    row_e0 += t.edges[0].step_y;
    row_e1 += t.edges[1].step_y;
    row_e2 += t.edges[2].step_y;
  }
}

void draw_one(const RenderState& state, const ClipRect& rect, const ClipVertex& a, const ClipVertex& b,
              const ClipVertex& c, const RenderTarget& target, DrawStats& stats) {
  ++stats.triangles_submitted;
  ClippedPolygon polygon;
  if (!clip_triangle(a, b, c, polygon)) {
    ++stats.triangles_clipped_away;
    return;
  }
  // A clipped polygon is convex and keeps the triangle's orientation: fan it from vertex 0.
  for (size_t i = 1; i + 1 < polygon.count; ++i) {
    TriangleSetup setup;
    switch (detail::setup_triangle(state, rect, polygon.vertices[0], polygon.vertices[i],
                                   polygon.vertices[i + 1], setup)) {
      case SetupResult::kCulled:
        ++stats.triangles_culled;
        return;  // every fan triangle has the same facing
      case SetupResult::kDegenerate:
        ++stats.triangles_degenerate;
        continue;
      case SetupResult::kEmpty:
        continue;
      case SetupResult::kReady:
        ++stats.triangles_rasterized;
        fill_triangle(state, setup, target, stats);
        continue;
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
  const int bpp = bytes_per_pixel(color.format);
  for (int y = r.y0; y < r.y1; ++y) {
    uint8_t* row = color.row(y);
    for (int x = r.x0; x < r.x1; ++x) store_pixel(color.format, row + static_cast<ptrdiff_t>(x) * bpp, c);
  }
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
