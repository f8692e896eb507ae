// V4L2 capture: mmap streaming on a thread that publishes the newest frame (see v4l2_capture.hpp).
#include "gazelight/platform/v4l2_capture.hpp"

#include <linux/videodev2.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/v4l2_device.hpp"
#include "gazelight/platform/video_convert.hpp"
#include "v4l2_stream.hpp"

namespace gazelight::platform {

namespace {

constexpr uint32_t kCaptureType = V4L2_BUF_TYPE_VIDEO_CAPTURE;
/// The poll period: how quickly a stall is noticed and stop() is seen (it also wakes the poll).
constexpr int kPollMs = 100;

bool is_mjpeg(uint32_t fourcc) {
  return fourcc == V4L2_PIX_FMT_MJPEG || fourcc == V4L2_PIX_FMT_JPEG;
}

/// The layout a negotiated fourcc is kept in (MJPEG: decoded to RGB24).
VideoPixelFormat kept_format(uint32_t fourcc) {
  switch (fourcc) {
    case V4L2_PIX_FMT_RGB24:
      return VideoPixelFormat::kRgb24;
    case V4L2_PIX_FMT_BGR24:
      return VideoPixelFormat::kBgr24;
    case V4L2_PIX_FMT_XBGR32:
    case V4L2_PIX_FMT_ABGR32:
      return VideoPixelFormat::kBgrx32;
    case V4L2_PIX_FMT_YUYV:
      return VideoPixelFormat::kYuyv;
    default:
      return VideoPixelFormat::kRgb24;  // MJPEG
  }
}

bool supported(uint32_t fourcc) {
  return fourcc == V4L2_PIX_FMT_YUYV || fourcc == V4L2_PIX_FMT_RGB24 || fourcc == V4L2_PIX_FMT_BGR24 ||
         fourcc == V4L2_PIX_FMT_XBGR32 || fourcc == V4L2_PIX_FMT_ABGR32 || is_mjpeg(fourcc);
}

uint64_t timestamp_ns(const timeval& t) {
  return static_cast<uint64_t>(t.tv_sec) * 1000000000ULL + static_cast<uint64_t>(t.tv_usec) * 1000ULL;
}

}  // namespace

struct V4l2Capture::Stream {
  v4l2::DeviceFd fd;
  v4l2::MmapBuffers buffers;
  v4l2::NegotiatedFormat format;
  bool streaming = false;
};

V4l2Capture::V4l2Capture(CaptureRequest request)
    : request_(std::move(request)), stream_(std::make_unique<Stream>()) {
  if (request_.formats.empty()) {
    request_.formats = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_RGB24, V4L2_PIX_FMT_BGR24, V4L2_PIX_FMT_MJPEG,
                        V4L2_PIX_FMT_XBGR32};
  }
  request_.retry_min_ms = std::max(request_.retry_min_ms, 1);
  request_.retry_max_ms = std::max(request_.retry_max_ms, request_.retry_min_ms);
}

Result<std::unique_ptr<V4l2Capture>> V4l2Capture::open(const CaptureRequest& request) {
  if (request.width <= 0 || request.height <= 0 || request.width > 8192 || request.height > 8192) {
    return Error{request.device + ": capture size " + std::to_string(request.width) + "x" +
                 std::to_string(request.height) + " is outside 1..8192"};
  }
  for (uint32_t fourcc : request.formats) {
    if (!supported(fourcc)) {
      return Error{request.device + ": gazelight cannot convert capture format " + fourcc_name(fourcc) +
                   " (YUYV, RGB3, BGR3, MJPG, JPEG, XR24, AR24)"};
    }
  }
  std::unique_ptr<V4l2Capture> capture(new V4l2Capture(request));
  if (Status started = capture->start_stream(); !started) return started.error();
  capture->wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (capture->wake_fd_ < 0) return Error{request.device + ": eventfd: " + v4l2::errno_text(errno)};
  capture->thread_ = std::thread([raw = capture.get()] { raw->run(); });
  return capture;
}

V4l2Capture::~V4l2Capture() {
  stop();
}

void V4l2Capture::stop() {
  if (!stopping_.exchange(true) && wake_fd_ >= 0) {
    const uint64_t one = 1;
    (void)!write(wake_fd_, &one, sizeof one);
  }
  if (thread_.joinable()) thread_.join();
  stop_stream();
  if (wake_fd_ >= 0) close(wake_fd_);
  wake_fd_ = -1;
}

