#include "bench_latency.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <thread>
#include <utility>
#include <vector>

#include "bird_emulator.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "run_pose_source.hpp"
#include "run_tracker_source.hpp"

namespace gazelight::apps {
namespace {

/// A slow head turn in the bird's frame (x forward, y right, z down, inches): about 1.5 m up, 2.5 m in
/// front of the transmitter, azimuth swinging ±20° at 0.25 Hz, so the frames look at the scene the
/// same way every run.
tools::EmulatedPose emulated_head(int /*address*/, std::uint64_t index) {
  const double t = static_cast<double>(index) * 0.010;
  tools::EmulatedPose pose;
  pose.position_in = glm::dvec3(-100.0, 0.0, -60.0);
  pose.angles_deg = glm::dvec3(20.0 * std::sin(2.0 * std::numbers::pi * 0.25 * t), 5.0, 0.0);
  return pose;
}

}  // namespace

TrackerLatencyRow measure_tracker_latency(const TrackerLatencyRequest& request, engine::EyeWorkers& workers,
                                          const hmd::HmdProfile& profile, const raster::ColorView& scanout) {
  TrackerLatencyRow row;
  row.source = request.source;
  row.render_threads = workers.threads();

  std::unique_ptr<tools::BirdEmulator> emulator;
  std::string spec = request.source;
  if (request.source == kEmulatedBirdSource) {
    tools::BirdEmulatorOptions options;
    options.stream_period = std::chrono::milliseconds(10);  // about a real bird's rate
    options.pose_source = emulated_head;
    std::string error;
    emulator = tools::BirdEmulator::start(options, &error);
    if (!emulator) return failed_row(row, "bird emulator: " + error);
    spec = "fob:" + emulator->device_path();
    row.source = spec + " (bird emulator, 10 ms records)";
  }
  OpenedTracker opened = open_tracker_source(spec);
  if (!opened.tracker) return failed_row(row, opened.error);
  hmd::tracking::Tracker& tracker = *opened.tracker;

  // The measurement starts with the first sample, so that every frame has one to be late for.
  hmd::tracking::PoseSample first;
  const double give_up_s = hmd::tracking::monotonic_seconds() + request.first_sample_timeout_s;
  for (;;) {
    const hmd::tracking::NextResult got = tracker.next(first, std::chrono::milliseconds(50));
    if (got == hmd::tracking::NextResult::sample) break;
    if (got == hmd::tracking::NextResult::ended || hmd::tracking::monotonic_seconds() > give_up_s) {
      const std::string why = tracker.last_problem();
      return failed_row(row, spec + ": no sample within " + std::to_string(request.first_sample_timeout_s) +
                                 " s" + (why.empty() ? std::string() : " (" + why + ")"));
    }
  }

  const scene::SceneCamera& lens = workers.loop(0).scene().camera;
  const hmd::HeadPose fallback{lens.position, hmd::look_at_orientation(lens.position, lens.target, lens.up)};
  TrackerPoseSource poses(tracker, fallback);
  const hmd::StereoRig rig(profile, lens.near_plane, lens.far_plane);
  const double period_s = 1.0 / (profile.input_refresh_hz > 0.0 ? profile.input_refresh_hz : 60.0);

  std::vector<double> sample_to_latch, latch_to_present, sample_to_present;
  for (std::vector<double>* v : {&sample_to_latch, &latch_to_present, &sample_to_present})
    v->reserve(static_cast<size_t>(request.frames));
  double next_refresh_s = hmd::tracking::monotonic_seconds();
  for (int frame = 0; frame < request.frames; ++frame) {
    // Paced like a display: a frame starts at a refresh; one that ran long starts at the next one.
    const double now_s = hmd::tracking::monotonic_seconds();
    next_refresh_s += period_s;
    if (next_refresh_s < now_s) next_refresh_s += std::ceil((now_s - next_refresh_s) / period_s) * period_s;
    std::this_thread::sleep_for(std::chrono::duration<double>(next_refresh_s - now_s));
    if (poses.ended()) {
      // A replay that ends early (or a tracker that failed) ends the measurement; the frames so far
      // count, and none at all is a failure.
      if (frame > 0) break;
      return failed_row(row,
                        poses.problem().empty() ? spec + ": ended before the first frame" : poses.problem());
    }

    const double scene_time_s = static_cast<double>(frame) * period_s;
    const LatchedPose pose = poses.latch(scene_time_s, next_refresh_s + period_s);
    workers.render(scene_time_s, rig.eye_camera(hmd::Eye::kLeft, pose.head),
                   rig.eye_camera(hmd::Eye::kRight, pose.head));
    platform::blit(workers.color(0), scanout, 0, 0);
    platform::blit(workers.color(1), scanout, profile.eye_width, 0);
    const double presented_s = hmd::tracking::monotonic_seconds();
    sample_to_latch.push_back((pose.latched_at_s - pose.newest_sample_s) * 1e3);
    latch_to_present.push_back((presented_s - pose.latched_at_s) * 1e3);
    sample_to_present.push_back((presented_s - pose.newest_sample_s) * 1e3);
  }
  row.sample_to_latch = percentiles(std::move(sample_to_latch));
  row.latch_to_present = percentiles(std::move(latch_to_present));
  row.sample_to_present = percentiles(std::move(sample_to_present));
  row.faults = tracker.counters().faults();
  return row;
}

}  // namespace gazelight::apps
