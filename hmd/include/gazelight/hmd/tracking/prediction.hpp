// Pose prediction: extrapolates a sensor's pose to the time its image will be seen.
//
// The Flock of Birds has no gyro, so velocities come from finite differences of the reports:
// angular velocity ω from the rotation between the newest sample and a reference sample at least
// `min_baseline_s` older (ω = axis·angle / Δt, in the tracker frame), linear velocity likewise.
// Prediction rotates the newest orientation by ω·h and moves the position by v·h, where the
// interval h = target − newest sample time is clamped to [0, max_interval_s] (docs/tracking.md):
// a target earlier than the sample is not predicted backwards, and beyond the clamp extrapolation
// error grows faster than the latency it hides.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include <glm/vec3.hpp>

#include "gazelight/hmd/tracking/pose.hpp"

namespace gazelight::hmd::tracking {

struct PredictionConfig {
  /// Longest prediction interval, seconds.
  double max_interval_s = 0.050;
  /// Velocities are differences over at least this span (suppresses quantisation noise).
  double min_baseline_s = 0.008;
  /// A reference sample older than this (relative to the newest) is not used: no motion is assumed.
  double max_baseline_s = 0.100;
};

class PosePredictor {
 public:
  explicit PosePredictor(const PredictionConfig& config = {});

  /// Adds a sample of the sensor this predictor follows. Samples not newer than the newest are ignored.
  void add(const PoseSample& sample);
  void reset();

  /// The newest sample moved to `target_time_s` (interval clamped); empty before the first sample.
  std::optional<PoseSample> predict(double target_time_s) const;
  /// The interval predict() would use for `target_time_s`, after clamping.
  double clamped_interval(double target_time_s) const;
  /// Current estimates (zero until two usable samples exist). rad/s and m/s in the tracker frame.
  glm::dvec3 angular_velocity() const { return angular_velocity_; }
  glm::dvec3 linear_velocity() const { return linear_velocity_; }

  const PredictionConfig& config() const { return config_; }

 private:
  static constexpr std::size_t kHistory = 16;

  void update_velocities();

  PredictionConfig config_;
  std::array<PoseSample, kHistory> history_{};
  std::size_t count_ = 0;
  std::size_t newest_ = 0;
  glm::dvec3 angular_velocity_{0.0};
  glm::dvec3 linear_velocity_{0.0};
};

}  // namespace gazelight::hmd::tracking
