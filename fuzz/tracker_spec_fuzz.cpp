// `--tracker` source strings: the fob:, usb: and replay: parsers the CLI dispatches to
// (apps/run_tracker_source.cpp), nothing opened. A string without a known prefix goes to all three.
#include "fuzz_target.hpp"
#include "gazelight/hmd/tracking/flock_of_birds_tracker.hpp"
#include "gazelight/hmd/tracking/replay_tracker.hpp"
#include "gazelight/hmd/tracking/usb_tracker.hpp"

GAZELIGHT_FUZZ_TARGET(tracker_spec) {
  using namespace gazelight::hmd::tracking;
  std::string_view spec = gazelight::fuzz::as_text(data, size);
  ReplayOptions replay;
  if (spec.substr(0, 4) == "fob:") {
    (void)parse_flock_of_birds_spec(spec.substr(4));
  } else if (spec.substr(0, 4) == "usb:") {
    (void)parse_usb_tracker_spec(spec.substr(4));
  } else if (spec.substr(0, 7) == "replay:") {
    (void)parse_replay_spec(spec.substr(7), replay);
  } else {
    (void)parse_flock_of_birds_spec(spec);
    (void)parse_usb_tracker_spec(spec);
    (void)parse_replay_spec(spec, replay);
  }
  return 0;
}
