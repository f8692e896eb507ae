// Opens the head tracker a SOURCE names, for `gazelight run --tracker` and `gazelight track`:
// fob:DEVICE[,options], usb:VID:PID|BUS-PORT[,options] or replay:FILE[,speed=S|max].
// Mouse-look (`window`) needs the preview window and is made by `gazelight run` itself.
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
  /// What was opened, for people (USB: the device and endpoint); may be empty.
  std::string description;
};

enum class TrackerUse {
  kDriveDisplay,  ///< `run --tracker`: errors name the option; replay must be paced (speed > 0)
  kInspect,       ///< `track show|record`: any source, unpaced replay included
};

OpenedTracker open_tracker_source(const std::string& spec, TrackerUse use = TrackerUse::kDriveDisplay);

}  // namespace gazelight::apps
