// The stereo frame loop of `gazelight run`: per-eye cameras from the rig, per-eye images, and
// frame-sequential late latching (one eye per refresh, each with its own pose).
#include "run_loop.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <span>
#include <string>

#include <glm/geometric.hpp>

#include "gazelight/hmd/tracking/pose.hpp"
#include "run_test_support.hpp"

namespace gazelight::apps::test {
namespace {

/// A pose source that turns the head by a known rate and remembers what it was asked.
class TurningPoseSource final : public HeadPoseSource {
 public:
  LatchedPose latch(double scene_time_s, double scanout_s) override {
    LatchedPose latched;
    latched.latched_at_s = hmd::tracking::monotonic_seconds();
    latched.newest_sample_s = latched.latched_at_s - 0.004;
    latched.prediction_s = scanout_s - latched.newest_sample_s;
    latched.head.position = glm::vec3(0.0f, 1.7f, 20.0f);
    latched.head.orientation = glm::angleAxis(static_cast<float>(0.5 * scene_time_s), glm::vec3(0, 1, 0));
    ++latches;
    return latched;
  }
  bool ended() const override { return false; }
  std::string problem() const override { return {}; }
  int latches = 0;
};

TEST(RunLoop, SideBySideEyeCamerasAreTheIpdApartWithParallelAxes) {
  const hmd::HmdProfile profile = small_profile("v8");
  auto eyes_workers = load_eye_workers("helicopter.json", profile);
  ASSERT_NE(eyes_workers, nullptr);
  MemoryDisplay display(2 * profile.eye_width, profile.eye_height);
  ScriptedPoseSource poses(eyes_workers->loop(0).head_path());
  auto loop = StereoRunLoop::create(*eyes_workers, profile, display, poses, 8);
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  ASSERT_TRUE((*loop)->step().ok());

  const auto eyes = (*loop)->last_eyes();
  ASSERT_EQ(eyes.size(), 2u);
  EXPECT_EQ(eyes[0].eye, hmd::Eye::kLeft);
  EXPECT_EQ(eyes[1].eye, hmd::Eye::kRight);
  const glm::vec3 baseline = eyes[1].camera.position - eyes[0].camera.position;
  EXPECT_NEAR(glm::length(baseline), profile.ipd_m, 1e-5);
  // The baseline runs along the head's right axis; both eyes look the same way.
  const glm::vec3 right = eyes[0].pose.head.orientation * glm::vec3(1, 0, 0);
  EXPECT_NEAR(glm::dot(glm::normalize(baseline), right), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(eyes[0].camera.direction(), eyes[1].camera.direction()), 1.0f, 1e-6f);
  // Each eye latched its own pose, the right eye after the left.
  EXPECT_GT(eyes[1].pose.latched_at_s, eyes[0].pose.latched_at_s);
}

TEST(RunLoop, SideBySideEyeImagesDifferAndLandInTheirHalves) {
  const hmd::HmdProfile profile = small_profile("v8");
  auto eyes_workers = load_eye_workers("helicopter.json", profile);
  ASSERT_NE(eyes_workers, nullptr);
  MemoryDisplay display(2 * profile.eye_width, profile.eye_height);
  ScriptedPoseSource poses(eyes_workers->loop(0).head_path());
  auto loop = StereoRunLoop::create(*eyes_workers, profile, display, poses, 8);
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  ASSERT_TRUE((*loop)->step().ok());

  const raster::ColorView& left = (*loop)->eye_color(hmd::Eye::kLeft);
  const raster::ColorView& right = (*loop)->eye_color(hmd::Eye::kRight);
  int differing = 0;
  for (int y = 0; y < profile.eye_height; ++y) {
    for (int x = 0; x < profile.eye_width; ++x) {
      const raster::Rgba8 l = pixel_at(left, x, y), r = pixel_at(right, x, y);
      differing += (l.r != r.r || l.g != r.g || l.b != r.b) ? 1 : 0;
      // The presented frame holds the left eye in the left half, the right eye in the right half.
      const raster::Rgba8 shown_l = display.frame().pixel(x, y);
      const raster::Rgba8 shown_r = display.frame().pixel(profile.eye_width + x, y);
      ASSERT_EQ(std::memcmp(&shown_l, &l, 3), 0) << x << "," << y;
      ASSERT_EQ(std::memcmp(&shown_r, &r, 3), 0) << x << "," << y;
    }
  }
  // Parallax of a 64 mm baseline: the eyes see the scene shifted, not the same picture.
  EXPECT_GT(differing, profile.eye_width * profile.eye_height / 100);
}

// Scan-outs of every format get XRGB8888 eyes: a row copy into XRGB8888, a conversion into RGBA8888 and
// RGB565 (RGB565 keeps rendering in 8 bits per channel; store_pixel rounds once, at present).
TEST(RunLoop, EveryDisplayFormatShowsTheXrgbEyesThroughStorePixel) {
  const hmd::HmdProfile profile = small_profile("v8", 64, 48);
  for (raster::PixelFormat format :
       {raster::PixelFormat::kXrgb8888, raster::PixelFormat::kRgba8888, raster::PixelFormat::kRgb565}) {
    const std::string name(raster::pixel_format_name(format));
    auto eyes_workers = load_eye_workers("tv-room.json", profile, 1, format);
    ASSERT_NE(eyes_workers, nullptr);
    ASSERT_EQ(eyes_workers->color(0).format, raster::PixelFormat::kXrgb8888) << name;
    MemoryDisplay display(2 * profile.eye_width, profile.eye_height, format);
    ScriptedPoseSource poses(eyes_workers->loop(0).head_path());
    auto loop = StereoRunLoop::create(*eyes_workers, profile, display, poses, 4);
    ASSERT_TRUE(loop.ok()) << name << ": " << loop.error().message;
    ASSERT_TRUE((*loop)->step().ok());
    const int bpp = raster::bytes_per_pixel(format);
    for (const hmd::Eye eye : {hmd::Eye::kLeft, hmd::Eye::kRight}) {
      const raster::ColorView& image = (*loop)->eye_color(eye);
      const int column = eye == hmd::Eye::kLeft ? 0 : profile.eye_width;
      for (int y = 0; y < profile.eye_height; ++y) {
        for (int x = 0; x < profile.eye_width; ++x) {
          uint8_t expected[4] = {};
          raster::store_pixel(format, expected, pixel_at(image, x, y));
          const uint8_t* shown = display.frame().bytes().data() +
                                 (static_cast<size_t>(y) * display.frame().width() + column + x) * bpp;
          ASSERT_EQ(std::memcmp(shown, expected, static_cast<size_t>(bpp)), 0)
              << name << " at " << x << "," << y;
        }
      }
    }
  }
}

TEST(RunLoop, RefusesEyesInAnotherFormatThanTheDisplaysEyeFormat) {
  const hmd::HmdProfile profile = small_profile("v8", 32, 24);
  Result<std::unique_ptr<engine::EyeWorkers>> rgb565_eyes =
      engine::EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/tv-room.json", profile.eye_width,
                               profile.eye_height, 1, raster::PixelFormat::kRgb565);
  ASSERT_TRUE(rgb565_eyes.ok()) << rgb565_eyes.error().message;
  MemoryDisplay display(2 * profile.eye_width, profile.eye_height, raster::PixelFormat::kRgb565);
  ScriptedPoseSource poses(rgb565_eyes.value()->loop(0).head_path());
  auto loop = StereoRunLoop::create(*rgb565_eyes.value(), profile, display, poses, 4);
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error().message.find("rgb565"), std::string::npos) << loop.error().message;
  EXPECT_NE(loop.error().message.find("xrgb8888"), std::string::npos) << loop.error().message;
}

