// Denormal floats are flushed to zero while the rasterizer computes (private to raster/).
//
// Part of the rasterizer's specification, so that every CPU and every path computes the same bits:
// ARMv7's NEON always flushes denormal inputs and results to zero, and GCC vectorises float code for
// it only when told that this is acceptable. With the CPU's flush-to-zero mode on (x86: MXCSR FTZ
// and DAZ; ARM: FPSCR/FPCR FZ), the scalar reference and the vector paths treat denormals alike on
// x86-64, aarch64 and armhf. Frames without denormal intermediates (every shipped scene and golden
// image) are unchanged by it.
#pragma once

#include <cstdint>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gazelight::raster::detail {

/// Sets flush-to-zero for the calling thread for its lifetime and restores the previous mode after.
/// Costs a read and two writes of the FP control register: per draw call or per tile fill.
class FlushDenormals {
 public:
  FlushDenormals() : saved_(read()) { write(saved_ | kFlushBits); }
  ~FlushDenormals() { write(saved_); }
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
#if defined(__SSE2__)
  static constexpr uint32_t kFlushBits = 0x8040;  // MXCSR bit 15 FTZ, bit 6 DAZ
  static uint32_t read() {
    return _mm_getcsr();
  }
  static void write(uint32_t mode) {
    _mm_setcsr(mode);
  }
#elif defined(__aarch64__)
  static constexpr uint32_t kFlushBits = 1u << 24;  // FPCR.FZ
  static uint32_t read() {
    return __builtin_aarch64_get_fpcr();
  }
  static void write(uint32_t mode) {
    __builtin_aarch64_set_fpcr(mode);
  }
#elif defined(__arm__) && defined(__ARM_FP)
  static constexpr uint32_t kFlushBits = 1u << 24;  // FPSCR.FZ
  static uint32_t read() {
    return __builtin_arm_get_fpscr();
  }
  static void write(uint32_t mode) {
    __builtin_arm_set_fpscr(mode);
  }
#else
#error "gazelight's rasterizer needs a flush-to-zero mode for this CPU (raster/src/flush_denormals.hpp)"
#endif
  uint32_t saved_;
};

}  // namespace gazelight::raster::detail
