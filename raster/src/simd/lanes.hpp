// The vector layer (private to raster/): fixed-width lanes on GCC/Clang vector extensions.
// kLanes is 8 where AVX2 is available at compile time, 4 otherwise (SSE2 on x86-64, NEON on ARM).
// Every kernel is written once against these types; the compiler emits the ISA's instructions.
#pragma once

#include <cstdint>
#include <cstring>

namespace gazelight::raster::simd {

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

inline F32 splat(float v) {
  return F32{} + v;
}
inline I32 splat(int32_t v) {
  return I32{} + v;
}
inline U32 splat(uint32_t v) {
  return U32{} + v;
}

/// {0, 1, 2, ..., kLanes − 1}.
inline I32 lane_index() {
  I32 index;
  for (int i = 0; i < kLanes; ++i) index[i] = i;
  return index;
}

inline F32 to_float(I32 v) {
  return __builtin_convertvector(v, F32);
}
/// Truncating conversion (as static_cast<int32_t>) for values inside int32 range.
inline I32 to_int_truncate(F32 v) {
  return __builtin_convertvector(v, I32);
}

/// A lane mask (all bits set where true) has any lane set.
inline bool any(I32 mask) {
  uint64_t words[sizeof(I32) / sizeof(uint64_t)];
  std::memcpy(words, &mask, sizeof(I32));
  uint64_t bits = 0;
  for (uint64_t w : words) bits |= w;
  return bits != 0;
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

}  // namespace gazelight::raster::simd