CaptureStats V4l2Capture::stats() const {
  std::lock_guard lock(stats_mutex_);
  CaptureStats stats = configured_;
  stats.frames = frames_.load();
  stats.corrupt_frames = corrupt_.load();
  stats.recoveries = recoveries_.load();
  stats.faults = faults_.load();
  return stats;
}

Status V4l2Capture::start_stream() {
  Stream& s = *stream_;
  Result<v4l2::DeviceFd> fd = v4l2::open_device(request_.device, V4L2_CAP_VIDEO_CAPTURE);
  if (!fd) return fd.error();
  s.fd = std::move(*fd);
  if (request_.input >= 0) {
    int input = request_.input;
    if (v4l2::xioctl(s.fd.get(), VIDIOC_S_INPUT, &input) < 0) {
      const std::string why = v4l2::errno_text(errno);
      s.fd.reset();
      return Error{request_.device + ": cannot select input " + std::to_string(request_.input) + ": " + why};
    }
  }
  Result<v4l2::NegotiatedFormat> format = v4l2::negotiate_format(
      s.fd.get(), request_.device, kCaptureType, request_.width, request_.height, request_.formats);
  if (!format) {
    s.fd.reset();
    return format.error();
  }
  s.format = *format;
  const double rate = v4l2::set_frame_rate(s.fd.get(), kCaptureType, request_.frame_rate_hz);
  Result<v4l2::MmapBuffers> buffers =
      v4l2::MmapBuffers::create(s.fd.get(), request_.device, kCaptureType, std::max(request_.buffers, 2));
  if (!buffers) {
    s.fd.reset();
    return buffers.error();
  }
  s.buffers = std::move(*buffers);
  for (size_t index = 0; index < s.buffers.size(); ++index) {
    v4l2_buffer buffer{};
    buffer.type = kCaptureType;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = static_cast<uint32_t>(index);
    if (v4l2::xioctl(s.fd.get(), VIDIOC_QBUF, &buffer) < 0) {
      const std::string why = v4l2::errno_text(errno);
      stop_stream();
      return Error{request_.device + ": VIDIOC_QBUF: " + why};
    }
  }
  int type = kCaptureType;
  if (v4l2::xioctl(s.fd.get(), VIDIOC_STREAMON, &type) < 0) {
    const std::string why = v4l2::errno_text(errno);
    stop_stream();
    return Error{request_.device + ": VIDIOC_STREAMON: " + why};
  }
  s.streaming = true;
  std::lock_guard lock(stats_mutex_);
  configured_.streaming = true;
  configured_.fourcc = s.format.fourcc;
  configured_.width = s.format.width;
  configured_.height = s.format.height;
  configured_.frame_rate_hz = rate;
  return {};
}

void V4l2Capture::stop_stream() {
  Stream& s = *stream_;
  if (s.fd.valid()) {
    int type = kCaptureType;
    v4l2::xioctl(s.fd.get(), VIDIOC_STREAMOFF, &type);  // fails on a lost device: it is closed anyway
  }
  s.buffers.release();
  s.fd.reset();
  s.streaming = false;
  std::lock_guard lock(stats_mutex_);
  configured_.streaming = false;
}

void V4l2Capture::report(const std::string& message) {
  if (request_.report) {
    request_.report(message);
  } else {
    std::fprintf(stderr, "gazelight: %s\n", message.c_str());
  }
}

void V4l2Capture::fault(const std::string& message) {
  faults_.fetch_add(1);
  {
    std::lock_guard lock(stats_mutex_);
    configured_.last_error = message;
  }
  if (!lost_) {
    report(message + "; keeping the last good frame and retrying");
    lost_ = true;
  }
}

void V4l2Capture::run() {
  int backoff_ms = request_.retry_min_ms;
  uint64_t last_frame_ns = monotonic_ns();
  while (!stopping_.load()) {
    if (stream_->streaming) {
      if (!capture_one(last_frame_ns)) backoff_ms = request_.retry_min_ms;
      continue;
    }
    pollfd wake{wake_fd_, POLLIN, 0};
    if (poll(&wake, 1, backoff_ms) > 0 || stopping_.load()) break;
    if (Status restarted = start_stream(); !restarted) {
      fault(restarted.error().message);
      backoff_ms = std::min(backoff_ms * 2, request_.retry_max_ms);
      continue;
    }
    recoveries_.fetch_add(1);
    lost_ = false;
    last_frame_ns = monotonic_ns();
    report(request_.device + ": capture is streaming again (" + fourcc_name(stream_->format.fourcc) + " " +
           std::to_string(stream_->format.width) + "x" + std::to_string(stream_->format.height) + ")");
  }
}

