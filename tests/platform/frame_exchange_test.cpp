// The newest-frame triple buffer: the consumer gets the newest frame only, never a frame being
// written, and never waits.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "gazelight/platform/video_frame.hpp"

namespace gazelight::platform {
namespace {

void write_frame(NewestFrameExchange& exchange, uint64_t index) {
  VideoFrame& slot = exchange.write_slot();
  slot.bytes.assign(4096, static_cast<uint8_t>(index));
  slot.width = 64;
  slot.height = 32;
  slot.stride = 128;
  slot.index = index;
  exchange.publish();
}

TEST(NewestFrameExchange, NothingBeforeTheFirstFrame) {
  NewestFrameExchange exchange;
  EXPECT_EQ(exchange.take_newest(), nullptr);
  EXPECT_TRUE(exchange.held().empty());
}

TEST(NewestFrameExchange, TakesOnlyTheNewestAndEachFrameOnce) {
  NewestFrameExchange exchange;
  write_frame(exchange, 1);
  write_frame(exchange, 2);
  write_frame(exchange, 3);
  const VideoFrame* frame = exchange.take_newest();
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->index, 3u);
  EXPECT_EQ(exchange.take_newest(), nullptr) << "a frame is handed out once";
  EXPECT_EQ(exchange.held().index, 3u) << "the held frame stays";
  write_frame(exchange, 4);
  EXPECT_EQ(exchange.held().index, 3u) << "publishing must not touch the consumer's slot";
  frame = exchange.take_newest();
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->index, 4u);
}

TEST(NewestFrameExchange, ConcurrentFramesAreNeverTornAndIndicesIncrease) {
  NewestFrameExchange exchange;
  constexpr uint64_t kFrames = 20000;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (uint64_t i = 1; i <= kFrames; ++i) write_frame(exchange, i);
    done = true;
  });
  uint64_t last = 0;
  uint64_t taken = 0;
  int torn = 0;
  int backwards = 0;
  while (!done.load() || exchange.held().index != kFrames) {
    const VideoFrame* frame = exchange.take_newest();
    if (frame == nullptr) continue;
    ++taken;
    if (frame->index <= last) ++backwards;
    last = frame->index;
    for (uint8_t b : frame->bytes) torn += b != static_cast<uint8_t>(frame->index) ? 1 : 0;
  }
  producer.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_GE(taken, 1u);
  EXPECT_EQ(last, kFrames) << "the last frame published is the last one taken";
}

}  // namespace
}  // namespace gazelight::platform
