// The steady-state stereo loop of `gazelight run` (latch, render both eyes, present) allocates
// nothing: side-by-side and frame-sequential, from the scripted path and from a replayed tracker.
#include <gtest/gtest.h>

#include <string>

#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/hmd/tracking/replay_tracker.hpp"
#include "run_loop.hpp"
#include "run_test_support.hpp"

namespace gazelight::apps::test {
namespace {

void expect_steady_state_allocates_nothing(const std::string& scene, const std::string& profile_name,
                                           HeadPoseSource* tracker_poses, int threads = 1) {
  const hmd::HmdProfile profile = small_profile(profile_name, 64, 48);
  auto eyes = load_eye_workers(scene, profile, threads);
  ASSERT_NE(eyes, nullptr);
  MemoryDisplay display(hmd::scanout_width(profile), hmd::scanout_height(profile));
  ScriptedPoseSource scripted(eyes->loop(0).head_path());
  HeadPoseSource& poses = tracker_poses != nullptr ? *tracker_poses : scripted;
  auto loop = StereoRunLoop::create(*eyes, profile, display, poses, 64);
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  // Warm-up: lighting scratch reaches its size, both eyes of a frame-sequential pair have rendered.
  for (int i = 0; i < 4; ++i) ASSERT_TRUE((*loop)->step().ok());
  ASSERT_TRUE(gazelight::allocation_counting_available()) << "this build does not count allocations";
  const gazelight::AllocationScope scope;
  for (int i = 0; i < 40; ++i) ASSERT_TRUE((*loop)->step().ok());
  EXPECT_EQ(scope.allocations(), 0u) << scene << " on " << profile_name << ", " << threads << " thread(s)";
  EXPECT_EQ((*loop)->frames_presented(), 44u);
}

TEST(RunLoopAllocation, SideBySideHelicopterAllocatesNothing) {
  expect_steady_state_allocates_nothing("helicopter.json", "v8", nullptr);
}

TEST(RunLoopAllocation, SideBySideHelicopterOnTwoThreadsAllocatesNothing) {
  expect_steady_state_allocates_nothing("helicopter.json", "v8", nullptr, 2);
}

TEST(RunLoopAllocation, FrameSequentialTvRoomAllocatesNothing) {
  expect_steady_state_allocates_nothing("tv-room.json", "5dt-800", nullptr);
}

TEST(RunLoopAllocation, ReplayedTrackerWithPredictionAllocatesNothing) {
  auto tracker = hmd::tracking::ReplayTracker::open(
      std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/head-paths/office_lookaround.csv", {.speed = 1.0});
  ASSERT_TRUE(tracker.ok()) << tracker.error().message;
  TrackerPoseSource poses(**tracker, hmd::HeadPose{});
  expect_steady_state_allocates_nothing("helicopter.json", "v8", &poses);
}

}  // namespace
}  // namespace gazelight::apps::test
