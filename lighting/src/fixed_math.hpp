// Integer-only helpers of the fixed-point lighting path: IEEE-754 float ↔ fixed conversion by bit
// decoding, reciprocal square root, vector normalisation, log2/exp2 powers. Header-only so the kernel
// inlines them; no floating-point type appears in any function that runs (the kernel is compiled
// with -mgeneral-regs-only where the compiler supports it, which would reject FPU use).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

namespace gazelight::lighting::fixed {

inline constexpr int kRsqrtTableSize = 192;  // [1, 4) in steps of 1/64
inline constexpr int kLog2TableBits = 10;
inline constexpr int kExp2TableBits = 10;
/// 1/sqrt(1 + (i + 0.5)/64), Q.30.
extern const std::array<uint32_t, kRsqrtTableSize> kRsqrtTable;
/// log2(1 + i/1024), Q.30, i = 0..1024.
extern const std::array<uint32_t, (1 << kLog2TableBits) + 1> kLog2Table;
/// 2^(i/1024), Q.30, i = 0..1024.
extern const std::array<uint32_t, (1 << kExp2TableBits) + 1> kExp2Table;

inline constexpr int64_t kOneQ30 = int64_t{1} << 30;
inline constexpr int64_t kOneQ24 = int64_t{1} << 24;

inline int leading_zeros(uint64_t x) {
  return __builtin_clzll(x);
}  // x != 0

inline int64_t saturate(int64_t v, int64_t limit) {
  return v > limit ? limit : (v < -limit ? -limit : v);
}
inline int64_t abs64(int64_t v) {
  return v < 0 ? -v : v;
}

/// The bits of the float at `p`, read without touching an FPU register.
inline uint32_t load_bits(const void* p) {
  uint32_t bits;
  std::memcpy(&bits, p, sizeof bits);
  return bits;
}

/// Rounds the float with IEEE-754 bits `bits` to a fixed-point value with `frac_bits` fractional
/// bits, saturating at ±2^62. NaN and denormals give 0, infinities saturate.
inline int64_t from_float_bits(uint32_t bits, int frac_bits) {
  const bool negative = (bits >> 31) != 0;
  const int exponent = static_cast<int>((bits >> 23) & 0xFFu);
  const int64_t mantissa = static_cast<int64_t>(bits & 0x7FFFFFu) | (int64_t{1} << 23);
  constexpr int64_t kSaturated = int64_t{1} << 62;
  int64_t magnitude;
  if (exponent == 0xFF) {
    magnitude = (bits & 0x7FFFFFu) != 0 ? 0 : kSaturated;
  } else if (exponent == 0) {
    magnitude = 0;
  } else {
    const int shift = exponent - 150 + frac_bits;  // value = mantissa · 2^(exponent − 150)
    if (shift >= 0) {
      magnitude = shift > 38 ? kSaturated : mantissa << shift;
    } else if (shift < -25) {
      magnitude = 0;
    } else {
      magnitude = (mantissa + (int64_t{1} << (-shift - 1))) >> -shift;  // round half up
    }
  }
  return negative ? -magnitude : magnitude;
}

/// The unbiased exponent of a float's bits (−127 for zero and denormals).
inline int float_exponent(uint32_t bits) {
  return static_cast<int>((bits >> 23) & 0xFFu) - 127;
}

/// IEEE-754 bits of v·2^-24 for v in [0, 2^24] (exact: at most 25 significant bits, 2^24 itself).
inline uint32_t float_bits_from_q24(int64_t v) {
  if (v <= 0) return 0;
  if (v >= kOneQ24) return 0x3F800000u;                          // 1.0f
  const int msb = 63 - leading_zeros(static_cast<uint64_t>(v));  // < 24
  const uint32_t mantissa = static_cast<uint32_t>(v << (23 - msb)) & 0x7FFFFFu;
  return (static_cast<uint32_t>(msb - 24 + 127) << 23) | mantissa;
}

/// 1/sqrt(s) = y · 2^(half_shift − 61) with y in Q.30 (in (0.5, 1]) accurate to < 2^-28 relative.
struct Rsqrt {
  int64_t y;
  int half_shift;
};
inline Rsqrt rsqrt(uint64_t s) {  // s != 0
  const int even_shift = leading_zeros(s) & ~1;
  const uint32_t x = static_cast<uint32_t>((s << even_shift) >> 32);  // [2^30, 2^32): [1, 4) in Q.30
  int64_t y = kRsqrtTable[(x >> 24) - 64];
  for (int step = 0; step < 2; ++step) {  // Newton: y ← y·(3 − x·y²)/2
    const int64_t y2 = (y * y) >> 30;
    const int64_t xy2 = (static_cast<int64_t>(x) * y2) >> 30;
    y = (y * (3 * kOneQ30 - xy2)) >> 31;
  }
  return {y, even_shift / 2};
}

/// A unit vector in Q.30 along (a, b, c), and the vector's length as length_mantissa · 2^length_shift
/// in the input's units (length_mantissa has 29 to 31 significant bits). The zero vector gives zero.
struct Normalized {
  int32_t v[3];
  int64_t length_mantissa;
  int length_shift;
};
inline Normalized normalize(int64_t a, int64_t b, int64_t c) {
  Normalized out{{0, 0, 0}, 0, 0};
  const uint64_t largest = static_cast<uint64_t>(abs64(a) | abs64(b) | abs64(c));
  if (largest == 0) return out;
  // Block scaling: bring the largest component to [2^29, 2^31) so the sum of squares fits 64 bits
  // and the result has full relative precision whatever the vector's length.
  const int shift = (63 - leading_zeros(largest)) - 29;
  int64_t s[3] = {a, b, c};
  for (int64_t& component : s) component = shift >= 0 ? component >> shift : component << -shift;
  const uint64_t sum = static_cast<uint64_t>(s[0] * s[0]) + static_cast<uint64_t>(s[1] * s[1]) +
                       static_cast<uint64_t>(s[2] * s[2]);
  const Rsqrt r = rsqrt(sum);
  const int unit_shift = 31 - r.half_shift;  // s·y·2^(half_shift − 61) in Q.30
  int64_t length = 0;
  for (int i = 0; i < 3; ++i) {
    const int64_t unit = saturate((s[i] * r.y) >> unit_shift, kOneQ30);
    out.v[i] = static_cast<int32_t>(unit);
    length += s[i] * unit;
  }
  out.length_mantissa = length >> 30;
  out.length_shift = shift;
  return out;
}

/// Dot product of two Q.30 vectors (components |v| ≤ 2^31), in Q.30.
inline int64_t dot_q30(const int64_t a[3], const int32_t b[3]) {
  return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) >> 30;
}
inline int64_t dot_q30(const int32_t a[3], const int32_t b[3]) {
  return (static_cast<int64_t>(a[0]) * b[0] + static_cast<int64_t>(a[1]) * b[1] +
          static_cast<int64_t>(a[2]) * b[2]) >>
         30;
}

