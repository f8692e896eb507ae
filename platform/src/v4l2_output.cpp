// The V4L2 output display backend (see v4l2_output.hpp).
#include "gazelight/platform/v4l2_output.hpp"

#include <linux/videodev2.h>
#include <poll.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <vector>

#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/v4l2_device.hpp"
#include "v4l2_stream.hpp"

namespace gazelight::platform {

namespace {

constexpr uint32_t kOutputType = V4L2_BUF_TYPE_VIDEO_OUTPUT;
/// How long present() waits for the device to hand back a buffer before calling it stuck.
constexpr int kDequeueTimeoutMs = 1000;

class V4l2OutputDisplay final : public DisplayBackend {
 public:
  V4l2OutputDisplay(v4l2::DeviceFd fd, v4l2::MmapBuffers buffers, const v4l2::NegotiatedFormat& format,
                    DisplayInfo info, double refresh_hz)
      : fd_(std::move(fd)),
        buffers_(std::move(buffers)),
        format_(format),
        info_(std::move(info)),
        frame_(format.width, format.height,
               direct_copy() ? raster::PixelFormat::kXrgb8888 : raster::PixelFormat::kRgba8888),
        pacer_(refresh_hz) {
    free_.reserve(buffers_.size());
    for (size_t i = 0; i < buffers_.size(); ++i)
      free_.push_back(static_cast<uint32_t>(buffers_.size() - 1 - i));
    info_.format = frame_.format();
  }

  ~V4l2OutputDisplay() override {
    int type = kOutputType;
    if (streaming_) v4l2::xioctl(fd_.get(), VIDIOC_STREAMOFF, &type);
    buffers_.release();
  }

  const DisplayInfo& info() const override { return info_; }
  raster::ColorView back_buffer() override { return frame_.view(); }

  Result<PresentResult> present() override {
    const PacerTick tick = pacer_.wait();
    Result<uint32_t> index = free_buffer();
    if (!index) return index.error();
    write_frame(buffers_.buffer(*index));
    v4l2_buffer buffer{};
    buffer.type = kOutputType;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = *index;
    buffer.bytesused = format_.size_image;
    buffer.field = format_.field;
    if (v4l2::xioctl(fd_.get(), VIDIOC_QBUF, &buffer) < 0) {
      free_.push_back(*index);
      return Error{info_.device + ": VIDIOC_QBUF: " + v4l2::errno_text(errno)};
    }
    if (!streaming_) {
      int type = kOutputType;
      if (v4l2::xioctl(fd_.get(), VIDIOC_STREAMON, &type) < 0) {
        return Error{info_.device + ": VIDIOC_STREAMON: " + v4l2::errno_text(errno)};
      }
      streaming_ = true;
    }
    return PresentResult{presents_++, tick.deadline_ns};
  }

 private:
  bool direct_copy() const {
    return format_.fourcc == V4L2_PIX_FMT_XBGR32 || format_.fourcc == V4L2_PIX_FMT_ABGR32;
  }

  /// A buffer not queued: one never used yet, or one the device is done with.
  Result<uint32_t> free_buffer() {
    if (!free_.empty()) {
      const uint32_t index = free_.back();
      free_.pop_back();
      return index;
    }
    pollfd fd{fd_.get(), POLLOUT, 0};
    const int ready = poll(&fd, 1, kDequeueTimeoutMs);
    if (ready == 0) {
      return Error{info_.device + ": the output device returned no buffer within " +
                   std::to_string(kDequeueTimeoutMs) + " ms"};
    }
    v4l2_buffer buffer{};
    buffer.type = kOutputType;
    buffer.memory = V4L2_MEMORY_MMAP;
    if (v4l2::xioctl(fd_.get(), VIDIOC_DQBUF, &buffer) < 0) {
      return Error{info_.device + ": device lost (VIDIOC_DQBUF: " + v4l2::errno_text(errno) + ")"};
    }
    return buffer.index;
  }

  void write_frame(std::span<uint8_t> out) const {
    const raster::ColorView src = const_cast<raster::ColorBuffer&>(frame_).view();
    const size_t width = static_cast<size_t>(format_.width);
    const size_t bpp = direct_copy() ? 4 : 3;
    const size_t pitch = std::max(static_cast<size_t>(format_.bytes_per_line), width * bpp);
    const bool swap = format_.fourcc == V4L2_PIX_FMT_BGR24;
    for (int y = 0; y < format_.height; ++y) {
      const size_t offset = pitch * static_cast<size_t>(y);
      if (offset + width * bpp > out.size()) return;
      const uint8_t* __restrict in = src.row(y);
      uint8_t* __restrict row = out.data() + offset;
      if (direct_copy()) {
        std::memcpy(row, in, width * 4);
        continue;
      }
      for (size_t x = 0; x < width; ++x) {
        row[3 * x] = in[4 * x + (swap ? 2 : 0)];
        row[3 * x + 1] = in[4 * x + 1];
        row[3 * x + 2] = in[4 * x + (swap ? 0 : 2)];
      }
    }
  }

