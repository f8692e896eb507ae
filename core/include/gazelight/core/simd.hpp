// The vector-lane layer of gazelight's kernels (the rasterizer's fill and lighting's vertex and
// controller loops): fixed-width lanes on GCC/Clang vector extensions. kLanes is 8 where AVX2 is
// available at compile time, 4 otherwise (SSE2 on x86-64, NEON on ARM). Every kernel is written once
// against these types; the compiler emits the ISA's instructions. Lane k of every float operation
// is the scalar IEEE operation on element k. For use inside gazelight's source files only: the
// lane width depends on the compiler flags, so no interface type carries these vectors.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gazelight::simd {

#if defined(__AVX2__)
inline constexpr int kLanes = 8;
#else
inline constexpr int kLanes = 4;
#endif

using F32 = float __attribute__((vector_size(kLanes * sizeof(float))));
using I32 = int32_t __attribute__((vector_size(kLanes * sizeof(int32_t))));
using U32 = uint32_t __attribute__((vector_size(kLanes * sizeof(uint32_t))));
/// 16-bit lanes, for loading and storing RGB565 pixels only (arithmetic stays in 32-bit lanes).
using U16 = uint16_t __attribute__((vector_size(kLanes * sizeof(uint16_t))));

/// v in every lane, as one shuffle (a broadcast instruction on x86 and NEON). F32{} + v would first
/// add +0.0, which the compiler must keep (it turns −0.0 into +0.0), an extra instruction for every
/// value splatted at run time and a different result for −0.0.
inline F32 splat(float v) {
  const F32 first{v};
#if defined(__AVX2__)
  return __builtin_shufflevector(first, first, 0, 0, 0, 0, 0, 0, 0, 0);
#else
  return __builtin_shufflevector(first, first, 0, 0, 0, 0);
#endif
}
/// A compile-time constant in every lane: folded into one vector literal that instructions read
/// from memory, where splat() of a run-time value broadcasts it afresh (not for −0.0: see splat()).
constexpr F32 constant(float v) {
  return F32{} + v;
}

inline I32 splat(int32_t v) {
  return I32{} + v;
}
inline U32 splat(uint32_t v) {
  return U32{} + v;
}

inline F32 to_float(I32 v) {
  return __builtin_convertvector(v, F32);
}
/// Truncating conversion (as static_cast<int32_t>) for values inside int32 range.
inline I32 to_int_truncate(F32 v) {
  return __builtin_convertvector(v, I32);
}

/// a > b ? a : b in every lane, so the second operand when either is NaN: x86's maxps exactly
/// (GCC does not fold the select into it, and emits four instructions).
inline F32 max_else_second(F32 a, F32 b) {
#if defined(__AVX2__)
  return reinterpret_cast<F32>(_mm256_max_ps(reinterpret_cast<__m256>(a), reinterpret_cast<__m256>(b)));
#elif defined(__SSE2__)
  return reinterpret_cast<F32>(_mm_max_ps(reinterpret_cast<__m128>(a), reinterpret_cast<__m128>(b)));
#else
  return a > b ? a : b;
#endif
}
/// a < b ? a : b in every lane (the second operand when either is NaN): x86's minps exactly.
inline F32 min_else_second(F32 a, F32 b) {
#if defined(__AVX2__)
  return reinterpret_cast<F32>(_mm256_min_ps(reinterpret_cast<__m256>(a), reinterpret_cast<__m256>(b)));
#elif defined(__SSE2__)
  return reinterpret_cast<F32>(_mm_min_ps(reinterpret_cast<__m128>(a), reinterpret_cast<__m128>(b)));
#else
  return a < b ? a : b;
#endif
}

/// a · b + c · d for lanes whose four values all lie in [0, 2^15) (products of 8-bit channels and
/// weights). On x86 one pmaddwd: SSE2 has no 32-bit lane multiply (GCC emulates each with about six
/// instructions) and AVX2's is slower than pmaddwd. With a and c in the low and high 16 bits of one
/// lane, and b and d likewise, pmaddwd's a·b + c·d is exact. NEON multiplies 32-bit lanes directly.
inline I32 multiply_add_small(I32 a, I32 b, I32 c, I32 d) {
#if defined(__AVX2__)
  return reinterpret_cast<I32>(
      _mm256_madd_epi16(reinterpret_cast<__m256i>(a | (c << 16)), reinterpret_cast<__m256i>(b | (d << 16))));
#elif defined(__SSE2__)
  return reinterpret_cast<I32>(
      _mm_madd_epi16(reinterpret_cast<__m128i>(a | (c << 16)), reinterpret_cast<__m128i>(b | (d << 16))));
#else
  return a * b + c * d;
#endif
}

/// a · b for lanes with a in [0, 2^15) and b in [−2^15, 2^15): pmaddwd on x86 (a's zero high half
/// cancels the high product), a plain multiply elsewhere.
inline I32 multiply_small(I32 a, I32 b) {
#if defined(__AVX2__)
  return reinterpret_cast<I32>(_mm256_madd_epi16(reinterpret_cast<__m256i>(a), reinterpret_cast<__m256i>(b)));
#elif defined(__SSE2__)
  return reinterpret_cast<I32>(_mm_madd_epi16(reinterpret_cast<__m128i>(a), reinterpret_cast<__m128i>(b)));
#else
  return a * b;
#endif
}

/// A lane mask (all bits set where true) has any lane set. On x86 the lanes' sign bits in one
/// movmskps; elsewhere the OR of the mask's 64-bit words.
inline bool any(I32 mask) {
#if defined(__AVX2__)
  return _mm256_movemask_ps(reinterpret_cast<__m256>(mask)) != 0;
#elif defined(__SSE2__)
  return _mm_movemask_ps(reinterpret_cast<__m128>(mask)) != 0;
#else
  uint64_t words[sizeof(I32) / sizeof(uint64_t)];
  std::memcpy(words, &mask, sizeof(I32));
  uint64_t bits = 0;
  for (uint64_t w : words) bits |= w;
  return bits != 0;
#endif
}

template <typename V, typename T>
V load(const T* p) {
  V v;
  std::memcpy(&v, p, sizeof(V));
  return v;
}

template <typename V, typename T>
void store(T* p, V v) {
  std::memcpy(p, &v, sizeof(V));
}

/// Lane-wise `mask ? if_true : if_false`.
inline F32 select(I32 mask, F32 if_true, F32 if_false) {
  return mask ? if_true : if_false;
}

/// std::max's selection, (a < b) ? b : a, lane-wise (unlike max_else_second(), a for equal lanes
/// and for a NaN b).
inline F32 max_of(F32 a, F32 b) {
  return select(a < b, b, a);
}
/// std::min's selection, (b < a) ? b : a, lane-wise.
inline F32 min_of(F32 a, F32 b) {
  return select(b < a, b, a);
}

/// Correctly rounded square root per lane (GCC turns the lane loop into one sqrtps / fsqrt).
inline F32 sqrt_of(F32 v) {
  F32 r;
  for (int k = 0; k < kLanes; ++k) r[k] = std::sqrt(v[k]);
  return r;
}

/// Lanes [0, count) from p; the others are 0 (count ≤ kLanes).
inline F32 load(const float* p, size_t count = kLanes) {
  F32 v{};
  std::memcpy(&v, p, count * sizeof(float));
  return v;
}

/// Writes lanes [0, count) to p (count ≤ kLanes).
inline void store(float* p, F32 v, size_t count = kLanes) {
  std::memcpy(p, &v, count * sizeof(float));
}

}  // namespace gazelight::simd
