// V4L2 plumbing shared by capture and output (see v4l2_stream.hpp).
#include "v4l2_stream.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

#include "gazelight/platform/v4l2_device.hpp"

namespace gazelight::platform::v4l2 {

int xioctl(int fd, unsigned long request, void* arg) {
  int result = 0;
  do {
    result = ioctl(fd, request, arg);
  } while (result < 0 && errno == EINTR);
  return result;
}

std::string errno_text(int error) {
  const char* name = strerrorname_np(error);
  return std::string(name != nullptr ? name : "errno " + std::to_string(error)) + " (" +
         std::strerror(error) + ")";
}

DeviceFd& DeviceFd::operator=(DeviceFd&& other) noexcept {
  if (this != &other) {
    reset();
    fd_ = other.release();
  }
  return *this;
}

DeviceFd::~DeviceFd() {
  reset();
}

int DeviceFd::release() {
  return std::exchange(fd_, -1);
}

void DeviceFd::reset() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

Result<DeviceFd> open_device(const std::string& path, uint32_t needed) {
  DeviceFd fd(::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid()) return Error{path + ": cannot open: " + errno_text(errno)};
  v4l2_capability cap{};
  if (xioctl(fd.get(), VIDIOC_QUERYCAP, &cap) < 0) {
    return Error{path + ": not a V4L2 device (VIDIOC_QUERYCAP: " + errno_text(errno) + ")"};
  }
  const uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  const char* card = reinterpret_cast<const char*>(cap.card);
  if ((caps & needed) == 0) {
    return Error{path + " (" + card + "): not a video " +
                 (needed == V4L2_CAP_VIDEO_OUTPUT ? "output" : "capture") + " device (it offers: " +
                 [&] {
                   std::string names;
                   for (const std::string& n : capability_names(caps))
                     names += (names.empty() ? "" : ", ") + n;
                   return names;
                 }() +
                 ")"};
  }
  if ((caps & V4L2_CAP_STREAMING) == 0) {
    return Error{path + " (" + card + "): has no streaming I/O (mmap buffers), which gazelight needs"};
  }
  return fd;
}

namespace {

std::vector<uint32_t> listed_formats(int fd, uint32_t type) {
  std::vector<uint32_t> formats;
  for (uint32_t index = 0; index < 256; ++index) {
    v4l2_fmtdesc desc{};
    desc.index = index;
    desc.type = type;
    if (xioctl(fd, VIDIOC_ENUM_FMT, &desc) < 0) break;
    formats.push_back(desc.pixelformat);
  }
  return formats;
}

std::string format_list(const std::vector<uint32_t>& formats) {
  std::string text;
  for (uint32_t f : formats) {
    text += text.empty() ? "" : ", ";
    text += fourcc_name(f);
  }
  return text.empty() ? "none" : text;
}

}  // namespace

Result<NegotiatedFormat> negotiate_format(int fd, const std::string& path, uint32_t type, int width,
                                          int height, std::span<const uint32_t> preferences) {
  const std::vector<uint32_t> offered = listed_formats(fd, type);
  std::string refused;
  for (uint32_t wanted : preferences) {
    bool listed = false;
    for (uint32_t f : offered) listed = listed || f == wanted;
    if (!listed) continue;
    v4l2_format format{};
    format.type = type;
    format.fmt.pix.width = static_cast<uint32_t>(width);
    format.fmt.pix.height = static_cast<uint32_t>(height);
    format.fmt.pix.pixelformat = wanted;
    format.fmt.pix.field = V4L2_FIELD_NONE;
    if (xioctl(fd, VIDIOC_S_FMT, &format) < 0) {
      refused += std::string(" ") + fourcc_name(wanted) + ": VIDIOC_S_FMT " + errno_text(errno) + ";";
      continue;
    }
    if (format.fmt.pix.pixelformat != wanted) {
      refused += std::string(" ") + fourcc_name(wanted) + ": the driver substituted " +
                 fourcc_name(format.fmt.pix.pixelformat) + ";";
      continue;
    }
    const uint32_t field = format.fmt.pix.field;
    if (field != V4L2_FIELD_NONE && field != V4L2_FIELD_INTERLACED && field != V4L2_FIELD_INTERLACED_TB &&
        field != V4L2_FIELD_INTERLACED_BT) {
      refused += std::string(" ") + fourcc_name(wanted) + ": only field order " + std::to_string(field) +
                 " (separate fields, not whole frames);";
      continue;
    }
    NegotiatedFormat result;
    result.fourcc = wanted;
    result.width = static_cast<int>(format.fmt.pix.width);
    result.height = static_cast<int>(format.fmt.pix.height);
    result.bytes_per_line = static_cast<int>(format.fmt.pix.bytesperline);
    result.size_image = format.fmt.pix.sizeimage;
    result.field = field;
    return result;
  }
  std::vector<uint32_t> wanted(preferences.begin(), preferences.end());
  return Error{path + ": offers no format gazelight can use (wanted " + format_list(wanted) + "; it offers " +
               format_list(offered) + ")" + (refused.empty() ? "" : ";" + refused)};
}

double set_frame_rate(int fd, uint32_t type, double rate_hz) {
  if (!(rate_hz > 0.0)) return 0.0;
  v4l2_streamparm parm{};
  parm.type = type;
  // timeperframe = 1000 / (1000 · rate): exact for integer rates, and 30000/1001 for 29.97.
  v4l2_fract& tpf =
      type == V4L2_BUF_TYPE_VIDEO_OUTPUT ? parm.parm.output.timeperframe : parm.parm.capture.timeperframe;
  tpf.numerator = 1000;
  tpf.denominator = static_cast<uint32_t>(std::lround(rate_hz * 1000.0));
  if (xioctl(fd, VIDIOC_S_PARM, &parm) < 0) return 0.0;
  if (tpf.numerator == 0 || tpf.denominator == 0) return 0.0;
  return static_cast<double>(tpf.denominator) / tpf.numerator;
}

MmapBuffers::MmapBuffers(MmapBuffers&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), type_(other.type_), buffers_(std::move(other.buffers_)) {
  other.buffers_.clear();
}

MmapBuffers& MmapBuffers::operator=(MmapBuffers&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    type_ = other.type_;
    buffers_ = std::move(other.buffers_);
    other.buffers_.clear();
  }
  return *this;
}

