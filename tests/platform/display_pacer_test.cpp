#include <gtest/gtest.h>

#include "gazelight/platform/display_pacer.hpp"

namespace gazelight::platform {
namespace {

constexpr uint64_t kPeriod = 8'333'333;  // 120 Hz

TEST(RefreshPacer, FirstTickIsTheStart) {
  const PacerTick t = next_pacer_tick(1000, kPeriod, 0, true, 1000);
  EXPECT_EQ(t.index, 0u);
  EXPECT_EQ(t.deadline_ns, 1000u);
}

TEST(RefreshPacer, OnTimeCallerGetsTheNextTick) {
  const PacerTick t = next_pacer_tick(0, kPeriod, 4, false, 4 * kPeriod + 10);
  EXPECT_EQ(t.index, 5u);
  EXPECT_EQ(t.deadline_ns, 5 * kPeriod);
}

TEST(RefreshPacer, LateCallerSkipsMissedTicks) {
  // Called 2.5 periods after tick 4: ticks 5 and 6 went by, the frame goes out at 7.
  const PacerTick t = next_pacer_tick(0, kPeriod, 4, false, 6 * kPeriod + kPeriod / 2);
  EXPECT_EQ(t.index, 7u);
  EXPECT_EQ(t.deadline_ns, 7 * kPeriod);
}

TEST(RefreshPacer, ParityHoldsALateFrameOneMoreTick) {
  // Late as above (tick 7 is next) but the frame must go out on an even refresh: tick 8.
  const PacerTick even = next_pacer_tick(0, kPeriod, 4, false, 6 * kPeriod + kPeriod / 2, 0);
  EXPECT_EQ(even.index, 8u);
  EXPECT_EQ(even.deadline_ns, 8 * kPeriod);
  const PacerTick odd = next_pacer_tick(0, kPeriod, 4, false, 6 * kPeriod + kPeriod / 2, 1);
  EXPECT_EQ(odd.index, 7u);
  // On time with the right parity: unchanged.
  EXPECT_EQ(next_pacer_tick(0, kPeriod, 4, false, 4 * kPeriod, 1).index, 5u);
}

TEST(RefreshPacer, WaitAdvancesByOneWhenOnTime) {
  RefreshPacer pacer(1000.0);  // 1 ms ticks keep the test short
  const PacerTick a = pacer.wait();
  const PacerTick b = pacer.wait();
  EXPECT_GE(b.index, a.index + 1);
  EXPECT_GE(monotonic_ns(), b.deadline_ns);
  EXPECT_EQ(b.deadline_ns - a.deadline_ns, (b.index - a.index) * pacer.period_ns());
}

}  // namespace
}  // namespace gazelight::platform
