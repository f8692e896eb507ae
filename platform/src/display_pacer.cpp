#include <cerrno>
#include <ctime>

#include "gazelight/platform/display_pacer.hpp"

namespace gazelight::platform {

uint64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<uint64_t>(now.tv_sec) * 1000000000ull + static_cast<uint64_t>(now.tv_nsec);
}

PacerTick next_pacer_tick(uint64_t start_ns, uint64_t period_ns, uint64_t last_index, bool first,
                          uint64_t now_ns, int parity) {
  uint64_t index = first ? 0 : last_index + 1;
  const uint64_t deadline = start_ns + index * period_ns;
  if (now_ns > deadline) {
    // Late: the refreshes between went by showing the previous frame; take the next one ahead.
    index = (now_ns - start_ns) / period_ns + 1;
  }
  if (parity >= 0 && index % 2 != static_cast<uint64_t>(parity)) ++index;
  return {index, start_ns + index * period_ns};
}

RefreshPacer::RefreshPacer(double refresh_hz)
    : period_ns_(refresh_hz > 0.0 ? static_cast<uint64_t>(1e9 / refresh_hz) : 16666667ull) {}

PacerTick RefreshPacer::wait(int parity) {
  const uint64_t now = monotonic_ns();
  if (!started_) start_ns_ = now;
  const PacerTick tick = next_pacer_tick(start_ns_, period_ns_, last_index_, !started_, now, parity);
  started_ = true;
  last_index_ = tick.index;
  timespec deadline{static_cast<time_t>(tick.deadline_ns / 1000000000ull),
                    static_cast<long>(tick.deadline_ns % 1000000000ull)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  return tick;
}

}  // namespace gazelight::platform
