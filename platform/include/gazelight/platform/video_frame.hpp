// Video frames from a capture device and the hand-off of the newest one to the frame loop.
//
// The capture thread writes each frame once into a slot of a triple buffer and publishes it with
// one atomic exchange; the frame loop takes the newest slot with another exchange. Neither side
// ever waits for the other, and a frame is never copied between them.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace gazelight::platform {

/// Pixel layouts a captured frame is kept in (after MJPEG decoding).
enum class VideoPixelFormat : uint8_t {
  /// 4:2:2 packed Y0 U Y1 V (V4L2_PIX_FMT_YUYV), BT.601 limited range.
  kYuyv,
  /// Three bytes R, G, B (V4L2_PIX_FMT_RGB24, and what MJPEG frames decode to).
  kRgb24,
  /// Three bytes B, G, R (V4L2_PIX_FMT_BGR24).
  kBgr24,
  /// Four bytes B, G, R, X (V4L2_PIX_FMT_XBGR32 / ABGR32).
  kBgrx32,
};

/// Bytes per pixel of a frame format (YUYV: 2, averaged over a pixel pair).
int video_bytes_per_pixel(VideoPixelFormat format);

/// One captured frame: rows of `stride` bytes, tightly sized to width × bytes per pixel or more.
struct VideoFrame {
  std::vector<uint8_t> bytes;
  int width = 0;
  int height = 0;
  int stride = 0;
  VideoPixelFormat format = VideoPixelFormat::kYuyv;
  /// The driver's frame sequence number (gaps are frames the capture thread dropped).
  uint32_t sequence = 0;
  /// CLOCK_MONOTONIC time the driver stamped the frame with, nanoseconds.
  uint64_t timestamp_ns = 0;
  /// Counts the frames published by this capture, from 1 (0: the slot holds no frame yet).
  uint64_t index = 0;

  bool empty() const { return index == 0; }
  std::span<const uint8_t> row(int y) const {
    return {bytes.data() + static_cast<size_t>(y) * static_cast<size_t>(stride),
            static_cast<size_t>(width) * static_cast<size_t>(video_bytes_per_pixel(format))};
  }
};

/// Where the frame loop takes video frames from: a capture device (V4l2Capture) or, in tests, a
/// synthetic source. Faults are the source's business; a source that lost its device simply has
/// no new frame.
class VideoFrameSource {
 public:
  virtual ~VideoFrameSource() = default;
  /// The newest frame since the last call, or nullptr when none arrived. Never blocks; the frame
  /// stays valid and unchanged until the next call.
  virtual const VideoFrame* take_newest() = 0;
  /// Names the source in messages (the device path).
  virtual const std::string& name() const = 0;
};

/// Single-producer, single-consumer triple buffer that keeps only the newest frame.
class NewestFrameExchange {
 public:
  NewestFrameExchange() = default;
  NewestFrameExchange(const NewestFrameExchange&) = delete;
  NewestFrameExchange& operator=(const NewestFrameExchange&) = delete;

  /// Producer: the slot to fill next (owned by the producer until publish()).
  VideoFrame& write_slot() { return slots_[write_]; }
  /// Producer: makes the written slot the newest frame; an older frame not yet taken is dropped.
  void publish();

  /// Consumer: the newest frame published since the last call, or nullptr when there is none. The
  /// frame stays valid (and unchanged) until the next call. Never blocks, never copies.
  const VideoFrame* take_newest();
  /// Consumer: the frame the last successful take_newest() returned (empty before the first).
  const VideoFrame& held() const { return slots_[read_]; }

 private:
  static constexpr uint8_t kIndexMask = 0x3;
  /// Set in middle_ when the middle slot holds a frame the consumer has not taken.
  static constexpr uint8_t kFresh = 0x4;

  std::array<VideoFrame, 3> slots_;
  uint8_t write_ = 0;
  uint8_t read_ = 1;
  std::atomic<uint8_t> middle_{2};
};

}  // namespace gazelight::platform
