#include "gazelight/hmd/tracking/mouse_look.hpp"

#include <algorithm>
#include <cmath>

namespace gazelight::hmd::tracking {

MouseLookTracker::MouseLookTracker(PointerInput& input, const MouseLookConfig& config)
    : input_(input), config_(config), angles_(config.start) {
  angles_.elevation = std::clamp(angles_.elevation, -config_.max_elevation_deg, config_.max_elevation_deg);
  current_.position_m = config_.position_m;
  current_.orientation = orientation_from_euler(angles_);
  current_.time_s = monotonic_seconds();
}

std::optional<PoseSample> MouseLookTracker::latest(int sensor) const {
  if (sensor != 0) return std::nullopt;
  return current_;
}

void MouseLookTracker::apply(const PointerMotion& motion, double time_s) {
  angles_.azimuth += motion.dx_px * config_.degrees_per_pixel;
  // Keep azimuth in (−180, 180] so it never loses precision over a long session.
  angles_.azimuth = std::remainder(angles_.azimuth, 360.0);
  angles_.elevation = std::clamp(angles_.elevation - motion.dy_px * config_.degrees_per_pixel,
                                 -config_.max_elevation_deg, config_.max_elevation_deg);
  current_.orientation = orientation_from_euler(angles_);
  current_.time_s = time_s;
  ++samples_;
}

NextResult MouseLookTracker::next(PoseSample& out, std::chrono::milliseconds /*timeout*/) {
  const double now = monotonic_seconds();
  if (samples_ > 0 && now - current_.time_s < config_.min_sample_interval_s) return NextResult::timeout;
  apply(input_.take_motion(), now);
  out = current_;
  return NextResult::sample;
}

TrackerCounters MouseLookTracker::counters() const {
  TrackerCounters counters;
  counters.samples = samples_;
  return counters;
}

}  // namespace gazelight::hmd::tracking
