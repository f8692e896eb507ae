// `gazelight video probe /dev/videoN`: what a V4L2 device offers (driver, card, capabilities,
// inputs/outputs, formats with their sizes and frame rates). See docs/video.md.
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "gazelight/platform/v4l2_device.hpp"

namespace gazelight::apps {
namespace {

int run_probe(const std::string& device) {
  Result<platform::V4l2DeviceInfo> info = platform::probe_v4l2(device);
  if (!info) {
    std::fprintf(stderr, "gazelight video probe: %s\n", info.error().message.c_str());
    return kExitBadInput;
  }
  std::fputs(platform::describe(*info).c_str(), stdout);
  return kExitOk;
}

}  // namespace

void add_video_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("video", "V4L2 video devices (capture textures, v4l2out displays)");
  command->require_subcommand(1);
  CLI::App* probe = command->add_subcommand("probe", "List what a V4L2 device offers: formats, sizes, rates");
  auto device = std::make_shared<std::string>();
  probe->add_option("DEVICE", *device, "The device node, e.g. /dev/video0")->required();
  probe->callback([device] { exit_code() = run_probe(*device); });
}

}  // namespace gazelight::apps
