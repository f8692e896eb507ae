#include "run_tracker_source.hpp"

#include "exit_codes.hpp"
#include "gazelight/hmd/tracking/flock_of_birds_tracker.hpp"
#include "gazelight/hmd/tracking/replay_tracker.hpp"
#include "gazelight/hmd/tracking/usb_tracker.hpp"

namespace gazelight::apps {

OpenedTracker open_tracker_source(const std::string& spec, TrackerUse use) {
  const bool for_display = use == TrackerUse::kDriveDisplay;
  OpenedTracker opened;
  const auto fail = [&](const std::string& message, int code) {
    opened.error = for_display ? "--tracker '" + spec + "': " + message : message;
    opened.exit_code = code;
    return std::move(opened);
  };
  if (spec.rfind("fob:", 0) == 0) {
    auto config = hmd::tracking::parse_flock_of_birds_spec(spec.substr(4));
    if (!config) return fail(config.error().message, kExitBadInput);
    auto tracker = hmd::tracking::FlockOfBirdsTracker::open(*config);
    if (!tracker) return fail(tracker.error().message, kExitFailure);
    opened.tracker = std::move(tracker.value());
    return opened;
  }
  if (spec.rfind("usb:", 0) == 0) {
    auto config = hmd::tracking::parse_usb_tracker_spec(spec.substr(4));
    if (!config) return fail(config.error().message, kExitBadInput);
    auto tracker = hmd::tracking::UsbTracker::open(*config);
    if (!tracker) return fail(tracker.error().message, kExitFailure);
    opened.description = tracker.value()->device_description();
    opened.tracker = std::move(tracker.value());
    return opened;
  }
  if (spec.rfind("replay:", 0) == 0) {
    hmd::tracking::ReplayOptions options;
    auto path = hmd::tracking::parse_replay_spec(spec.substr(7), options);
    if (!path) return fail(path.error().message, kExitBadInput);
    if (for_display && options.speed <= 0.0) {
      // Unpaced samples carry trace times, not monotonic ones, so they cannot be predicted to a refresh.
      return fail("speed=max cannot drive a display; use speed=S with S > 0", kExitBadInput);
    }
    auto tracker = hmd::tracking::ReplayTracker::open(*path, options);
    if (!tracker) return fail(tracker.error().message, kExitBadInput);
    opened.tracker = std::move(tracker.value());
    return opened;
  }
  return fail("unknown tracker source" + (for_display ? std::string() : " \"" + spec + "\"") +
                  " (expected fob:DEVICE[,baud=38400,hemisphere=forward,range=ert,mode=pos-angles], "
                  "usb:VID:PID|BUS-PORT[,decoder=gazelight|wrap920], " +
                  (for_display ? "replay:FILE[,speed=S] or window)" : "replay:FILE[,speed=1|max])"),
              kExitBadInput);
}

}  // namespace gazelight::apps
