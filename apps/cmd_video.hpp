// `gazelight video probe /dev/videoN`: what a V4L2 device offers.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight video probe` (declared in cli_app.cpp).
struct VideoProbeOptions {
  std::string device;
};

/// Prints the device's capabilities, inputs/outputs and formats; returns the exit code.
int run_video_probe(const VideoProbeOptions& options);

}  // namespace gazelight::apps
