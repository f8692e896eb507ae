// A video source without a device for the live-texture tests: the test publishes frames into the
// same newest-frame triple buffer the V4L2 capture uses, and can "lose" the device (no frames).
#pragma once

#include <cstdint>
#include <string>

#include "gazelight/platform/video_frame.hpp"

namespace gazelight::engine::test {

class SyntheticVideoSource final : public platform::VideoFrameSource {
 public:
  const platform::VideoFrame* take_newest() override { return exchange_.take_newest(); }
  const std::string& name() const override { return name_; }

  /// Publishes a width × height frame of `format` whose byte i of row y is pattern(x byte, y, seed).
  /// Reuses the slot's memory once it has the size (no allocation in steady state).
  void publish(platform::VideoPixelFormat format, int width, int height, uint32_t seed) {
    platform::VideoFrame& slot = exchange_.write_slot();
    const int stride = width * platform::video_bytes_per_pixel(format);
    const size_t size = static_cast<size_t>(stride) * static_cast<size_t>(height);
    if (slot.bytes.size() != size) slot.bytes.resize(size);
    for (int y = 0; y < height; ++y) {
      for (int i = 0; i < stride; ++i) {
        // A hash-like pattern that reaches every byte value, including Y outside 16..235.
        const uint32_t v =
            (static_cast<uint32_t>(i) * 2654435761U) ^ (static_cast<uint32_t>(y) * 40503U) ^ (seed * 97U);
        slot.bytes[static_cast<size_t>(y) * static_cast<size_t>(stride) + static_cast<size_t>(i)] =
            static_cast<uint8_t>(v >> 13);
      }
    }
    slot.width = width;
    slot.height = height;
    slot.stride = stride;
    slot.format = format;
    slot.sequence = seed;
    slot.timestamp_ns = 1000U + seed;
    slot.index = ++published_;
    exchange_.publish();
  }

 private:
  std::string name_ = "/dev/synthetic-video";
  platform::NewestFrameExchange exchange_;
  uint64_t published_ = 0;
};

}  // namespace gazelight::engine::test