  v4l2::DeviceFd fd_;
  v4l2::MmapBuffers buffers_;
  v4l2::NegotiatedFormat format_;
  DisplayInfo info_;
  raster::ColorBuffer frame_;
  RefreshPacer pacer_;
  std::vector<uint32_t> free_;
  uint64_t presents_ = 0;
  bool streaming_ = false;
};

}  // namespace

Result<std::unique_ptr<DisplayBackend>> open_v4l2_output_display(const V4l2OutputOptions& options,
                                                                 const DisplayRequest& request) {
  const std::string& path = options.device;
  if (request.width <= 0 || request.height <= 0 || request.width > raster::kMaxTargetSize ||
      request.height > raster::kMaxTargetSize) {
    return Error{path + ": output size " + std::to_string(request.width) + "x" +
                 std::to_string(request.height) + " is outside 1.." + std::to_string(raster::kMaxTargetSize)};
  }
  if (!(request.refresh_hz > 0.0)) return Error{path + ": the output rate must be positive"};
  Result<v4l2::DeviceFd> fd = v4l2::open_device(path, V4L2_CAP_VIDEO_OUTPUT);
  if (!fd) return fd.error();
  if (options.output >= 0) {
    int output = options.output;
    if (v4l2::xioctl(fd->get(), VIDIOC_S_OUTPUT, &output) < 0) {
      return Error{path + ": cannot select output " + std::to_string(options.output) + ": " +
                   v4l2::errno_text(errno)};
    }
  }
  std::vector<uint32_t> preferences = {V4L2_PIX_FMT_XBGR32, V4L2_PIX_FMT_ABGR32, V4L2_PIX_FMT_RGB24,
                                       V4L2_PIX_FMT_BGR24};
  if (options.fourcc) {
    if (std::find(preferences.begin(), preferences.end(), *options.fourcc) == preferences.end()) {
      return Error{path + ": gazelight cannot write output format " + fourcc_name(*options.fourcc) +
                   " (XR24, AR24, RGB3, BGR3)"};
    }
    preferences = {*options.fourcc};
  }
  Result<v4l2::NegotiatedFormat> format =
      v4l2::negotiate_format(fd->get(), path, kOutputType, request.width, request.height, preferences);
  if (!format) return format.error();
  if (format->width < request.width || format->height < request.height) {
    return Error{path + ": the output device gave " + std::to_string(format->width) + "x" +
                 std::to_string(format->height) + " for a " + std::to_string(request.width) + "x" +
                 std::to_string(request.height) + " request"};
  }
  const double rate = v4l2::set_frame_rate(fd->get(), kOutputType, request.refresh_hz);
  Result<v4l2::MmapBuffers> buffers =
      v4l2::MmapBuffers::create(fd->get(), path, kOutputType, std::max(options.buffers, 2));
  if (!buffers) return buffers.error();

  v4l2_capability cap{};
  v4l2::xioctl(fd->get(), VIDIOC_QUERYCAP, &cap);
  DisplayInfo info;
  info.backend = "v4l2out";
  info.device = path;
  info.driver = std::string(reinterpret_cast<const char*>(cap.driver)) + ", " +
                reinterpret_cast<const char*>(cap.card) + ", " + fourcc_name(format->fourcc);
  info.width = format->width;
  info.height = format->height;
  info.refresh_hz = request.refresh_hz;
  info.buffering = Buffering::kSingleCopy;
  info.vsync = VsyncSource::kTimerPacer;
  info.notes.push_back(std::to_string(buffers->size()) + " mmap stream buffers, frames converted into " +
                       fourcc_name(format->fourcc));
  if (format->field != V4L2_FIELD_NONE) {
    info.notes.push_back("the output is interlaced: both fields of each frame are written in one buffer");
  }
  info.notes.push_back(rate > 0.0 ? "S_PARM: the device runs at " + std::to_string(rate) + " Hz"
                                  : "the device has no output frame-rate control: paced by the timer only");
  return std::unique_ptr<DisplayBackend>(std::make_unique<V4l2OutputDisplay>(
      std::move(*fd), std::move(*buffers), *format, std::move(info), request.refresh_hz));
}

Result<V4l2OutputOptions> parse_v4l2_output_options(std::string_view target,
                                                    std::span<const std::string_view> options) {
  V4l2OutputOptions v4l2out;
  if (!target.empty()) v4l2out.device = std::string(target);
  for (std::string_view option : options) {
    if (option.substr(0, 7) == "output=") {
      const std::string_view value = option.substr(7);
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v4l2out.output);
      if (ec == std::errc() && ptr == value.data() + value.size() && v4l2out.output >= 0) continue;
    } else if (option.substr(0, 7) == "format=") {
      v4l2out.fourcc = parse_fourcc(option.substr(7));
      if (v4l2out.fourcc) continue;
    }
    return Error{"--display v4l2out: unknown or bad option '" + std::string(option) +
                 "' (output=N, format=FOURCC such as XR24 or RGB3)"};
  }
  return v4l2out;
}

Result<std::unique_ptr<DisplayBackend>> open_v4l2_output_spec(std::string_view target,
                                                              std::span<const std::string_view> options,
                                                              const DisplayRequest& request) {
  Result<V4l2OutputOptions> v4l2out = parse_v4l2_output_options(target, options);
  if (!v4l2out) return v4l2out.error();
  return open_v4l2_output_display(*v4l2out, request);
}

}  // namespace gazelight::platform
