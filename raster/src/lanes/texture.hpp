// Texture sampling in the lanes (private to raster/): sample_fixed() of texture.cpp for kLanes
// texel coordinates at once, with the same integer arithmetic, so every bit matches. Texel reads are a lane
// loop (SSE2 and NEON have no gather); everything around them is vector arithmetic.
#pragma once

#include <cstdint>
#include <cstring>
#include <utility>

#include "fragment.hpp"
#include "gazelight/core/simd.hpp"
#include "gazelight/raster/texture.hpp"
#include "pixels.hpp"

namespace gazelight::raster::detail::lanes {

/// How one texture axis maps an integer texel index into [0, size) (texture.cpp's wrap_index()).
struct TextureAxis {
  enum class Wrap : uint8_t { kClamp, kRepeatPowerOfTwo, kRepeat };
  Wrap wrap = Wrap::kClamp;
  int32_t size = 1;
  // Splatted once per triangle rather than per block: size − 1 (the last texel, and the
  // power-of-two wrap mask).
  I32 last_lanes = simd::splat(0);
};

/// A texture as the lanes read it: texels as little-endian uint32 (bytes R, G, B, A).
struct LaneTexture {
  const uint8_t* texels = nullptr;
  int32_t row_texels = 1;
  I32 row_texels_lanes = simd::splat(1);
  /// Both sizes below 2^15, so a row's first texel index y · row_texels is a 16-bit product.
  bool small = true;
  TextureAxis s;
  TextureAxis t;
};

inline TextureAxis make_texture_axis(int size, TextureWrap wrap) {
  TextureAxis axis;
  axis.size = size;
  axis.last_lanes = simd::splat(size - 1);
  if (wrap == TextureWrap::kClampToEdge) {
    axis.wrap = TextureAxis::Wrap::kClamp;
  } else {
    // For a power of two, index & (size − 1) is index % size made non-negative.
    axis.wrap = (size & (size - 1)) == 0 ? TextureAxis::Wrap::kRepeatPowerOfTwo : TextureAxis::Wrap::kRepeat;
  }
  return axis;
}

/// The lane view of `texture`; an empty texture samples as white (sample()), which a 1×1 white
/// texture gives for every coordinate, filter and wrap.
inline LaneTexture make_lane_texture(const Texture& texture, const Sampler& sampler) {
  static constexpr Rgba8 kWhite{255, 255, 255, 255};
  LaneTexture lane;
  const bool empty = texture.empty();
  lane.texels = reinterpret_cast<const uint8_t*>(empty ? &kWhite : &texture.texel(0, 0));
  lane.row_texels = empty ? 1 : texture.width();
  lane.row_texels_lanes = simd::splat(lane.row_texels);
  lane.s = make_texture_axis(empty ? 1 : texture.width(), sampler.wrap_s);
  lane.t = make_texture_axis(empty ? 1 : texture.height(), sampler.wrap_t);
  lane.small = lane.s.size < 32768 && lane.t.size < 32768;
  return lane;
}

/// wrap_index() of every lane.
inline I32 wrap_index(const TextureAxis& axis, I32 index) {
  switch (axis.wrap) {
    case TextureAxis::Wrap::kClamp: {
      const I32 low = index < 0 ? simd::splat(0) : index;
      return low > axis.last_lanes ? axis.last_lanes : low;
    }
    case TextureAxis::Wrap::kRepeatPowerOfTwo:
      return index & axis.last_lanes;
    case TextureAxis::Wrap::kRepeat:
      break;
  }
  I32 wrapped;
  for (int i = 0; i < kLanes; ++i) {
    const int32_t r = index[i] % axis.size;
    wrapped[i] = r < 0 ? r + axis.size : r;
  }
  return wrapped;
}

/// A lane mask: wrap_index(axis, index + 1) is wrapped + 1, where wrapped is wrap_index(axis, index)
/// (so the bilinear taps of the lane are neighbours in memory), without computing the second wrap.
/// Repeat: the next index wraps to wrapped + 1 unless wrapped is the last texel. Clamp: only indices
/// inside [0, size − 2] clamp to themselves and have a neighbour that does too.
inline I32 next_is_adjacent(const TextureAxis& axis, I32 index, I32 wrapped) {
  const I32 not_last = wrapped != axis.last_lanes;
  return axis.wrap == TextureAxis::Wrap::kClamp ? not_last & (index == wrapped) : not_last;
}

/// The texels at row-major indices `index`, one per lane.
inline U32 read_texels(const LaneTexture& texture, I32 index) {
  U32 texels;
  for (int i = 0; i < kLanes; ++i) {
    uint32_t texel = 0;
    std::memcpy(&texel, texture.texels + static_cast<size_t>(index[i]) * 4, sizeof(texel));
    texels[i] = texel;
  }
  return texels;
}

/// The four taps of every lane's bilinear footprint when they are texels side by side in two
/// adjacent rows (no wrap or clamp between them): `index` is the top-left tap. One 8-byte load per
/// row and lane instead of two 4-byte ones, then split into the taps.
struct TexelSquare {
  U32 t00, t10, t01, t11;
};
inline TexelSquare read_texel_squares(const LaneTexture& texture, I32 index) {
  using Pairs = uint64_t __attribute__((vector_size(sizeof(U32))));  // kLanes / 2 pairs
  constexpr int kPairs = kLanes / 2;
  const size_t row_bytes = static_cast<size_t>(texture.row_texels) * 4;
  // Lanes 0 .. kPairs − 1 and kPairs .. kLanes − 1 of the top and bottom rows.
  Pairs top_low, top_high, bottom_low, bottom_high;
  auto load_pair = [](const uint8_t* p) {
    uint64_t pair = 0;
    std::memcpy(&pair, p, sizeof(pair));
    return pair;
  };
  for (int i = 0; i < kPairs; ++i) {
    // Indices are non-negative: zero-extending them is free.
    const uint8_t* low = texture.texels + size_t{static_cast<uint32_t>(index[i])} * 4;
    const uint8_t* high = texture.texels + size_t{static_cast<uint32_t>(index[i + kPairs])} * 4;
    top_low[i] = load_pair(low);
    bottom_low[i] = load_pair(low + row_bytes);
    top_high[i] = load_pair(high);
    bottom_high[i] = load_pair(high + row_bytes);
  }
  // The even 32-bit lanes of a row's pairs are its left taps, the odd ones its right taps.
  auto split = [](Pairs l, Pairs h) {
    const auto a = reinterpret_cast<U32>(l);
    const auto b = reinterpret_cast<U32>(h);
#if defined(__AVX2__)
    return std::pair{__builtin_shufflevector(a, b, 0, 2, 4, 6, 8, 10, 12, 14),
                     __builtin_shufflevector(a, b, 1, 3, 5, 7, 9, 11, 13, 15)};
#else
    return std::pair{__builtin_shufflevector(a, b, 0, 2, 4, 6), __builtin_shufflevector(a, b, 1, 3, 5, 7)};
#endif
  };
  const auto [t00, t10] = split(top_low, top_high);
  const auto [t01, t11] = split(bottom_low, bottom_high);
  return {t00, t10, t01, t11};
}

/// The index of the first texel of each lane's row `y` (in [0, height)).
inline I32 row_start(const LaneTexture& texture, I32 y) {
  return texture.small ? simd::multiply_small(y, texture.row_texels_lanes) : y * texture.row_texels_lanes;
}

/// sample_fixed() with the nearest filter, for every lane.
[[gnu::always_inline]] inline Channels sample_nearest(const LaneTexture& texture, I32 u, I32 v) {
  const I32 x = wrap_index(texture.s, u >> kTexelFractionBits);
  const I32 y = wrap_index(texture.t, v >> kTexelFractionBits);
  return unpack(PixelFormat::kRgba8888, read_texels(texture, row_start(texture, y) + x));
}

/// Whether `texture` repeats with a power-of-two size on both axes and is small (the bilinear
/// sampling of a `kRepeatPowerOfTwo` kernel: GL's default wrap, and what most scenes' textures are).
inline bool repeats_power_of_two(const LaneTexture& texture) {
  return texture.small && texture.s.wrap == TextureAxis::Wrap::kRepeatPowerOfTwo &&
         texture.t.wrap == TextureAxis::Wrap::kRepeatPowerOfTwo;
}

/// sample_fixed() with the bilinear filter, for every lane, as interleaved pixels: the four taps
/// widened to 16-bit channels, two 8-bit lerps across and one down (pixels.hpp), the same
/// integer arithmetic as texture.cpp. Inlined into the fill, so the channels stay in registers.
/// `kRepeatPowerOfTwo`: the caller has checked repeats_power_of_two(texture), so the wrap and the
/// row multiply need no per-block branch.
template <bool kRepeatPowerOfTwo>
[[gnu::always_inline]] inline Pixels16 sample_bilinear(const LaneTexture& texture, I32 u, I32 v) {
  const I32 us = u - kTexelFractionOne / 2;
  const I32 vs = v - kTexelFractionOne / 2;
  const I32 floor_s = us >> kTexelFractionBits;
  const I32 floor_t = vs >> kTexelFractionBits;
  const I32 wx = us & (kTexelFractionOne - 1);
  const I32 wy = vs & (kTexelFractionOne - 1);
  I32 x0, y0, row0, apart;  // apart: a lane whose taps are not a 2 × 2 square in memory
  if constexpr (kRepeatPowerOfTwo) {
    x0 = floor_s & texture.s.last_lanes;
    y0 = floor_t & texture.t.last_lanes;
    row0 = simd::multiply_small(y0, texture.row_texels_lanes);
    apart = (x0 == texture.s.last_lanes) | (y0 == texture.t.last_lanes);
  } else {
    x0 = wrap_index(texture.s, floor_s);
    y0 = wrap_index(texture.t, floor_t);
    row0 = row_start(texture, y0);
    apart = ~(next_is_adjacent(texture.s, floor_s, x0) & next_is_adjacent(texture.t, floor_t, y0));
  }
  U32 t00, t10, t01, t11;
  // Mostly no wrap or clamp falls between the taps: they are a 2 × 2 square of texels.
  if (!simd::any(apart)) {
    const TexelSquare square = read_texel_squares(texture, row0 + x0);
    t00 = square.t00;
    t10 = square.t10;
    t01 = square.t01;
    t11 = square.t11;
  } else {
    const I32 x1 = wrap_index(texture.s, floor_s + 1);
    const I32 row1 = row_start(texture, wrap_index(texture.t, floor_t + 1));
    t00 = read_texels(texture, row0 + x0);
    t10 = read_texels(texture, row0 + x1);
    t01 = read_texels(texture, row1 + x0);
    t11 = read_texels(texture, row1 + x1);
  }
  const Pixels16 weight_x = per_pixel(wx);
  const Pixels16 keep_x = complement256(weight_x);
  const Pixels16 weight_y = per_pixel(wy);
  const Pixels16 keep_y = complement256(weight_y);
  const Pixels16 top = lerp8(widen(t00), widen(t10), keep_x, weight_x);
  const Pixels16 bottom = lerp8(widen(t01), widen(t11), keep_x, weight_x);
  return lerp8(top, bottom, keep_y, weight_y);
}

}  // namespace gazelight::raster::detail::lanes
