// A frame with a live video texture (take the newest frame, convert it into the texture, set the
// luminous brightness, render) allocates nothing once running.
#include <gtest/gtest.h>

#include "engine_test_support.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/engine/video_texture.hpp"
#include "video_scene_test_support.hpp"
#include "video_source_test_support.hpp"

namespace gazelight::engine::test {
namespace {

TEST(VideoTextureAllocation, SteadyStateFramesAllocateNothing) {
  ASSERT_TRUE(allocation_counting_available());
  Result<std::unique_ptr<FrameLoop>> loop = make_video_scene();
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  SyntheticVideoSource source;
  FrameLoop* const loops[] = {loop->get()};
  const uint32_t textures[] = {(*loop)->scene().video_textures.at(0).texture};
  Result<std::unique_ptr<VideoTexture>> video = VideoTexture::create(source, loops, textures, 64, 48);
  ASSERT_TRUE(video.ok()) << video.error().message;
  EyeTarget eye(64, 48);
  const hmd::Camera camera = (*loop)->scene().camera.camera(64.0f / 48.0f);
  auto frame = [&](int i) {
    // Every other frame brings a new picture; the others find none, as when the camera is slower.
    if (i % 2 == 0) source.publish(platform::VideoPixelFormat::kYuyv, 64, 48, static_cast<uint32_t>(i));
    (*video)->update();
    (*loop)->update(0.1 * i);
    (*loop)->render_eye(camera, eye.target(), eye.viewport());
  };
  for (int i = 0; i < 6; ++i) frame(i);  // every slot of the triple buffer reaches its size
  const AllocationScope scope;
  for (int i = 6; i < 26; ++i) frame(i);
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ((*video)->frames_shown(), 13u);
}

}  // namespace
}  // namespace gazelight::engine::test
