// The fill stage (private to raster/): covered pixels of one set-up triangle through depth,
// interpolation, texture, blending and store. fill_scalar.cpp is the specification; the block fill
// (fill_blocks*.cpp) computes the same bits several pixels at a time.
#pragma once

#include <algorithm>
#include <cstdint>

#include "gazelight/raster/fill_kernels.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "triangle_setup.hpp"

namespace gazelight::raster::detail {

// The pixel arithmetic, one pixel at a time: the specification every fill path computes. Planes are
// evaluated by modular integer sums (IntPlane); the perspective divide is one IEEE single-precision
// reciprocal of the q plane, whose products with the attribute planes are truncated to integers.
// Every float operation has exact operands (integers below 2^31 converted to the nearest float) and
// a correctly rounded result, so x86-64, aarch64 and armhf give the same bits; every other step is
// integer. docs/architecture.md ("Pixel arithmetic") states the error bounds.

/// The value of `plane` at the centre of pixel (x, y), as int32_t (modulo 2^32).
inline int32_t plane_at(const IntPlane& plane, const TriangleSetup& t, int x, int y) {
  const uint32_t dx = static_cast<uint32_t>(x - t.origin_x);
  const uint32_t dy = static_cast<uint32_t>(y - t.origin_y);
  return static_cast<int32_t>(plane.v0 + plane.dx * dx + plane.dy * dy);
}

/// A depth plane's value clamped to the stored range [0, kDepthMax] (a rounding step may leave it).
inline uint32_t stored_depth(int32_t depth) {
  return depth < 0 ? 0u : std::min(static_cast<uint32_t>(depth), kDepthMax);
}

/// The q plane's smallest value used: q' · 2^30 is at least w_min / w_max · 2^30 at covered pixels,
/// and this floor keeps the reciprocal's products inside int32_t where rounding reached 0.
inline constexpr int32_t kMinQ = 512;

/// The perspective reciprocal 1 / max(q, kMinQ).
inline float perspective_reciprocal(int32_t q) {
  return 1.0f / static_cast<float>(std::max(q, kMinQ));
}

/// The reciprocal's factor for colour planes: (c · 255 + ½) = colour plane / q plane · 2^8.
inline constexpr float kColorReciprocalScale = 256.0f;

/// A colour plane's perspective-correct 8-bit value: truncate(plane · reciprocal · 256), clamped to
/// [0, 255]. |plane| < 2^31 and reciprocal · 256 <= ½, so the product converts without overflow.
inline uint8_t color_channel(int32_t plane, float color_reciprocal) {
  const auto v = static_cast<int32_t>(static_cast<float>(plane) * color_reciprocal);
  return static_cast<uint8_t>(std::clamp(v, 0, 255));
}

/// Texel coordinates are clamped to ±2^30 (in 1/256 texel) before converting: beyond the vertices'
/// range only where the reciprocal was floored.
inline constexpr float kTexelCoordinateLimit = 1073741824.0f;

/// A texture plane's perspective-correct texel coordinate in 1/256 texel, truncated toward zero.
inline int32_t texel_coordinate(int32_t plane, float texel_reciprocal) {
  const float v = static_cast<float>(plane) * texel_reciprocal;
  return static_cast<int32_t>(std::min(std::max(v, -kTexelCoordinateLimit), kTexelCoordinateLimit));
}

/// The reference fill: one pixel at a time.
void fill_triangle_scalar(const RenderState& state, const TriangleSetup& t, const RenderTarget& target,
                          DrawStats& stats);

/// The block fill: every state block_fill_covers() and any format, everything in the lanes. Returns
/// false, having drawn nothing, for other states and for triangles whose edge values do not fit its
/// 32-bit lanes (only huge guard-band triangles). `rect` is the writable rectangle the setup cut the bounding
/// box to.
bool fill_triangle_blocks(const RenderState& state, const TriangleSetup& t, const ClipRect& rect,
                          const RenderTarget& target, DrawStats& stats);

/// Fills with the state's fill path: the scalar reference, or the block fill (falling back to the
/// scalar one for huge triangles and for states the block fill does not cover).
inline void fill_triangle(const RenderState& state, const TriangleSetup& t, const ClipRect& rect,
                          const RenderTarget& target, DrawStats& stats) {
  if (state.fill_path == FillPath::kVector && block_fill_covers(state)) {
    if (fill_triangle_blocks(state, t, rect, target, stats)) return;
  }
  fill_triangle_scalar(state, t, target, stats);
}

}  // namespace gazelight::raster::detail