class RunLoopThreads : public ::testing::TestWithParam<int> {};

// With any thread count a frame-sequential frame is one eye, latched just before it renders.
TEST_P(RunLoopThreads, FrameSequentialRendersAlternateEyesEachWithItsOwnPose) {
  const int threads = GetParam();
  const hmd::HmdProfile profile = small_profile("5dt-800");
  auto eyes_workers = load_eye_workers("helicopter.json", profile, threads);
  ASSERT_NE(eyes_workers, nullptr);
  ASSERT_EQ(profile.stereo, hmd::StereoMode::kFrameSequential);
  MemoryDisplay display(profile.eye_width, profile.eye_height);
  TurningPoseSource poses;
  auto loop = StereoRunLoop::create(*eyes_workers, profile, display, poses, 8);
  ASSERT_TRUE(loop.ok()) << loop.error().message;

  hmd::Eye expected = hmd::Eye::kLeft;
  double previous_latch = -1.0, previous_scanout = -1.0;
  glm::quat previous_orientation{};
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE((*loop)->step().ok());
    const auto eyes = (*loop)->last_eyes();
    ASSERT_EQ(eyes.size(), 1u) << "frame-sequential renders one eye per refresh";
    EXPECT_EQ(eyes[0].eye, expected) << "frame " << i;
    EXPECT_GT(eyes[0].pose.latched_at_s, previous_latch) << "frame " << i;
    EXPECT_GT(eyes[0].expected_scanout_s, previous_scanout) << "frame " << i;
    if (i > 0) {
      // Scene time advanced by one 120 Hz refresh, so the turning head gave a new pose.
      EXPECT_GT(hmd::tracking::angle_between_deg(glm::dquat(previous_orientation),
                                                 glm::dquat(eyes[0].pose.head.orientation)),
                0.1);
    }
    previous_latch = eyes[0].pose.latched_at_s;
    previous_scanout = eyes[0].expected_scanout_s;
    previous_orientation = eyes[0].pose.head.orientation;
    expected = expected == hmd::Eye::kLeft ? hmd::Eye::kRight : hmd::Eye::kLeft;
  }
  EXPECT_EQ(poses.latches, 6);
  EXPECT_EQ((*loop)->presenter_stats().parity_slips, 0u);
  EXPECT_NEAR((*loop)->next_scene_time(), 6.0 / profile.input_refresh_hz, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(OneAndTwo, RunLoopThreads, ::testing::Values(1, 2));

// Two threads render a side-by-side frame's eyes at once: the same frames as one thread, bit for bit.
TEST(RunLoop, TwoThreadsPresentTheSameSideBySideFramesAsOne) {
  const hmd::HmdProfile profile = small_profile("v8");
  auto one = load_eye_workers("helicopter.json", profile, 1);
  auto two = load_eye_workers("helicopter.json", profile, 2);
  ASSERT_NE(one, nullptr);
  ASSERT_NE(two, nullptr);
  ASSERT_EQ(two->threads(), 2);
  MemoryDisplay display_one(2 * profile.eye_width, profile.eye_height);
  MemoryDisplay display_two(2 * profile.eye_width, profile.eye_height);
  ScriptedPoseSource poses_one(one->loop(0).head_path());
  ScriptedPoseSource poses_two(two->loop(0).head_path());
  auto loop_one = StereoRunLoop::create(*one, profile, display_one, poses_one, 4);
  auto loop_two = StereoRunLoop::create(*two, profile, display_two, poses_two, 4);
  ASSERT_TRUE(loop_one.ok()) << loop_one.error().message;
  ASSERT_TRUE(loop_two.ok()) << loop_two.error().message;
  const raster::ColorBuffer& frame_one = display_one.frame();
  const raster::ColorBuffer& frame_two = display_two.frame();
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE((*loop_one)->step().ok());
    ASSERT_TRUE((*loop_two)->step().ok());
    ASSERT_EQ((*loop_two)->last_eyes().size(), 2u);
    const std::span<const uint8_t> bytes_one = frame_one.bytes(), bytes_two = frame_two.bytes();
    ASSERT_EQ(bytes_one.size(), bytes_two.size());
    size_t first_difference = bytes_one.size();
    for (size_t b = 0; b < bytes_one.size() && first_difference == bytes_one.size(); ++b) {
      if (bytes_one[b] != bytes_two[b]) first_difference = b;
    }
    EXPECT_EQ(first_difference, bytes_one.size())
        << "frame " << i << " differs first at pixel " << first_difference / 4 << " (row "
        << first_difference / 4 / static_cast<size_t>(frame_one.width()) << ")";
  }
}

