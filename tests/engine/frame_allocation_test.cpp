// The steady-state frame loop (update + render of both eyes) allocates nothing.
#include <gtest/gtest.h>

#include "engine_test_support.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/engine/foveated_eye.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

void expect_no_allocation(const std::string& scene_name) {
  auto loop = load_shipped(scene_name);
  ASSERT_NE(loop, nullptr);
  EyeTarget eye(64, 48);
  const raster::RenderTarget target = eye.target();
  const raster::PixelRect viewport = eye.viewport();
  FrameTimings timings;
  auto frame = [&](double t) {
    loop->update(t);
    const hmd::Camera camera = head_camera(loop->head_path().pose(t), loop->scene().camera, 64.0f / 48.0f);
    loop->render_eye(camera, target, viewport, &timings);
  };
  frame(0.0);  // first frame: lighting buffers reach their size
  ASSERT_TRUE(gazelight::allocation_counting_available()) << "this build does not count allocations";
  const gazelight::AllocationScope scope;
  for (int i = 1; i < 20; ++i) frame(0.5 * i);
  EXPECT_EQ(scope.allocations(), 0u) << scene_name;
}

TEST(FrameLoopAllocation, HelicopterSteadyStateAllocatesNothing) {
  expect_no_allocation("helicopter.json");
}
TEST(FrameLoopAllocation, TvRoomSteadyStateAllocatesNothing) {
  expect_no_allocation("tv-room.json");
}
TEST(FrameLoopAllocation, CityWithLevelsOfDetailAllocatesNothing) {
  expect_no_allocation("city.json");
}
TEST(FrameLoopAllocation, FoveatedCityAllocatesNothing) {
  auto loop = load_shipped("city.json");
  ASSERT_NE(loop, nullptr);
  EyeTarget eye(64, 48, raster::PixelFormat::kXrgb8888);
  Result<std::unique_ptr<FoveatedEye>> foveated =
      FoveatedEye::create(64, 48, raster::PixelFormat::kXrgb8888, FoveationSettings{});
  ASSERT_TRUE(foveated) << foveated.error().message;
  const raster::RenderTarget target = eye.target();
  auto frame = [&](double t) {
    loop->update(t);
    const hmd::Camera camera = head_camera(loop->head_path().pose(t), loop->scene().camera, 64.0f / 48.0f);
    (*foveated)->render(*loop, camera, target, eye.viewport());
  };
  frame(0.0);
  ASSERT_TRUE(gazelight::allocation_counting_available()) << "this build does not count allocations";
  const gazelight::AllocationScope scope;
  for (int i = 1; i < 20; ++i) frame(0.5 * i);
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace gazelight::engine::test
