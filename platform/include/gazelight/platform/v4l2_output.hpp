// The V4L2 output display backend (`--display v4l2out:/dev/videoN`): rendered frames are
// converted into mmap stream buffers of a video output device and queued at the requested rate.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "gazelight/platform/display.hpp"

namespace gazelight::platform {

struct V4l2OutputOptions {
  std::string device = "/dev/video1";
  /// VIDIOC_S_OUTPUT before configuring, when >= 0.
  int output = -1;
  /// Force this fourcc; otherwise the first the device offers of XR24 (XBGR32: the bytes of
  /// XRGB8888, copied unchanged), AR24, RGB3, BGR3.
  std::optional<uint32_t> fourcc;
  /// Stream buffers asked for (vivid needs two queued before it starts: keep three or more).
  int buffers = 4;
};

/// Opens the device, negotiates the format at the request's size and sets the output rate with
/// S_PARM. present() waits for the pacer's tick at `request.refresh_hz`, converts the back
/// buffer into a free stream buffer (reclaimed with DQBUF, waiting at most 1 s), queues it and
/// starts the stream with the first frame. No allocation in present().
Result<std::unique_ptr<DisplayBackend>> open_v4l2_output_display(const V4l2OutputOptions& options,
                                                                 const DisplayRequest& request);

/// open_display()'s "v4l2out[:/dev/videoN][,output=N][,format=FOURCC]" once split into the
/// target and its comma-separated options, checked; nothing is opened.
Result<V4l2OutputOptions> parse_v4l2_output_options(std::string_view target,
                                                    std::span<const std::string_view> options);

/// parse_v4l2_output_options(), then open_v4l2_output_display().
Result<std::unique_ptr<DisplayBackend>> open_v4l2_output_spec(std::string_view target,
                                                              std::span<const std::string_view> options,
                                                              const DisplayRequest& request);

}  // namespace gazelight::platform
