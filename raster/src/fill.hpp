// The fill stage (private to raster/): covered pixels of one set-up triangle through depth,
// interpolation, texture, blending and store. fill_scalar.cpp is the specification; the block fill
// (fill_blocks*.cpp) computes the same bits several pixels at a time.
#pragma once

#include <cstdint>

#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "triangle_setup.hpp"

namespace gazelight::raster::detail {

/// Window depth to the stored integer: floor(z · 2^32) (exact: scaling by 2^32 is exact in float),
/// clamped to [0, kDepthMax]. Plane evaluation may land a rounding step outside [0, 1].
inline uint32_t depth_to_stored(float depth) {
  if (!(depth > 0.0f)) return 0;
  if (depth >= 1.0f) return kDepthMax;
  return static_cast<uint32_t>(depth * 4294967296.0f);
}

/// Offset of pixel index `pixel`'s centre from a subpixel anchor, in pixels. Exact: the subpixel
/// difference is below 2^24 and the scale is a power of two.
inline float centre_offset(int pixel, int32_t anchor) {
  constexpr float kToPixels = 1.0f / static_cast<float>(kSubpixelOne);
  return static_cast<float>(static_cast<int32_t>(pixel * kSubpixelOne + kPixelCentre - anchor)) * kToPixels;
}

/// Each interpolant's plane at the start of a row, (f0 + dfdy·oy), for the interpolants `state`
/// uses (depth, q and colour always; secondary colour and texture coordinates when enabled).
inline void compute_row_base(const RenderState& state, const TriangleSetup& t, float oy,
                             float (&row_base)[kInterpolantCount]) {
  auto span = [&](int first, int last) {
    for (int i = first; i < last; ++i) row_base[i] = t.planes[i].f0 + t.planes[i].dfdy * oy;
  };
  span(kDepth, kColorA + 1);
  if (state.secondary_color) span(kSecondaryR, kSecondaryB + 1);
  if (state.texture != nullptr) span(kTexS, kTexT + 1);
}

/// The reference fill: one pixel at a time.
void fill_triangle_scalar(const RenderState& state, const TriangleSetup& t, const RenderTarget& target,
                          DrawStats& stats);

/// The block fill: any state and format, everything in the lanes. Returns false, having drawn
/// nothing, for triangles whose edge values do not fit its 32-bit lanes (only huge guard-band
/// triangles). `rect` is the writable rectangle the setup cut the bounding box to.
bool fill_triangle_blocks(const RenderState& state, const TriangleSetup& t, const ClipRect& rect,
                          const RenderTarget& target, DrawStats& stats);

/// Fills with the state's fill path: the scalar reference, or the block fill (falling back to the
/// scalar one for huge triangles).
inline void fill_triangle(const RenderState& state, const TriangleSetup& t, const ClipRect& rect,
                          const RenderTarget& target, DrawStats& stats) {
  if (state.fill_path == FillPath::kVector) {
    if (fill_triangle_blocks(state, t, rect, target, stats)) return;
  }
  fill_triangle_scalar(state, t, target, stats);
}

}  // namespace gazelight::raster::detail
