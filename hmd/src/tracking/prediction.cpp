#include "gazelight/hmd/tracking/prediction.hpp"

#include <algorithm>
#include <cmath>

namespace gazelight::hmd::tracking {

PosePredictor::PosePredictor(const PredictionConfig& config) : config_(config) {}

void PosePredictor::reset() {
  count_ = 0;
  newest_ = 0;
  angular_velocity_ = glm::dvec3{0.0};
  linear_velocity_ = glm::dvec3{0.0};
}

void PosePredictor::add(const PoseSample& sample) {
  if (count_ > 0 && !(sample.time_s > history_[newest_].time_s)) return;
  newest_ = count_ == 0 ? 0 : (newest_ + 1) % kHistory;
  history_[newest_] = sample;
  count_ = std::min(count_ + 1, kHistory);
  update_velocities();
}

void PosePredictor::update_velocities() {
  angular_velocity_ = glm::dvec3{0.0};
  linear_velocity_ = glm::dvec3{0.0};
  const PoseSample& newest = history_[newest_];
  // The youngest sample at least min_baseline_s older than the newest: short enough to follow the
  // motion, long enough that the 14-bit quantisation of a bird report does not dominate.
  const PoseSample* reference = nullptr;
  for (std::size_t back = 1; back < count_; ++back) {
    const PoseSample& candidate = history_[(newest_ + kHistory - back) % kHistory];
    if (newest.time_s - candidate.time_s >= config_.min_baseline_s) {
      reference = &candidate;
      break;
    }
  }
  if (reference == nullptr) return;
  const double dt = newest.time_s - reference->time_s;
  if (dt > config_.max_baseline_s) return;

  // World-frame rotation from the reference to the newest orientation: newest = delta · reference.
  glm::dquat delta = newest.orientation * glm::conjugate(reference->orientation);
  if (delta.w < 0.0) delta = -delta;  // the short way round
  const double sin_half = glm::length(glm::dvec3{delta.x, delta.y, delta.z});
  if (sin_half > 1e-12) {
    const double angle = 2.0 * std::atan2(sin_half, delta.w);
    angular_velocity_ = glm::dvec3{delta.x, delta.y, delta.z} / sin_half * (angle / dt);
  }
  linear_velocity_ = (newest.position_m - reference->position_m) / dt;
}

double PosePredictor::clamped_interval(double target_time_s) const {
  if (count_ == 0) return 0.0;
  return std::clamp(target_time_s - history_[newest_].time_s, 0.0, config_.max_interval_s);
}

std::optional<PoseSample> PosePredictor::predict(double target_time_s) const {
  if (count_ == 0) return std::nullopt;
  PoseSample predicted = history_[newest_];
  const double h = clamped_interval(target_time_s);
  const double rate = glm::length(angular_velocity_);
  if (rate > 0.0) {
    const glm::dquat turn = glm::angleAxis(rate * h, angular_velocity_ / rate);
    predicted.orientation = glm::normalize(turn * predicted.orientation);
  }
  predicted.position_m += linear_velocity_ * h;
  predicted.time_s += h;
  return predicted;
}

}  // namespace gazelight::hmd::tracking