TEST(RunLoop, ReportsEveryStageAndMotionToPhoton) {
  const hmd::HmdProfile profile = small_profile("v8");
  auto eyes_workers = load_eye_workers("tv-room.json", profile);
  ASSERT_NE(eyes_workers, nullptr);
  MemoryDisplay display(2 * profile.eye_width, profile.eye_height);
  TurningPoseSource poses;
  auto loop = StereoRunLoop::create(*eyes_workers, profile, display, poses, 4);
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  for (int i = 0; i < 6; ++i) ASSERT_TRUE((*loop)->step().ok());
  EXPECT_EQ((*loop)->frames_presented(), 6u);
  ASSERT_EQ((*loop)->reports().size(), 4u) << "the log keeps the newest reports";
  const engine::FrameReport& last = (*loop)->reports()[3];
  EXPECT_EQ(last.refresh_index, 5u);
  EXPECT_EQ(last.eyes, 2u);
  EXPECT_GT(last.raster_ms, 0.0);
  EXPECT_GT(last.lighting_ms, 0.0);
  // The fake tracker's samples are 4 ms older than the latch, and the present follows the render.
  EXPECT_GT(last.motion_to_photon_ms, 4.0);
  EXPECT_GE(last.motion_to_photon_ms, 4.0 + last.controllers_ms + last.lighting_ms + last.raster_ms);
  // Order, not duration: every stage of the frame was timed, none negative (times belong to the
  // benchmarks, not to assertions).
  for (const double stage :
       {last.pose_ms, last.controllers_ms, last.lighting_ms, last.raster_ms, last.present_ms})
    EXPECT_GE(stage, 0.0);
  EXPECT_GE(last.total_ms(), last.raster_ms);
  const std::string summary = engine::frame_report_summary((*loop)->reports().ordered());
  for (const char* stage :
       {"pose", "scene", "controllers", "lighting", "raster", "present", "motion-to-photon"}) {
    EXPECT_NE(summary.find(stage), std::string::npos) << stage;
  }
}

TEST(RunLoop, RefusesADisplaySmallerThanTheScanOut) {
  const hmd::HmdProfile profile = small_profile("v8");
  auto eyes_workers = load_eye_workers("tv-room.json", profile);
  ASSERT_NE(eyes_workers, nullptr);
  MemoryDisplay display(profile.eye_width, profile.eye_height);  // one eye wide
  ScriptedPoseSource poses(eyes_workers->loop(0).head_path());
  auto loop = StereoRunLoop::create(*eyes_workers, profile, display, poses, 4);
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error().message.find("320x120"), std::string::npos) << loop.error().message;
}

}  // namespace
}  // namespace gazelight::apps::test
