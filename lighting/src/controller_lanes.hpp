// Fixed-width float lanes for the view-dependent controller loops (private to lighting/), on GCC/Clang
// vector extensions, the same idea as raster/src/simd/lanes.hpp: 8 lanes where AVX2 is available at
// compile time, 4 otherwise (SSE2 on x86-64, NEON on ARM). Lane k of every operation is exactly the
// scalar IEEE operation on element k, so a loop over lanes gives the per-light results bit for bit.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace gazelight::lighting::lanes {

#if defined(__AVX2__)
inline constexpr size_t kLanes = 8;
#else
inline constexpr size_t kLanes = 4;
#endif

using F32 = float __attribute__((vector_size(kLanes * sizeof(float))));
/// Comparison results: all bits set in a lane where true.
using Mask = int32_t __attribute__((vector_size(kLanes * sizeof(int32_t))));

/// v in every lane, as one shuffle. (F32{} + v would add +0.0, turning a −0.0 into +0.0, which the
/// scalar code keeps.)
inline F32 splat(float v) {
  const F32 first{v};
#if defined(__AVX2__)
  return __builtin_shufflevector(first, first, 0, 0, 0, 0, 0, 0, 0, 0);
#else
  return __builtin_shufflevector(first, first, 0, 0, 0, 0);
#endif
}

/// Whether any lane of a mask is set: the OR of its 64-bit words (no per-lane branches).
inline bool any(Mask mask) {
  uint64_t words[sizeof(Mask) / sizeof(uint64_t)];
  std::memcpy(words, &mask, sizeof(Mask));
  uint64_t bits = 0;
  for (uint64_t word : words) bits |= word;
  return bits != 0;
}

/// Lane-wise `mask ? if_true : if_false`.
inline F32 select(Mask mask, F32 if_true, F32 if_false) {
  return mask ? if_true : if_false;
}

/// std::max's selection, (a < b) ? b : a, lane-wise.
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
  for (size_t k = 0; k < kLanes; ++k) r[k] = std::sqrt(v[k]);
  return r;
}

/// Lanes [0, count) from p; the others are 0 (count ≤ kLanes).
inline F32 load(const float* p, size_t count = kLanes) {
  F32 v{};
  std::memcpy(&v, p, count * sizeof(float));
  return v;
}

/// Writes lanes [0, count) to p.
inline void store(float* p, F32 v, size_t count = kLanes) {
  std::memcpy(p, &v, count * sizeof(float));
}

}  // namespace gazelight::lighting::lanes
