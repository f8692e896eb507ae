// Private to platform/: the V4L2 plumbing shared by capture and output — an owned file
// descriptor, EINTR-safe ioctls, format negotiation, frame rate, and mmap stream buffers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::platform::v4l2 {

/// ioctl() retried on EINTR; returns 0 or -1 with errno set.
int xioctl(int fd, unsigned long request, void* arg);
/// "EIO (Input/output error)".
std::string errno_text(int error);

/// An open device node, closed on destruction.
class DeviceFd {
 public:
  DeviceFd() = default;
  explicit DeviceFd(int fd) : fd_(fd) {}
  DeviceFd(DeviceFd&& other) noexcept : fd_(other.release()) {}
  DeviceFd& operator=(DeviceFd&& other) noexcept;
  DeviceFd(const DeviceFd&) = delete;
  DeviceFd& operator=(const DeviceFd&) = delete;
  ~DeviceFd();

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  void reset();

 private:
  int fd_ = -1;
};

/// Opens a V4L2 node non-blocking and checks that it is one with the capability `needed`
/// (V4L2_CAP_VIDEO_CAPTURE or _OUTPUT) and streaming I/O.
Result<DeviceFd> open_device(const std::string& path, uint32_t needed);

/// The format a queue was set to.
struct NegotiatedFormat {
  uint32_t fourcc = 0;
  int width = 0;
  int height = 0;
  int bytes_per_line = 0;
  uint32_t size_image = 0;
  /// V4L2_FIELD_NONE, or one of the INTERLACED fields (both fields interleaved in one buffer, the
  /// memory layout of a progressive frame: analogue TV inputs and outputs only offer these).
  uint32_t field = 0;
};

/// S_FMT on queue `type` (capture or output) with the first of `preferences` the device lists in
/// ENUM_FMT and accepts unchanged, at the requested size (the driver may pick the nearest size).
/// The error names the device and lists what it offers.
Result<NegotiatedFormat> negotiate_format(int fd, const std::string& path, uint32_t type, int width,
                                          int height, std::span<const uint32_t> preferences);

/// S_PARM with 1 / `rate_hz` as the time per frame; returns the rate the driver chose (0 when the
/// driver has no frame-rate control, which is not an error).
double set_frame_rate(int fd, uint32_t type, double rate_hz);

/// Memory-mapped stream buffers (REQBUFS + QUERYBUF + mmap), unmapped and freed on destruction.
class MmapBuffers {
 public:
  MmapBuffers() = default;
  MmapBuffers(MmapBuffers&& other) noexcept;
  MmapBuffers& operator=(MmapBuffers&& other) noexcept;
  MmapBuffers(const MmapBuffers&) = delete;
  MmapBuffers& operator=(const MmapBuffers&) = delete;
  ~MmapBuffers();

  /// Asks for `count` buffers (the driver may give more or fewer, at least 2 are required).
  static Result<MmapBuffers> create(int fd, const std::string& path, uint32_t type, int count);

  size_t size() const { return buffers_.size(); }
  std::span<uint8_t> buffer(size_t index) const {
    return {static_cast<uint8_t*>(buffers_[index].data), buffers_[index].length};
  }
  /// Unmaps and releases the buffers (REQBUFS 0); the queue must be stopped first.
  void release();

 private:
  struct Mapping {
    void* data = nullptr;
    size_t length = 0;
  };
  int fd_ = -1;
  uint32_t type_ = 0;
  std::vector<Mapping> buffers_;
};

}  // namespace gazelight::platform::v4l2
