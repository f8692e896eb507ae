// Tracker latency for `gazelight bench --latency | --tracker SOURCE`: stereo frames paced at
// the HMD's refresh rate, each latching one head pose from a live or replayed tracker as `gazelight
// run` does (apps/run_pose_source.hpp), then rendering and presenting both eyes. Two intervals per
// frame: tracker read → pose latched (the age of the newest sample when the frame takes it; the
// driver stamps a sample when the read that completed its record returns), and pose latched →
// present returned.
#pragma once

#include <string>

#include "bench_report.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::apps {

/// The pseudo-source that starts the project's Flock of Birds emulator (tools/bird-emulator) on a
/// pseudo-terminal pair in this process, streaming every 10 ms, and measures it as `fob:/dev/pts/N`.
inline constexpr const char* kEmulatedBirdSource = "bird-emulator";

/// What one latency measurement does.
struct TrackerLatencyRequest {
  /// A `gazelight run --tracker` source (fob:…, usb:…, replay:FILE[,speed=S]) or kEmulatedBirdSource.
  std::string source;
  /// Measured frames, after the source delivered its first sample.
  int frames = 120;
  /// How long to wait for the first sample before the row fails.
  double first_sample_timeout_s = 3.0;
};

/// Opens the source, waits for its first sample, then renders `request.frames` stereo frames through
/// `workers` (both eyes, one pose per frame) into the side-by-side `scanout`, one per refresh of
/// `profile`. A source that does not open or deliver gives a row with `failure` set, naming it.
TrackerLatencyRow measure_tracker_latency(const TrackerLatencyRequest& request, engine::EyeWorkers& workers,
                                          const hmd::HmdProfile& profile, const raster::ColorView& scanout);

}  // namespace gazelight::apps
