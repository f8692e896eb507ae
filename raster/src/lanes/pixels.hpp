// Pixel-interleaved 16-bit lanes (private to raster/): the kLanes pixels of a block as one vector of
// 4 · kLanes uint16_t, channels R, G, B, A of each pixel side by side (the bytes of RGBA8888 memory
// widened). Bilinear filtering, MODULATE and the store of 32-bit pixels run here, eight channels per
// 128-bit register, where the channel-per-vector layout of fragment.hpp spends a 32-bit lane on
// each 8-bit value. Conversions to and from that layout sit beside it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "fragment.hpp"
#include "gazelight/core/simd.hpp"

namespace gazelight::raster::detail::lanes {

/// 128-bit pieces: four 32-bit lanes, eight 16-bit channels (two pixels), sixteen bytes.
using Quad = uint32_t __attribute__((vector_size(16)));
using Channels8 = uint16_t __attribute__((vector_size(16)));
using Bytes16 = uint8_t __attribute__((vector_size(16)));
inline constexpr size_t kQuads = kLanes / 4;
/// 128-bit parts of a Pixels16: two pixels each.
inline constexpr size_t kParts = kLanes / 2;

/// The channels of kLanes pixels, R, G, B, A per pixel, each below 2^16, two pixels per 128-bit
/// part. Parts rather than one wide vector: GCC then emits each interleave as the ISA's unpack
/// instruction instead of moving lanes through memory.
struct Pixels16 {
  Channels8 part[kParts];
};

/// The 128-bit quads of a lane vector, and back.
[[gnu::always_inline]] inline Quad quad(U32 v, size_t index) {
#if defined(__AVX2__)
  return index == 0 ? __builtin_shufflevector(v, v, 0, 1, 2, 3) : __builtin_shufflevector(v, v, 4, 5, 6, 7);
#else
  (void)index;
  return v;
#endif
}
[[gnu::always_inline]] inline U32 join(const Quad (&quads)[kQuads]) {
#if defined(__AVX2__)
  return __builtin_shufflevector(quads[0], quads[1], 0, 1, 2, 3, 4, 5, 6, 7);
#else
  return quads[0];
#endif
}

/// The four bytes of each lane's 32-bit pixel as its four channels (byte 0 first).
[[gnu::always_inline]] inline Pixels16 widen(U32 pixels) {
  Pixels16 out;
  const Bytes16 zero{};
  for (size_t q = 0; q < kQuads; ++q) {
    const auto bytes = reinterpret_cast<Bytes16>(quad(pixels, q));
    out.part[2 * q] = reinterpret_cast<Channels8>(
        __builtin_shufflevector(bytes, zero, 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23));
    out.part[2 * q + 1] = reinterpret_cast<Channels8>(
        __builtin_shufflevector(bytes, zero, 8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31));
  }
  return out;
}

/// The low bytes of the channels as 32-bit pixels (every channel must be below 256).
[[gnu::always_inline]] inline U32 narrow(const Pixels16& channels) {
  Quad quads[kQuads];
  for (size_t q = 0; q < kQuads; ++q) {
#if defined(__SSE2__)
    quads[q] = reinterpret_cast<Quad>(_mm_packus_epi16(reinterpret_cast<__m128i>(channels.part[2 * q]),
                                                       reinterpret_cast<__m128i>(channels.part[2 * q + 1])));
#else
    const auto low = reinterpret_cast<Bytes16>(channels.part[2 * q]);
    const auto high = reinterpret_cast<Bytes16>(channels.part[2 * q + 1]);
    quads[q] = reinterpret_cast<Quad>(
        __builtin_shufflevector(low, high, 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30));
#endif
  }
  return join(quads);
}

/// Lanes of `low` and `high` side by side in pixel parts: low0, high0, low1, high1, ...
[[gnu::always_inline]] inline Pixels16 interleave_pairs(U32 low, U32 high) {
  Pixels16 out;
  for (size_t q = 0; q < kQuads; ++q) {
    const Quad l = quad(low, q);
    const Quad h = quad(high, q);
    out.part[2 * q] = reinterpret_cast<Channels8>(__builtin_shufflevector(l, h, 0, 4, 1, 5));
    out.part[2 * q + 1] = reinterpret_cast<Channels8>(__builtin_shufflevector(l, h, 2, 6, 3, 7));
  }
  return out;
}

/// A per-pixel value in [0, 2^16) (one per lane) in all four channels of its pixel.
[[gnu::always_inline]] inline Pixels16 per_pixel(I32 value) {
  const U32 pair = reinterpret_cast<U32>(value | (value << 16));
  return interleave_pairs(pair, pair);
}

/// Channel vectors (each lane's value in [0, 2^16)) interleaved into pixels.
[[gnu::always_inline]] inline Pixels16 interleave(I32 r, I32 g, I32 b, I32 a) {
  return interleave_pairs(reinterpret_cast<U32>(r | (g << 16)), reinterpret_cast<U32>(b | (a << 16)));
}

/// The pixels' channels as one vector per channel.
[[gnu::always_inline]] inline Channels deinterleave(const Pixels16& pixels) {
  Quad rg[kQuads];
  Quad ba[kQuads];
  for (size_t q = 0; q < kQuads; ++q) {
    const auto a = reinterpret_cast<Quad>(pixels.part[2 * q]);
    const auto b = reinterpret_cast<Quad>(pixels.part[2 * q + 1]);
    rg[q] = __builtin_shufflevector(a, b, 0, 2, 4, 6);
    ba[q] = __builtin_shufflevector(a, b, 1, 3, 5, 7);
  }
  const U32 red_green = join(rg);
  const U32 blue_alpha = join(ba);
  return {reinterpret_cast<I32>(red_green & 0xFFFFu), reinterpret_cast<I32>(red_green >> 16),
          reinterpret_cast<I32>(blue_alpha & 0xFFFFu), reinterpret_cast<I32>(blue_alpha >> 16)};
}

/// RGBA8888 pixels (bytes R, G, B, A) as XRGB8888 (bytes B, G, R, 0xFF): shifts and masks on the
/// 32-bit lanes, which every ISA has (a 16-bit lane shuffle of the wide vector is not).
[[gnu::always_inline]] inline U32 rgba_to_xrgb(U32 p) {
  return ((p & 0xFFu) << 16) | ((p >> 16) & 0xFFu) | (p & 0xFF00u) | 0xFF000000u;
}

/// The 8-bit lerp of texture.cpp's bilinear filter, (a · keep + b · weight + 128) >> 8 with
/// keep = 256 − weight: for channels below 256 every product and sum stays below 2^16.
[[gnu::always_inline]] inline Pixels16 lerp8(const Pixels16& a, const Pixels16& b, const Pixels16& keep,
                                             const Pixels16& weight) {
  Pixels16 out;
  for (size_t i = 0; i < kParts; ++i)
    out.part[i] = (a.part[i] * keep.part[i] + b.part[i] * weight.part[i] + 128) >> 8;
  return out;
}

/// 256 − weight in every channel.
[[gnu::always_inline]] inline Pixels16 complement256(const Pixels16& weight) {
  Pixels16 out;
  for (size_t i = 0; i < kParts; ++i) out.part[i] = 256 - weight.part[i];
  return out;
}

/// multiply_unorm8() of every channel: round(a · b / 255) for a, b in [0, 255]; the sum
/// p + (p >> 8) is at most 65,407, so it fits.
[[gnu::always_inline]] inline Pixels16 multiply_unorm8(const Pixels16& a, const Pixels16& b) {
  Pixels16 out;
  for (size_t i = 0; i < kParts; ++i) {
    const Channels8 product = a.part[i] * b.part[i] + 128;
    out.part[i] = (product + (product >> 8)) >> 8;
  }
  return out;
}

}  // namespace gazelight::raster::detail::lanes
