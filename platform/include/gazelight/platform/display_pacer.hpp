// A CLOCK_MONOTONIC refresh pacer: stands in for vsync on devices that cannot report it.
#pragma once

#include <cstdint>

namespace gazelight::platform {

/// The tick a present() called at `now_ns` goes out at: the first tick strictly after the
/// previous one (`last_index`) that is not already in the past, and — when `parity` is 0 or 1 —
/// whose index has that parity (a late frame-sequential frame waits one more tick rather than
/// going out on the other eye's refresh). Ticks are start + index × period.
struct PacerTick {
  uint64_t index = 0;
  uint64_t deadline_ns = 0;
};
PacerTick next_pacer_tick(uint64_t start_ns, uint64_t period_ns, uint64_t last_index, bool first,
                          uint64_t now_ns, int parity = -1);

/// Sleeps until the next tick of a fixed-rate clock started by the first wait().
class RefreshPacer {
 public:
  explicit RefreshPacer(double refresh_hz);

  /// Sleeps (clock_nanosleep, absolute) until the next tick and returns it. A caller that is late
  /// skips the ticks it missed, as a real display would show the old frame for them.
  /// With `parity` 0 or 1 the tick's index has that parity (see next_pacer_tick()).
  PacerTick wait(int parity = -1);
  uint64_t period_ns() const { return period_ns_; }

 private:
  uint64_t period_ns_;
  uint64_t start_ns_ = 0;
  uint64_t last_index_ = 0;
  bool started_ = false;
};

/// CLOCK_MONOTONIC now, in nanoseconds.
uint64_t monotonic_ns();

}  // namespace gazelight::platform
