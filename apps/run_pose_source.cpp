#include "run_pose_source.hpp"

#include <chrono>

#include "gazelight/hmd/tracking/pose.hpp"

namespace gazelight::apps {

LatchedPose ScriptedPoseSource::latch(double scene_time_s, double scanout_s) {
  LatchedPose latched;
  latched.head = path_.pose(scene_time_s);
  latched.latched_at_s = hmd::tracking::monotonic_seconds();
  latched.newest_sample_s = latched.latched_at_s;
  latched.prediction_s = scanout_s > latched.latched_at_s ? scanout_s - latched.latched_at_s : 0.0;
  return latched;
}

TrackerPoseSource::TrackerPoseSource(hmd::tracking::Tracker& tracker, const hmd::HeadPose& fallback,
                                     const hmd::tracking::PredictionConfig& prediction)
    : tracker_(tracker), fallback_(fallback), predictor_(prediction) {}

LatchedPose TrackerPoseSource::latch(double /*scene_time_s*/, double scanout_s) {
  // Everything that arrived since the last eye feeds the velocity estimate; the bound keeps one
  // latch short when a fast replay has a long backlog.
  constexpr int kMaxSamplesPerLatch = 64;
  hmd::tracking::PoseSample sample;
  for (int i = 0; i < kMaxSamplesPerLatch; ++i) {
    if (tracker_.next(sample, std::chrono::milliseconds(0)) != hmd::tracking::NextResult::sample) break;
    if (sample.sensor == 0) predictor_.add(sample);
  }
  if (const auto newest = tracker_.latest(0)) predictor_.add(*newest);

  LatchedPose latched;
  latched.latched_at_s = hmd::tracking::monotonic_seconds();
  const auto predicted = predictor_.predict(scanout_s);
  if (!predicted) {
    latched.head = fallback_;
    latched.newest_sample_s = latched.latched_at_s;
    return latched;
  }
  latched.head.position = glm::vec3(predicted->position_m);
  latched.head.orientation = glm::quat(predicted->orientation);
  latched.prediction_s = predictor_.clamped_interval(scanout_s);
  latched.newest_sample_s = predicted->time_s - latched.prediction_s;
  return latched;
}

bool TrackerPoseSource::ended() const {
  const hmd::tracking::TrackerHealth health = tracker_.health();
  return health == hmd::tracking::TrackerHealth::ended || health == hmd::tracking::TrackerHealth::failed ||
         health == hmd::tracking::TrackerHealth::stopped;
}

std::string TrackerPoseSource::problem() const {
  if (tracker_.health() != hmd::tracking::TrackerHealth::failed) return {};
  const std::string why = tracker_.last_problem();
  return tracker_.source() + ": tracker failed" + (why.empty() ? std::string() : ": " + why);
}

}  // namespace gazelight::apps
