// `gazelight run`'s tracker pose source through a tracker's health states: a tracker that is
// reconnecting keeps the run going with the last pose; one that failed ends it, saying why.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"
#include "run_pose_source.hpp"

namespace gazelight::apps {
namespace {

using hmd::tracking::NextResult;
using hmd::tracking::PoseSample;
using hmd::tracking::TrackerHealth;

/// A tracker whose newest sample and health the test sets.
class SettableTracker final : public hmd::tracking::Tracker {
 public:
  const std::string& source() const override { return source_; }
  int sensor_count() const override { return 1; }
  std::optional<PoseSample> latest(int /*sensor*/) const override { return newest; }
  NextResult next(PoseSample& /*out*/, std::chrono::milliseconds /*timeout*/) override {
    return state == TrackerHealth::failed ? NextResult::ended : NextResult::timeout;
  }
  TrackerHealth health() const override { return state; }
  hmd::tracking::TrackerCounters counters() const override { return {}; }
  std::string last_problem() const override { return problem; }

  std::optional<PoseSample> newest;
  TrackerHealth state = TrackerHealth::ok;
  std::string problem;

 private:
  std::string source_ = "fob:/dev/ttyUSB0";
};

TEST(TrackerPoseSource, ReconnectingHoldsTheLastPoseAndFailedEndsTheRun) {
  SettableTracker tracker;
  PoseSample sample;
  sample.time_s = hmd::tracking::monotonic_seconds();
  sample.position_m = {0.25, 1.5, -2.0};
  tracker.newest = sample;
  hmd::HeadPose fallback;
  fallback.position = {9.0f, 9.0f, 9.0f};
  TrackerPoseSource poses(tracker, fallback);
  const LatchedPose before = poses.latch(0.0, hmd::tracking::monotonic_seconds() + 0.016);
  EXPECT_FLOAT_EQ(before.head.position.x, 0.25f);

  tracker.state = TrackerHealth::reconnecting;
  tracker.problem = "/dev/ttyUSB0: device hung up; reopening it every 250 ms";
  EXPECT_FALSE(poses.ended());
  EXPECT_EQ(poses.problem(), "");
  // No new samples while the cable is out: the last pose stays (a still head: nothing to predict).
  const LatchedPose during = poses.latch(1.0, hmd::tracking::monotonic_seconds() + 0.016);
  EXPECT_FLOAT_EQ(during.head.position.x, 0.25f);
  EXPECT_FLOAT_EQ(during.head.position.y, 1.5f);
  EXPECT_FLOAT_EQ(during.head.position.z, -2.0f);

  tracker.state = TrackerHealth::failed;
  tracker.problem = "/dev/ttyUSB0: device hung up";
  EXPECT_TRUE(poses.ended());
  EXPECT_EQ(poses.problem(), "fob:/dev/ttyUSB0: tracker failed: /dev/ttyUSB0: device hung up");
}

}  // namespace
}  // namespace gazelight::apps
