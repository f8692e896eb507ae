// Per-lane fragment arithmetic shared by the vector fills (private to raster/): the same operations
// as the scalar helpers in fill.hpp and fragment.hpp, one pixel per lane, giving the same bits.
#pragma once

#include <cstdint>

#include "../fill.hpp"
#include "../triangle_setup.hpp"
#include "gazelight/core/simd.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::raster::detail::lanes {

using simd::F32;
using simd::I32;
using simd::kLanes;
using simd::U32;

/// An edge function in 32-bit lanes. Every edge value of a triangle differs from the others by
/// multiples of 256 (its steps are dx·256 and −dy·256), so E >= 0 exactly when floor(E / 256) >= 0.
/// That folded value steps by dx and −dy and fits a lane wherever it stays within ±2^30.
struct FoldedEdge {
  int32_t row_start = 0;  // floor(E / 256) at the bounding box's first pixel
  int32_t step_x = 0;     // per pixel to the right
  int32_t step_y = 0;     // per row down
};

/// Folds `e` for a walk over `columns` × `rows` pixels from the bounding box's first pixel. False
/// when the folded value leaves ±2^30 somewhere there (only huge guard-band triangles).
inline bool fold_edge(const Edge& e, int columns, int rows, FoldedEdge& out) {
  constexpr int64_t kLaneLimit = int64_t{1} << 30;
  const int64_t start = e.value >> 8;  // arithmetic shift: floor division by 256
  const int64_t step_x = e.step_x >> 8;
  const int64_t step_y = e.step_y >> 8;
  // The folded value is linear: its extremes over the walked rectangle are at its corners.
  const int64_t right = start + step_x * columns;
  const int64_t down = step_y * rows;
  for (int64_t corner : {start, right, start + down, right + down}) {
    if (corner >= kLaneLimit || corner <= -kLaneLimit) return false;
  }
  out = {static_cast<int32_t>(start), static_cast<int32_t>(step_x), static_cast<int32_t>(step_y)};
  return true;
}

/// stored_depth() of every lane: the depth plane clamped to [0, kDepthMax].
inline U32 stored_depth(I32 depth) {
  const I32 low = depth < 0 ? simd::splat(0) : depth;
  const I32 max = simd::splat(static_cast<int32_t>(kDepthMax));
  return reinterpret_cast<U32>(low > max ? max : low);
}

/// perspective_reciprocal() of every lane: 1 / max(q, kMinQ), an IEEE division per lane.
inline F32 perspective_reciprocal(I32 q) {
  const I32 min_q = simd::splat(kMinQ);
  return simd::constant(1.0f) / simd::to_float(q < min_q ? min_q : q);
}

/// color_channel() of every lane. The clamp runs on the float product before truncating (one max
/// and one min instruction); truncate(clamp(x, 0, 255)) equals clamp(truncate(x), 0, 255) for every
/// finite x, and the product is finite.
inline I32 color_channel(I32 plane, F32 color_reciprocal) {
  const F32 product = simd::to_float(plane) * color_reciprocal;
  const F32 clamped =
      simd::min_else_second(simd::max_else_second(product, simd::constant(0.0f)), simd::constant(255.0f));
  return simd::to_int_truncate(clamped);
}

/// texel_coordinate() of every lane.
inline I32 texel_coordinate(I32 plane, F32 texel_reciprocal) {
  const F32 product = simd::to_float(plane) * texel_reciprocal;
  const F32 clamped =
      simd::min_else_second(simd::max_else_second(product, simd::constant(-kTexelCoordinateLimit)),
                            simd::constant(kTexelCoordinateLimit));
  return simd::to_int_truncate(clamped);
}

/// round(v · max / 255) of every lane for v in [0, 255] and max 31 or 63 (store_pixel()'s
/// narrowing): x · 0x8081 >> 23 is floor(x / 255) for every x below 2^16 (checked exhaustively),
/// and here x <= 16,192, so the product fits 32 bits. Shifts and adds: SSE2 has no 32-bit lane
/// multiply.
template <int kMax>
inline U32 narrow_channel(U32 v) {
  static_assert(kMax == 31 || kMax == 63);
  constexpr int kShift = kMax == 31 ? 5 : 6;
  const U32 x = (v << kShift) - v + 127u;
  return ((x << 15) + (x << 7) + x) >> 23;
}

/// Packs 8-bit channels into one pixel per lane: the 32-bit value of a 4-byte format, or the
/// 16-bit value of RGB565 in a lane's low half (store_pixel()).
inline U32 pack(PixelFormat format, I32 r, I32 g, I32 b, I32 a) {
  const U32 ur = reinterpret_cast<U32>(r);
  const U32 ug = reinterpret_cast<U32>(g);
  const U32 ub = reinterpret_cast<U32>(b);
  if (format == PixelFormat::kXrgb8888) return (ur << 16) | (ug << 8) | ub | 0xFF000000u;
  if (format == PixelFormat::kRgb565) {
    return (narrow_channel<31>(ur) << 11) | (narrow_channel<63>(ug) << 5) | narrow_channel<31>(ub);
  }
  return ur | (ug << 8) | (ub << 16) | (reinterpret_cast<U32>(a) << 24);  // bytes R, G, B, A
}

/// The 8-bit channels of pixels (load_pixel(): XRGB8888 and RGB565 read alpha 255, RGB565 expands
/// by bit replication).
struct Channels {
  I32 r, g, b, a;
};
inline Channels unpack(PixelFormat format, U32 pixels) {
  const I32 p = reinterpret_cast<I32>(pixels);
  if (format == PixelFormat::kXrgb8888)
    return {(p >> 16) & 0xFF, (p >> 8) & 0xFF, p & 0xFF, simd::splat(255)};
  if (format == PixelFormat::kRgb565) {
    const I32 r5 = (p >> 11) & 0x1F;
    const I32 g6 = (p >> 5) & 0x3F;
    const I32 b5 = p & 0x1F;
    return {(r5 << 3) | (r5 >> 2), (g6 << 2) | (g6 >> 4), (b5 << 3) | (b5 >> 2), simd::splat(255)};
  }
  return {p & 0xFF, (p >> 8) & 0xFF, (p >> 16) & 0xFF, reinterpret_cast<I32>(pixels >> 24)};
}

/// multiply_unorm8() of every lane: round(a · b / 255) for a, b in [0, 255].
inline I32 multiply_unorm8(I32 a, I32 b) {
  const I32 product = simd::multiply_small(a, b) + 128;
  return (product + (product >> 8)) >> 8;
}

/// divide_by_255() of every lane: round(x / 255) for x in [0, 255 · 255].
inline I32 divide_by_255(I32 x) {
  const I32 biased = x + 128;
  return (biased + (biased >> 8)) >> 8;
}

/// min(a + b, 255), the saturating add of secondary colour and additive blending.
inline I32 add_saturate(I32 a, I32 b) {
  const I32 sum = a + b;
  return sum < 255 ? sum : simd::splat(255);
}

/// The sum of the lanes (counts accumulated as 0 or 1 per lane).
inline uint64_t sum(I32 counts) {
  uint64_t total = 0;
  for (int i = 0; i < kLanes; ++i) total += static_cast<uint32_t>(counts[i]);
  return total;
}

}  // namespace gazelight::raster::detail::lanes
