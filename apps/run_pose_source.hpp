// Where `gazelight run` gets each eye's head pose: the scene's scripted head path, or a live or
// replayed tracker with prediction. The frame loop latches a pose just before each eye renders
// (late latching) and asks for it at that eye's expected scan-out time (docs/tracking.md).
#pragma once

#include <string>

#include "gazelight/engine/head_path.hpp"
#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/hmd/tracking/prediction.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"

namespace gazelight::apps {

/// One eye's head pose and how fresh it is. Times are monotonic seconds
/// (hmd::tracking::monotonic_seconds(), the clock trackers and displays stamp with).
struct LatchedPose {
  hmd::HeadPose head;
  /// When the pose was latched (just before the eye rendered).
  double latched_at_s = 0.0;
  /// The newest tracker sample it was made from. A scripted path is sampled exactly at the latch,
  /// so there it is the latch time.
  double newest_sample_s = 0.0;
  /// How far the pose was extrapolated beyond that sample, seconds (after the clamp).
  double prediction_s = 0.0;
};

class HeadPoseSource {
 public:
  virtual ~HeadPoseSource() = default;
  HeadPoseSource() = default;
  HeadPoseSource(const HeadPoseSource&) = delete;
  HeadPoseSource& operator=(const HeadPoseSource&) = delete;

  /// The head pose for an eye that will be on screen at monotonic time `scanout_s`, which is scene
  /// time `scene_time_s`. Called just before the eye renders. Allocates nothing.
  virtual LatchedPose latch(double scene_time_s, double scanout_s) = 0;
  /// True once the source will give no new poses (a replay ended, a tracker failed).
  virtual bool ended() const = 0;
  /// Why the source ended, naming it; empty for a normal end.
  virtual std::string problem() const = 0;
};

/// The scene's scripted head path, evaluated at the scene time of the eye's scan-out: the exact pose,
/// so nothing is predicted.
class ScriptedPoseSource final : public HeadPoseSource {
 public:
  explicit ScriptedPoseSource(const engine::HeadPath& path) : path_(path) {}
  LatchedPose latch(double scene_time_s, double scanout_s) override;
  bool ended() const override { return false; }
  std::string problem() const override { return {}; }

 private:
  const engine::HeadPath& path_;
};

/// A tracker's newest sample of sensor 0, predicted to the scan-out time (hmd/tracking/prediction.hpp).
/// Tracker poses are used as world head poses (the scripted paths' convention); until the first
/// sample arrives the scene camera's pose (`fallback`) is used.
class TrackerPoseSource final : public HeadPoseSource {
 public:
  TrackerPoseSource(hmd::tracking::Tracker& tracker, const hmd::HeadPose& fallback,
                    const hmd::tracking::PredictionConfig& prediction = {});
  LatchedPose latch(double scene_time_s, double scanout_s) override;
  bool ended() const override;
  std::string problem() const override;

 private:
  hmd::tracking::Tracker& tracker_;
  hmd::HeadPose fallback_;
  hmd::tracking::PosePredictor predictor_;
};

}  // namespace gazelight::apps
