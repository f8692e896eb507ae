// What a V4L2 device offers: capabilities, inputs/outputs, formats, sizes and frame rates.
#include <linux/videodev2.h>

#include <algorithm>
#include <cstdio>

#include "gazelight/platform/v4l2_device.hpp"
#include "v4l2_stream.hpp"

namespace gazelight::platform {

std::string fourcc_name(uint32_t fourcc) {
  std::string name(4, '.');
  for (int i = 0; i < 4; ++i) {
    const auto c = static_cast<char>((fourcc >> (8 * i)) & 0xFF);
    if (c >= 0x20 && c < 0x7F) name[static_cast<size_t>(i)] = c;
  }
  return name;
}

std::optional<uint32_t> parse_fourcc(std::string_view name) {
  if (name.size() != 4) return std::nullopt;
  return v4l2_fourcc(name[0], name[1], name[2], name[3]);
}

bool V4l2DeviceInfo::can_capture() const {
  return (capabilities & V4L2_CAP_VIDEO_CAPTURE) != 0;
}
bool V4l2DeviceInfo::can_output() const {
  return (capabilities & V4L2_CAP_VIDEO_OUTPUT) != 0;
}
bool V4l2DeviceInfo::can_stream() const {
  return (capabilities & V4L2_CAP_STREAMING) != 0;
}

std::vector<std::string> capability_names(uint32_t capabilities) {
  static constexpr struct {
    uint32_t bit;
    const char* name;
  } kNames[] = {
      {V4L2_CAP_VIDEO_CAPTURE, "video-capture"},
      {V4L2_CAP_VIDEO_OUTPUT, "video-output"},
      {V4L2_CAP_VIDEO_OVERLAY, "video-overlay"},
      {V4L2_CAP_VBI_CAPTURE, "vbi-capture"},
      {V4L2_CAP_VBI_OUTPUT, "vbi-output"},
      {V4L2_CAP_SLICED_VBI_CAPTURE, "sliced-vbi-capture"},
      {V4L2_CAP_VIDEO_M2M, "video-m2m"},
      {V4L2_CAP_VIDEO_CAPTURE_MPLANE, "video-capture-mplane"},
      {V4L2_CAP_VIDEO_OUTPUT_MPLANE, "video-output-mplane"},
      {V4L2_CAP_TUNER, "tuner"},
      {V4L2_CAP_AUDIO, "audio"},
      {V4L2_CAP_RADIO, "radio"},
      {V4L2_CAP_SDR_CAPTURE, "sdr-capture"},
      {V4L2_CAP_META_CAPTURE, "meta-capture"},
      {V4L2_CAP_READWRITE, "read-write"},
      {V4L2_CAP_STREAMING, "streaming"},
      {V4L2_CAP_TOUCH, "touch"},
  };
  std::vector<std::string> names;
  for (const auto& n : kNames) {
    if ((capabilities & n.bit) != 0) names.emplace_back(n.name);
  }
  return names;
}

namespace {

double rate_of(const v4l2_fract& interval) {
  return interval.numerator == 0 ? 0.0 : static_cast<double>(interval.denominator) / interval.numerator;
}

std::vector<double> frame_rates(int fd, uint32_t fourcc, int width, int height, bool& stepwise) {
  std::vector<double> rates;
  for (uint32_t index = 0; index < 64; ++index) {
    v4l2_frmivalenum ival{};
    ival.index = index;
    ival.pixel_format = fourcc;
    ival.width = static_cast<uint32_t>(width);
    ival.height = static_cast<uint32_t>(height);
    if (v4l2::xioctl(fd, VIDIOC_ENUM_FRAMEINTERVALS, &ival) < 0) break;
    if (ival.type == V4L2_FRMIVAL_TYPE_DISCRETE) {
      rates.push_back(rate_of(ival.discrete));
    } else {
      stepwise = true;
      rates.push_back(rate_of(ival.stepwise.min));
      rates.push_back(rate_of(ival.stepwise.max));
      break;
    }
  }
  std::sort(rates.begin(), rates.end(), [](double a, double b) { return a > b; });
  return rates;
}

std::vector<V4l2FormatInfo> formats_of(int fd, uint32_t type) {
  std::vector<V4l2FormatInfo> formats;
  for (uint32_t index = 0; index < 256; ++index) {
    v4l2_fmtdesc desc{};
    desc.index = index;
    desc.type = type;
    if (v4l2::xioctl(fd, VIDIOC_ENUM_FMT, &desc) < 0) break;
    V4l2FormatInfo info;
    info.fourcc = desc.pixelformat;
    info.description = reinterpret_cast<const char*>(desc.description);
    info.compressed = (desc.flags & V4L2_FMT_FLAG_COMPRESSED) != 0;
    for (uint32_t size_index = 0; size_index < 256; ++size_index) {
      v4l2_frmsizeenum size{};
      size.index = size_index;
      size.pixel_format = desc.pixelformat;
      if (v4l2::xioctl(fd, VIDIOC_ENUM_FRAMESIZES, &size) < 0) break;
      V4l2FrameSize s;
      if (size.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
        s.width = static_cast<int>(size.discrete.width);
        s.height = static_cast<int>(size.discrete.height);
      } else {
        s.stepwise = true;
        s.width = static_cast<int>(size.stepwise.max_width);
        s.height = static_cast<int>(size.stepwise.max_height);
        s.min_width = static_cast<int>(size.stepwise.min_width);
        s.min_height = static_cast<int>(size.stepwise.min_height);
        s.step_width = static_cast<int>(size.stepwise.step_width);
        s.step_height = static_cast<int>(size.stepwise.step_height);
      }
      s.rates_hz = frame_rates(fd, desc.pixelformat, s.width, s.height, s.rates_stepwise);
      info.sizes.push_back(std::move(s));
      if (size.type != V4L2_FRMSIZE_TYPE_DISCRETE) break;
    }
    formats.push_back(std::move(info));
  }
  return formats;
}

template <typename Query>
std::vector<std::string> names_of(int fd, unsigned long request) {
  std::vector<std::string> names;
  for (uint32_t index = 0; index < 64; ++index) {
    Query query{};
    query.index = index;
    if (v4l2::xioctl(fd, request, &query) < 0) break;
    names.emplace_back(reinterpret_cast<const char*>(query.name));
  }
  return names;
}

}  // namespace

Result<V4l2DeviceInfo> probe_v4l2(const std::string& path) {
  Result<v4l2::DeviceFd> fd = v4l2::open_device(path, V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_VIDEO_OUTPUT);
  if (!fd) return fd.error();
  v4l2_capability cap{};
  if (v4l2::xioctl(fd->get(), VIDIOC_QUERYCAP, &cap) < 0) {
    return Error{path + ": VIDIOC_QUERYCAP: " + v4l2::errno_text(errno)};
  }
  V4l2DeviceInfo info;
  info.path = path;
  info.driver = reinterpret_cast<const char*>(cap.driver);
  info.card = reinterpret_cast<const char*>(cap.card);
  info.bus_info = reinterpret_cast<const char*>(cap.bus_info);
  info.capabilities = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  if (info.can_capture()) {
    info.inputs = names_of<v4l2_input>(fd->get(), VIDIOC_ENUMINPUT);
    info.capture_formats = formats_of(fd->get(), V4L2_BUF_TYPE_VIDEO_CAPTURE);
  }
  if (info.can_output()) {
    info.outputs = names_of<v4l2_output>(fd->get(), VIDIOC_ENUMOUTPUT);
    info.output_formats = formats_of(fd->get(), V4L2_BUF_TYPE_VIDEO_OUTPUT);
  }
  return info;
}

namespace {

std::string size_text(const V4l2FrameSize& s) {
  char text[96];
  if (s.stepwise) {
    std::snprintf(text, sizeof text, "%dx%d..%dx%d step %dx%d", s.min_width, s.min_height, s.width, s.height,
                  s.step_width, s.step_height);
  } else {
    std::snprintf(text, sizeof text, "%dx%d", s.width, s.height);
  }
  return text;
}

void describe_formats(std::string& text, const char* heading, const std::vector<V4l2FormatInfo>& formats) {
  text += std::string(heading) + (formats.empty() ? " none\n" : "\n");
  for (const V4l2FormatInfo& f : formats) {
    text += std::string("  ") + fourcc_name(f.fourcc) + " (" + f.description + ")" +
            (f.compressed ? " compressed" : "") + "\n";
    if (f.sizes.empty()) text += "    sizes: not enumerated (any size through S_FMT)\n";
    for (const V4l2FrameSize& s : f.sizes) {
      text += std::string("    ") + size_text(s);
      if (!s.rates_hz.empty()) {
        text += s.rates_stepwise ? " @ range" : " @";
        for (double r : s.rates_hz) {
          char rate[32];
          std::snprintf(rate, sizeof rate, " %.3g", r);
          text += rate;
        }
        text += " Hz";
      }
      text += "\n";
    }
  }
}

}  // namespace

std::string describe(const V4l2DeviceInfo& info) {
  std::string text = "device: " + info.path + "\ndriver: " + info.driver + "\ncard: " + info.card +
                     "\nbus: " + info.bus_info + "\ncapabilities:";
  for (const std::string& name : capability_names(info.capabilities)) text += std::string(" ") + name;
  text += "\n";
  if (info.can_capture()) {
    text += "inputs:";
    for (size_t i = 0; i < info.inputs.size(); ++i)
      text += std::string(" ") + std::to_string(i) + "=\"" + info.inputs[i] + "\"";
    text += "\n";
    describe_formats(text, "capture formats:", info.capture_formats);
  }
  if (info.can_output()) {
    text += "outputs:";
    for (size_t i = 0; i < info.outputs.size(); ++i)
      text += std::string(" ") + std::to_string(i) + "=\"" + info.outputs[i] + "\"";
    text += "\n";
    describe_formats(text, "output formats:", info.output_formats);
  }
  return text;
}

std::string summarize_formats(const std::vector<V4l2FormatInfo>& formats) {
  std::string text;
  for (const V4l2FormatInfo& f : formats) {
    text += text.empty() ? "" : ", ";
    text += fourcc_name(f.fourcc);
    if (f.sizes.empty()) continue;
    text += ' ';
    text += size_text(f.sizes.front());
    if (f.sizes.size() > 1) text += "...";
  }
  return text.empty() ? "no formats" : text;
}

}  // namespace gazelight::platform