/// (a · b) >> shift for a, b ≥ 0 without overflow (a 128-bit product from 32-bit halves), saturating
/// at 2^62.
inline int64_t mul_shift(uint64_t a, uint64_t b, int shift) {  // 0 < shift < 64
  const uint64_t al = a & 0xFFFFFFFFu, ah = a >> 32, bl = b & 0xFFFFFFFFu, bh = b >> 32;
  const uint64_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
  const uint64_t mid = (ll >> 32) + (lh & 0xFFFFFFFFu) + (hl & 0xFFFFFFFFu);
  const uint64_t low = (mid << 32) | (ll & 0xFFFFFFFFu);
  const uint64_t high = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
  constexpr uint64_t kSaturated = uint64_t{1} << 62;
  if ((high >> shift) != 0) return static_cast<int64_t>(kSaturated);
  const uint64_t result = (high << (64 - shift)) | (low >> shift);
  return static_cast<int64_t>(result > kSaturated ? kSaturated : result);
}

/// log2(x · 2^-30) in Q.30 for x > 0.
inline int64_t log2_q30(uint64_t x) {
  const int msb = 63 - leading_zeros(x);
  const uint32_t mantissa =
      msb >= 31 ? static_cast<uint32_t>(x >> (msb - 31)) : static_cast<uint32_t>(x << (31 - msb));
  const uint32_t fraction = mantissa & 0x7FFFFFFFu;  // Q.31 in [0, 1)
  constexpr int kRemBits = 31 - kLog2TableBits;
  const uint32_t index = fraction >> kRemBits;
  const int64_t remainder = fraction & ((1u << kRemBits) - 1);
  const int64_t t0 = kLog2Table[index], t1 = kLog2Table[index + 1];
  return (static_cast<int64_t>(msb - 30) << 30) + t0 + (((t1 - t0) * remainder) >> kRemBits);
}

/// 2^(y · 2^-30) in Q.30, saturating at kMaxPowerQ30.
inline constexpr int64_t kMaxPowerQ30 = int64_t{16} << 30;
inline int64_t exp2_q30(int64_t y) {
  const int64_t integer = y >> 30;  // floor
  const uint32_t fraction = static_cast<uint32_t>(y & (kOneQ30 - 1));
  if (integer >= 4) return kMaxPowerQ30;
  if (integer < -31) return 0;
  constexpr int kRemBits = 30 - kExp2TableBits;
  const uint32_t index = fraction >> kRemBits;
  const int64_t remainder = fraction & ((1u << kRemBits) - 1);
  const int64_t t0 = kExp2Table[index], t1 = kExp2Table[index + 1];
  const int64_t mantissa = t0 + (((t1 - t0) * remainder) >> kRemBits);  // [2^30, 2^31]
  return integer >= 0 ? mantissa << integer : mantissa >> -integer;
}

/// max(x, 0)^e for x in Q.30 and e in Q.24 (e ≥ 0), with 0^0 = 1, in Q.30.
inline int64_t power_q30(int64_t x, int64_t exponent_q24) {
  if (exponent_q24 == 0) return kOneQ30;
  if (x <= 0) return 0;
  const int64_t log = log2_q30(static_cast<uint64_t>(x));
  // |log| < 2^36 and e < 2^31: drop 6 bits of the logarithm so the product fits 63 bits.
  return exp2_q30(((log >> 6) * exponent_q24) >> 18);
}

}  // namespace gazelight::lighting::fixed