MmapBuffers::~MmapBuffers() {
  release();
}

void MmapBuffers::release() {
  for (const Mapping& m : buffers_) munmap(m.data, m.length);
  buffers_.clear();
  if (fd_ >= 0) {
    v4l2_requestbuffers request{};
    request.count = 0;
    request.type = type_;
    request.memory = V4L2_MEMORY_MMAP;
    xioctl(fd_, VIDIOC_REQBUFS, &request);  // may fail on a lost device: nothing else to do
  }
  fd_ = -1;
}

Result<MmapBuffers> MmapBuffers::create(int fd, const std::string& path, uint32_t type, int count) {
  v4l2_requestbuffers request{};
  request.count = static_cast<uint32_t>(count);
  request.type = type;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd, VIDIOC_REQBUFS, &request) < 0) {
    return Error{path + ": VIDIOC_REQBUFS for " + std::to_string(count) +
                 " mmap buffers: " + errno_text(errno)};
  }
  MmapBuffers buffers;
  buffers.fd_ = fd;
  buffers.type_ = type;
  if (request.count < 2) {
    return Error{path + ": the driver gave " + std::to_string(request.count) +
                 " stream buffers, at least 2 are needed"};
  }
  for (uint32_t index = 0; index < request.count; ++index) {
    v4l2_buffer buffer{};
    buffer.type = type;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = index;
    if (xioctl(fd, VIDIOC_QUERYBUF, &buffer) < 0) {
      return Error{path + ": VIDIOC_QUERYBUF " + std::to_string(index) + ": " + errno_text(errno)};
    }
    void* data = mmap(nullptr, buffer.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, buffer.m.offset);
    if (data == MAP_FAILED) {
      return Error{path + ": mmap of stream buffer " + std::to_string(index) + ": " + errno_text(errno)};
    }
    buffers.buffers_.push_back(Mapping{data, buffer.length});
  }
  return buffers;
}

}  // namespace gazelight::platform::v4l2
