// Steady-state binned frames on several render threads allocate nothing: one eye's FrameLoop with
// tile workers (frame-sequential HMDs), and both eyes through EyeWorkers with tile workers per eye
// (the allocation counter is process-wide, so every worker's allocations count).
#include <gtest/gtest.h>

#include "engine_test_support.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

void expect_loop_allocates_nothing(const std::string& scene, int threads) {
  auto loop = load_shipped(scene);
  ASSERT_NE(loop, nullptr);
  ASSERT_TRUE(loop->set_render_threads(threads).ok());
  EyeTarget eye(160, 120);
  const raster::RenderTarget target = eye.target();
  raster::DrawStats stats;
  auto frame = [&](double t) {
    loop->update(t);
    const hmd::Camera camera = head_camera(loop->head_path().pose(t), loop->scene().camera, 160.0f / 120.0f);
    loop->render_eye(camera, target, eye.viewport(), nullptr, &stats);
  };
  frame(0.0);  // first frame: lighting buffers reach their size
  ASSERT_TRUE(gazelight::allocation_counting_available()) << "this build does not count allocations";
  const gazelight::AllocationScope scope;
  for (int i = 1; i < 12; ++i) frame(0.5 * i);
  EXPECT_EQ(scope.allocations(), 0u) << scene << ", " << threads << " render threads";
  EXPECT_GT(stats.fragments_written, 10000u) << scene << " must actually draw";
}

TEST(TileBinningAllocation, HelicopterOnThreeThreads) {
  expect_loop_allocates_nothing("helicopter.json", 3);
}
TEST(TileBinningAllocation, TvRoomOnTwoThreads) {
  expect_loop_allocates_nothing("tv-room.json", 2);
}

TEST(TileBinningAllocation, EyeWorkersOnFourThreads) {
  Result<std::unique_ptr<EyeWorkers>> loaded =
      EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json", 96, 72, 4);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EyeWorkers& workers = *loaded.value();
  EXPECT_EQ(workers.threads(), 4);
  EXPECT_EQ(workers.loop(0).render_threads(), 2);
  EXPECT_EQ(workers.loop(1).render_threads(), 2);
  auto frame = [&](double t) {
    const hmd::Camera camera =
        head_camera(workers.loop(0).head_path().pose(t), workers.loop(0).scene().camera, 96.0f / 72.0f);
    workers.render(t, camera, camera);
  };
  frame(0.0);
  ASSERT_TRUE(gazelight::allocation_counting_available()) << "this build does not count allocations";
  const gazelight::AllocationScope scope;
  for (int i = 1; i < 12; ++i) frame(0.5 * i);
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace gazelight::engine::test
