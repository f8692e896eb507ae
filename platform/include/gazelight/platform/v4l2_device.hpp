// What a V4L2 device offers (VIDIOC_QUERYCAP, ENUM_FMT, ENUM_FRAMESIZES, ENUM_FRAMEINTERVALS,
// ENUMINPUT, ENUMOUTPUT), for `gazelight video probe` and for error messages that list it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::platform {

/// "YUYV" for V4L2_PIX_FMT_YUYV; non-printable bytes as '.'.
std::string fourcc_name(uint32_t fourcc);
/// The fourcc of a four-character name ("YUYV", "RGB3", "MJPG"); nullopt unless exactly 4 chars.
std::optional<uint32_t> parse_fourcc(std::string_view name);

/// One frame size of a format, with the frame rates the device lists for it.
struct V4l2FrameSize {
  /// A discrete size, or the largest size of a stepwise/continuous range.
  int width = 0;
  int height = 0;
  /// Set for a stepwise or continuous range: the smallest size and the steps.
  bool stepwise = false;
  int min_width = 0;
  int min_height = 0;
  int step_width = 0;
  int step_height = 0;
  /// Discrete frame rates in Hz (1 / interval), fastest first; for a stepwise interval range,
  /// its fastest and slowest rates.
  std::vector<double> rates_hz;
  bool rates_stepwise = false;
};

struct V4l2FormatInfo {
  uint32_t fourcc = 0;
  std::string description;
  bool compressed = false;
  /// Empty when the driver does not enumerate sizes (it then takes any size in S_FMT).
  std::vector<V4l2FrameSize> sizes;
};

struct V4l2DeviceInfo {
  std::string path;
  std::string driver;
  std::string card;
  std::string bus_info;
  /// The opened node's capabilities (device_caps when the driver sets them).
  uint32_t capabilities = 0;
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
  std::vector<V4l2FormatInfo> capture_formats;
  std::vector<V4l2FormatInfo> output_formats;

  bool can_capture() const;
  bool can_output() const;
  bool can_stream() const;
};

/// Names of the V4L2_CAP_* bits set in `capabilities` ("video-capture", "streaming", ...).
std::vector<std::string> capability_names(uint32_t capabilities);

/// Opens `path` read-only-ish (O_RDWR | O_NONBLOCK, as V4L2 needs for ioctls) and asks it what it
/// offers. Errors name the path and say what failed (missing node, not a V4L2 device).
Result<V4l2DeviceInfo> probe_v4l2(const std::string& path);

/// A multi-line listing: driver, card, bus, capabilities, inputs/outputs, then per format its
/// sizes and rates.
std::string describe(const V4l2DeviceInfo& info);

/// "YUYV 640x480, MJPG 1280x720, ..." — the formats with their sizes, for error messages.
std::string summarize_formats(const std::vector<V4l2FormatInfo>& formats);

}  // namespace gazelight::platform
