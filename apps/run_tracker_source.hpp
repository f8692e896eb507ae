// Opens the head tracker a `--tracker SOURCE` names for `gazelight run` (the same sources as
// `gazelight track`): fob:DEVICE[,options], usb:VID:PID|BUS-PORT[,options] or replay:FILE[,speed=S].
// Mouse-look (`window`) needs the preview window and is made by the caller.
#pragma once

#include <memory>
#include <string>

#include "gazelight/hmd/tracking/tracker.hpp"

namespace gazelight::apps {

struct OpenedTracker {
  std::unique_ptr<hmd::tracking::Tracker> tracker;
  /// Why it did not open, naming the source; empty on success.
  std::string error;
  /// kExitBadInput for a malformed spec or file, kExitFailure for a device that would not open.
  int exit_code = 0;
};

OpenedTracker open_tracker_source(const std::string& spec);

}  // namespace gazelight::apps
