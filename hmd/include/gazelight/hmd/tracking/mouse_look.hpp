// Mouse-look: a stand-in head tracker (`--tracker window`) driven by pointer drags in the desktop
// preview window. Dragging right turns the head right, dragging down looks down; elevation is
// clamped short of straight up or down. Samples are stamped with the monotonic time they were
// polled, so prediction and motion-to-photon treat it like any tracker.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"

namespace gazelight::hmd::tracking {

/// Pointer movement since the last take, in window pixels (x right, y down).
struct PointerMotion {
  double dx_px = 0.0;
  double dy_px = 0.0;
};

/// Where mouse-look reads the pointer from (the preview window); called from the render thread.
class PointerInput {
 public:
  virtual ~PointerInput() = default;
  /// Motion accumulated since the previous call (only while a button is held, for a window).
  virtual PointerMotion take_motion() = 0;
};

struct MouseLookConfig {
  /// Head turn per pixel of drag.
  double degrees_per_pixel = 0.25;
  /// |elevation| limit: at ±90° azimuth and roll are not separable.
  double max_elevation_deg = 85.0;
  /// Fixed head position, metres (usually the scene camera's).
  glm::dvec3 position_m{0.0};
  /// Head angles before any drag (usually the scene camera's).
  EulerDegrees start{};
  /// next() produces at most one sample per this interval (so a latch that drains the tracker
  /// sees one fresh sample, not many identical ones).
  double min_sample_interval_s = 0.001;
};

class MouseLookTracker final : public Tracker {
 public:
  MouseLookTracker(PointerInput& input, const MouseLookConfig& config);

  const std::string& source() const override { return source_; }
  int sensor_count() const override { return 1; }
  std::optional<PoseSample> latest(int sensor) const override;
  /// Polls the pointer and returns a sample stamped now; `timeout` when the previous sample is
  /// younger than min_sample_interval_s. Never waits.
  NextResult next(PoseSample& out, std::chrono::milliseconds timeout) override;
  TrackerHealth health() const override { return TrackerHealth::ok; }
  TrackerCounters counters() const override;
  std::string last_problem() const override { return {}; }

  /// Turns the head by `motion` and stamps the pose with `time_s` (what next() does after polling).
  void apply(const PointerMotion& motion, double time_s);
  const EulerDegrees& angles() const { return angles_; }

 private:
  PointerInput& input_;
  MouseLookConfig config_;
  std::string source_ = "window";
  EulerDegrees angles_;
  PoseSample current_;
  std::uint64_t samples_ = 0;
};

}  // namespace gazelight::hmd::tracking
