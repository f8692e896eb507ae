// Live video textures without a device: a synthetic source's frames land in the scene texture
// exactly as converted (bottom row first), the luminous controller's brightness is the frame's mean
// luminance, and a lost device (no frames) or a frame of the wrong size keeps the last good frame.
#include "gazelight/engine/video_texture.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "engine_test_support.hpp"
#include "gazelight/platform/video_convert.hpp"
#include "gazelight/scene/scene.hpp"
#include "video_scene_test_support.hpp"
#include "video_source_test_support.hpp"

namespace gazelight::engine::test {
namespace {

using platform::VideoPixelFormat;

constexpr int kFrameWidth = 64;
constexpr int kFrameHeight = 48;

std::unique_ptr<FrameLoop> video_scene() {
  Result<std::unique_ptr<FrameLoop>> loop = make_video_scene();
  EXPECT_TRUE(loop.ok()) << (loop.ok() ? "" : loop.error().message);
  return loop.ok() ? std::move(loop.value()) : nullptr;
}

std::unique_ptr<VideoTexture> bind(SyntheticVideoSource& source, FrameLoop* loop,
                                   std::vector<std::string>* reports = nullptr) {
  FrameLoop* const loops[] = {loop};
  const uint32_t textures[] = {loop->scene().video_textures.at(0).texture};
  auto report = [reports](const std::string& message) {
    if (reports != nullptr) reports->push_back(message);
  };
  Result<std::unique_ptr<VideoTexture>> video =
      VideoTexture::create(source, loops, textures, kFrameWidth, kFrameHeight, report);
  EXPECT_TRUE(video.ok()) << (video.ok() ? "" : video.error().message);
  return video.ok() ? std::move(video.value()) : nullptr;
}

/// The reference: mean BT.601 luma on every 4th pixel of every 4th row, written from the formula
/// in docs/video.md ((Y − 16)/219 clamped for YUYV, (0.299 R + 0.587 G + 0.114 B)/255 for RGB).
float reference_mean_luminance(const platform::VideoFrame& frame) {
  double sum = 0.0;
  double count = 0.0;
  for (int y = 0; y < frame.height; y += 4) {
    for (int x = 0; x < frame.width; x += 4) {
      const uint8_t* p = frame.bytes.data() + static_cast<size_t>(y) * frame.stride +
                         static_cast<size_t>(x) * platform::video_bytes_per_pixel(frame.format);
      if (frame.format == VideoPixelFormat::kYuyv) {
        sum += std::clamp(p[0] - 16, 0, 219);
      } else {
        sum += 299.0 * p[0] + 587.0 * p[1] + 114.0 * p[2];  // RGB24
      }
      count += 1.0;
    }
  }
  const double full_scale = frame.format == VideoPixelFormat::kYuyv ? 219.0 : 255000.0;
  return static_cast<float>(sum / (count * full_scale));
}

void expect_texture_is_frame(const raster::Texture& texture, const platform::VideoFrame& frame) {
  std::vector<raster::Rgba8> converted(static_cast<size_t>(frame.width) * frame.height);
  platform::video_frame_to_rgba(frame, converted);  // top row first
  ASSERT_EQ(texture.width(), frame.width);
  ASSERT_EQ(texture.height(), frame.height);
  int mismatches = 0;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      // The frame's top row is the texture's last (t = 1 is the top of the picture).
      mismatches +=
          texture.texel(x, frame.height - 1 - y) == converted[static_cast<size_t>(y) * frame.width + x] ? 0
                                                                                                        : 1;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

/// A video scene's loop with the synthetic source bound to its tv texture; reports are collected.
class BoundVideoTexture : public ::testing::Test {
 protected:
  void SetUp() override {
    loop = video_scene();
    ASSERT_NE(loop, nullptr);
    video = bind(source, loop.get(), &reports);
    ASSERT_NE(video, nullptr);
    texture = loop->scene().video_textures[0].texture;
  }

  // Declared before the binding, which refers to them: destroyed after it.
  std::unique_ptr<FrameLoop> loop;
  SyntheticVideoSource source;
  std::vector<std::string> reports;
  std::unique_ptr<VideoTexture> video;
  uint32_t texture = 0;
};

TEST_F(BoundVideoTexture, PlaceholderIsGreyUntilTheFirstFrame) {
  const raster::Texture& shown = loop->scene().textures[texture];
  EXPECT_EQ(shown.width(), kFrameWidth) << "resized to the capture's size";
  EXPECT_EQ(shown.texel(5, 7), scene::kVideoPlaceholderTexel);
  ASSERT_EQ(video->luminous_objects().size(), 1u);
  EXPECT_EQ(video->luminous_objects()[0], 0u) << "the tv";
  EXPECT_FALSE(video->update()) << "no frame yet";
  EXPECT_FLOAT_EQ(video->brightness(), placeholder_brightness());
  EXPECT_NEAR(placeholder_brightness(), 128.0f / 255.0f, 1e-6f);
}

TEST_F(BoundVideoTexture, TexelsEqualTheConvertedFrameAndBrightnessIsItsMeanLuminance) {
  const hmd::Camera camera = loop->scene().camera.camera(4.0f / 3.0f);
  EyeTarget eye(32, 24);
  for (const VideoPixelFormat format : {VideoPixelFormat::kYuyv, VideoPixelFormat::kRgb24}) {
    for (uint32_t seed = 1; seed <= 3; ++seed) {
      source.publish(format, kFrameWidth, kFrameHeight, seed);
      ASSERT_TRUE(video->update());
      // The source's newest frame is the one just shown (nothing newer was published).
      EXPECT_EQ(source.take_newest(), nullptr);
    }
  }
  // The last frame, republished to read it back: RGB24 seed 3.
  source.publish(VideoPixelFormat::kRgb24, kFrameWidth, kFrameHeight, 3);
  const platform::VideoFrame* frame = source.take_newest();
  ASSERT_NE(frame, nullptr);
  expect_texture_is_frame(loop->scene().textures[texture], *frame);
  EXPECT_EQ(video->brightness(), reference_mean_luminance(*frame));
  EXPECT_EQ(video->frames_shown(), 6u);

  // The head lamp follows: the tv is seen straight on, so its term is c1 × brightness.
  loop->update(0.0);
  loop->render_eye(camera, eye.target(), eye.viewport());
  EXPECT_NEAR(loop->head_lamp_intensity(), kVideoTvC1 * video->brightness(), 1e-4f);

  for (uint32_t seed = 10; seed < 14; ++seed) {
    source.publish(VideoPixelFormat::kYuyv, kFrameWidth, kFrameHeight, seed);
    ASSERT_TRUE(video->update());
    source.publish(VideoPixelFormat::kYuyv, kFrameWidth, kFrameHeight, seed);  // the same frame, to compare
    const platform::VideoFrame* yuyv = source.take_newest();
    ASSERT_NE(yuyv, nullptr);
    expect_texture_is_frame(loop->scene().textures[texture], *yuyv);
    EXPECT_EQ(video->brightness(), reference_mean_luminance(*yuyv)) << "seed " << seed;
    loop->render_eye(camera, eye.target(), eye.viewport());
    EXPECT_NEAR(loop->head_lamp_intensity(), kVideoTvC1 * video->brightness(), 1e-4f);
  }
}

TEST_F(BoundVideoTexture, ALostDeviceKeepsTheLastGoodFrameAndBrightness) {
  source.publish(VideoPixelFormat::kYuyv, kFrameWidth, kFrameHeight, 42);
  ASSERT_TRUE(video->update());
  const std::vector<raster::Rgba8> shown(loop->texture_for_update(texture).texels_for_update().begin(),
                                         loop->texture_for_update(texture).texels_for_update().end());
  const float brightness = video->brightness();
  // The device is gone: the source has nothing new, frame after frame.
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(video->update());
  const std::span<raster::Rgba8> now = loop->texture_for_update(texture).texels_for_update();
  EXPECT_TRUE(std::equal(now.begin(), now.end(), shown.begin(), shown.end()));
  EXPECT_EQ(video->brightness(), brightness);
  EXPECT_EQ(video->shown_index(), 1u);
  EXPECT_EQ(video->frames_shown(), 1u);
}

TEST_F(BoundVideoTexture, AFrameOfAnotherSizeIsDroppedAndReportedOnce) {
  source.publish(VideoPixelFormat::kYuyv, kFrameWidth, kFrameHeight, 1);
  ASSERT_TRUE(video->update());
  const float brightness = video->brightness();
  for (int i = 0; i < 3; ++i) {
    source.publish(VideoPixelFormat::kYuyv, 32, 24, 2);
    EXPECT_FALSE(video->update());
  }
  EXPECT_EQ(video->frames_refused(), 3u);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_NE(reports[0].find("/dev/synthetic-video: a 32x24 frame does not fit the 64x48 texture"),
            std::string::npos)
      << reports[0];
  EXPECT_EQ(video->brightness(), brightness);
}

TEST(VideoTexture, EveryEyesLoopGetsTheSameTexels) {
  auto left = video_scene();
  auto right = video_scene();
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  SyntheticVideoSource source;
  FrameLoop* const loops[] = {left.get(), right.get()};
  const uint32_t textures[] = {left->scene().video_textures[0].texture};
  Result<std::unique_ptr<VideoTexture>> video =
      VideoTexture::create(source, loops, textures, kFrameWidth, kFrameHeight);
  ASSERT_TRUE(video.ok()) << video.error().message;
  source.publish(VideoPixelFormat::kYuyv, kFrameWidth, kFrameHeight, 7);
  ASSERT_TRUE((*video)->update());
  const std::span<raster::Rgba8> a = left->texture_for_update(textures[0]).texels_for_update();
  const std::span<raster::Rgba8> b = right->texture_for_update(textures[0]).texels_for_update();
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
  const hmd::Camera camera = right->scene().camera.camera(4.0f / 3.0f);
  EyeTarget eye(16, 12);
  right->update(0.0);
  right->render_eye(camera, eye.target(), eye.viewport());
  EXPECT_NEAR(right->head_lamp_intensity(), kVideoTvC1 * (*video)->brightness(), 1e-4f);
}

TEST(VideoTexture, BadBindingsAreErrorsNamingTheSource) {
  auto loop = video_scene();
  ASSERT_NE(loop, nullptr);
  SyntheticVideoSource source;
  FrameLoop* const loops[] = {loop.get()};
  const uint32_t missing[] = {99};
  Result<std::unique_ptr<VideoTexture>> video = VideoTexture::create(source, loops, missing, 64, 48);
  ASSERT_FALSE(video.ok());
  EXPECT_NE(video.error().message.find("/dev/synthetic-video: video-test.json has no texture 99"),
            std::string::npos)
      << video.error().message;
  const uint32_t tv[] = {0};
  video = VideoTexture::create(source, loops, tv, 1, 48);
  ASSERT_FALSE(video.ok());
  EXPECT_NE(video.error().message.find("outside 2..8192"), std::string::npos) << video.error().message;
}

}  // namespace
}  // namespace gazelight::engine::test
