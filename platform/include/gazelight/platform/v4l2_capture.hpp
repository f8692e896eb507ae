// V4L2 video capture with mmap streaming and a capture thread that keeps only the newest frame.
//
// open() negotiates the format (YUYV first, then RGB24, BGR24, MJPEG, XBGR32 unless the request
// names its own order), sets the frame rate with S_PARM, maps the stream buffers and starts a
// thread that dequeues frames, writes each once into the newest-frame triple buffer (MJPEG is
// decoded there) and requeues the buffer at once. The frame loop calls take_newest(), which
// never blocks.
//
// Faults: a lost device (EIO, ENODEV, unplug, a stream that stops delivering frames) or a failed
// restart is reported once through `report` with the device name; the thread then reopens the
// device on a doubling back-off and says when it is back. Corrupt frames (the driver's error
// flag, MJPEG that does not decode) are dropped and counted, the first one reported. The held
// frame stays the last good one throughout.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/video_frame.hpp"

namespace gazelight::platform {

struct CaptureRequest {
  std::string device = "/dev/video0";
  /// Wanted size; the driver may choose the nearest it supports.
  int width = 640;
  int height = 480;
  /// Wanted frame rate (S_PARM); 0 leaves the driver's.
  double frame_rate_hz = 30.0;
  /// VIDIOC_S_INPUT before configuring, when >= 0.
  int input = -1;
  /// V4L2 fourccs in order of preference; empty: YUYV, RGB3, BGR3, MJPG, XR24.
  std::vector<uint32_t> formats;
  /// Stream buffers asked for.
  int buffers = 4;
  /// Reopen back-off after a fault: starts here, doubles up to retry_max_ms.
  int retry_min_ms = 100;
  int retry_max_ms = 2000;
  /// A stream that delivers no frame for this long counts as lost.
  int stall_timeout_ms = 2000;
  /// Where faults and recoveries are reported (from the capture thread); stderr when empty.
  std::function<void(const std::string&)> report;
};

/// What the capture is doing, for logs and tests (not for the frame loop's hot path).
struct CaptureStats {
  /// Frames published to the frame loop.
  uint64_t frames = 0;
  /// Frames dropped as corrupt (driver error flag, MJPEG that does not decode).
  uint64_t corrupt_frames = 0;
  /// Times the device was lost and reopened successfully.
  uint64_t recoveries = 0;
  /// Faults seen (device lost, stall, failed reopen).
  uint64_t faults = 0;
  bool streaming = false;
  uint32_t fourcc = 0;
  int width = 0;
  int height = 0;
  /// The rate the driver accepted in S_PARM (0: no frame-rate control).
  double frame_rate_hz = 0.0;
  /// The last fault or corrupt frame, empty when there was none.
  std::string last_error;
};

class V4l2Capture final : public VideoFrameSource {
 public:
  /// Opens and starts the device. The first configuration is synchronous: a missing device, a
  /// node that cannot capture or a format the device will not give is an error here (naming the
  /// device and what it offers); faults after this are handled by the capture thread.
  static Result<std::unique_ptr<V4l2Capture>> open(const CaptureRequest& request);

  ~V4l2Capture() override;
  V4l2Capture(const V4l2Capture&) = delete;
  V4l2Capture& operator=(const V4l2Capture&) = delete;

  /// The newest frame published since the last call, or nullptr when none arrived (the held
  /// frame is still valid). Never blocks; the frame is not copied.
  const VideoFrame* take_newest() override { return exchange_.take_newest(); }
  /// The frame the frame loop holds: the last good frame, empty before the first.
  const VideoFrame& held() const { return exchange_.held(); }

  /// Stops the capture thread and the stream (STREAMOFF, buffers released, device closed). The
  /// held frame stays valid. Called by the destructor; safe to call twice.
  void stop();

  CaptureStats stats() const;
  const std::string& device() const { return request_.device; }
  const std::string& name() const override { return request_.device; }

 private:
  struct Stream;
  explicit V4l2Capture(CaptureRequest request);

  Status start_stream();
  void stop_stream();
  void run();
  /// One poll + dequeue; false when the device was lost (the stream is then stopped).
  bool capture_one(uint64_t& last_frame_ns);
  void fault(const std::string& message);
  void report(const std::string& message);

  CaptureRequest request_;
  NewestFrameExchange exchange_;
  std::unique_ptr<Stream> stream_;
  int wake_fd_ = -1;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  std::atomic<uint64_t> frames_{0};
  std::atomic<uint64_t> corrupt_{0};
  std::atomic<uint64_t> recoveries_{0};
  std::atomic<uint64_t> faults_{0};
  mutable std::mutex stats_mutex_;
  CaptureStats configured_;
  bool lost_ = false;
  bool corrupt_reported_ = false;
};

}  // namespace gazelight::platform