bool V4l2Capture::capture_one(uint64_t& last_frame_ns) {
  Stream& s = *stream_;
  pollfd fds[2] = {{s.fd.get(), POLLIN, 0}, {wake_fd_, POLLIN, 0}};
  const int ready = poll(fds, 2, kPollMs);
  if (stopping_.load() || (ready > 0 && fds[1].revents != 0)) return true;
  if (ready < 0 && errno != EINTR) {
    fault(request_.device + ": poll: " + v4l2::errno_text(errno));
    stop_stream();
    return false;
  }
  const uint64_t now = monotonic_ns();
  if (ready <= 0) {
    if (now - last_frame_ns > static_cast<uint64_t>(request_.stall_timeout_ms) * 1000000ULL) {
      fault(request_.device + ": no frame for " + std::to_string(request_.stall_timeout_ms) + " ms");
      stop_stream();
      return false;
    }
    return true;
  }
  v4l2_buffer buffer{};
  buffer.type = kCaptureType;
  buffer.memory = V4L2_MEMORY_MMAP;
  if (v4l2::xioctl(s.fd.get(), VIDIOC_DQBUF, &buffer) < 0) {
    if (errno == EAGAIN) return true;
    fault(request_.device + ": device lost (VIDIOC_DQBUF: " + v4l2::errno_text(errno) + ")");
    stop_stream();
    return false;
  }
  last_frame_ns = now;
  const std::span<uint8_t> data = s.buffers.buffer(buffer.index);
  const size_t used = std::min<size_t>(buffer.bytesused, data.size());
  const v4l2::NegotiatedFormat& f = s.format;
  VideoFrame& slot = exchange_.write_slot();
  std::string corrupt;
  if ((buffer.flags & V4L2_BUF_FLAG_ERROR) != 0) {
    corrupt = "the driver flagged frame " + std::to_string(buffer.sequence) + " as corrupt";
  } else if (is_mjpeg(f.fourcc)) {
    if (Status decoded = decode_mjpeg(data.first(used), f.width, f.height, slot.bytes); !decoded) {
      corrupt = decoded.error().message;
    }
    slot.stride = f.width * 3;
  } else {
    const VideoPixelFormat format = kept_format(f.fourcc);
    const size_t row_bytes =
        static_cast<size_t>(f.width) * static_cast<size_t>(video_bytes_per_pixel(format));
    const size_t pitch = std::max(row_bytes, static_cast<size_t>(f.bytes_per_line));
    const size_t needed = pitch * static_cast<size_t>(f.height - 1) + row_bytes;
    if (used < needed) {
      corrupt = "frame " + std::to_string(buffer.sequence) + " is short (" + std::to_string(used) + " of " +
                std::to_string(needed) + " bytes)";
    } else {
      // The one copy: the stream buffer goes back to the driver right after it.
      if (slot.bytes.size() < row_bytes * static_cast<size_t>(f.height)) {
        slot.bytes.resize(row_bytes * static_cast<size_t>(f.height));
      }
      for (int y = 0; y < f.height; ++y) {
        std::memcpy(slot.bytes.data() + row_bytes * static_cast<size_t>(y),
                    data.data() + pitch * static_cast<size_t>(y), row_bytes);
      }
      slot.stride = static_cast<int>(row_bytes);
    }
  }
  if (corrupt.empty()) {
    slot.width = f.width;
    slot.height = f.height;
    slot.format = kept_format(f.fourcc);
    slot.sequence = buffer.sequence;
    slot.timestamp_ns = timestamp_ns(buffer.timestamp);
    slot.index = frames_.fetch_add(1) + 1;
    exchange_.publish();
  } else {
    corrupt_.fetch_add(1);
    {
      std::lock_guard lock(stats_mutex_);
      configured_.last_error = corrupt;
    }
    if (!corrupt_reported_) {
      report(request_.device + ": dropped a corrupt frame (" + corrupt + "); keeping the last good frame");
      corrupt_reported_ = true;
    }
  }
  if (v4l2::xioctl(s.fd.get(), VIDIOC_QBUF, &buffer) < 0) {
    fault(request_.device + ": device lost (VIDIOC_QBUF: " + v4l2::errno_text(errno) + ")");
    stop_stream();
    return false;
  }
  return true;
}

}  // namespace gazelight::platform
