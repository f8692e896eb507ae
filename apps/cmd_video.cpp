// `gazelight video probe /dev/videoN`: what a V4L2 device offers (driver, card, capabilities,
// inputs/outputs, formats with their sizes and frame rates). See docs/video.md.
#include <cstdio>
#include <string>

#include "cmd_video.hpp"
#include "gazelight/platform/v4l2_device.hpp"

namespace gazelight::apps {
int run_video_probe(const VideoProbeOptions& options) {
  Result<platform::V4l2DeviceInfo> info = platform::probe_v4l2(options.device);
  if (!info) {
    std::fprintf(stderr, "gazelight video probe: %s\n", info.error().message.c_str());
    return kExitBadInput;
  }
  std::fputs(platform::describe(*info).c_str(), stdout);
  return kExitOk;
}

}  // namespace gazelight::apps
