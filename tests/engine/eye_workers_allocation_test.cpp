// Steady-state stereo frames through EyeWorkers allocate nothing, with one thread and with two, also
// when every tile of the right eye is stolen by the left eye's thread (the allocation counter is
// process-wide, so the worker thread's allocations count too), and with foveated or
// display-in-display eyes on the city's levels of detail.
#include <gtest/gtest.h>

#include "engine_test_support.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

enum class EyeKind { kOneView, kFoveated, kDisplayInDisplay };

void expect_no_allocation(const std::string& scene, int threads, bool all_stolen = false,
                          EyeKind kind = EyeKind::kOneView) {
  Result<std::unique_ptr<EyeWorkers>> loaded =
      EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + scene, 64, 48, threads);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EyeWorkers& workers = *loaded.value();
  if (all_stolen) {
    ASSERT_TRUE(workers.set_right_eye_tiles_all_stolen(true).ok());
  }
  if (kind == EyeKind::kFoveated) {
    FoveationSettings settings;
    settings.periphery_divisor = 4;
    ASSERT_TRUE(workers.set_foveation(settings).ok());
  }
  if (kind == EyeKind::kDisplayInDisplay) {
    ASSERT_TRUE(workers.set_display_in_display(DisplayInDisplaySettings{}).ok());
  }
  auto frame = [&](double t) {
    const hmd::Camera camera =
        head_camera(workers.loop(0).head_path().pose(t), workers.loop(0).scene().camera, 64.0f / 48.0f);
    workers.render(t, camera, camera);
  };
  frame(0.0);  // first frame: lighting buffers reach their size
  ASSERT_TRUE(gazelight::allocation_counting_available()) << "this build does not count allocations";
  const gazelight::AllocationScope scope;
  for (int i = 1; i < 20; ++i) frame(0.5 * i);
  EXPECT_EQ(scope.allocations(), 0u) << scene << ", " << threads << " threads";
}

TEST(EyeWorkersAllocation, HelicopterOneThread) {
  expect_no_allocation("helicopter.json", 1);
}
TEST(EyeWorkersAllocation, HelicopterTwoThreads) {
  expect_no_allocation("helicopter.json", 2);
}
TEST(EyeWorkersAllocation, TvRoomTwoThreads) {
  expect_no_allocation("tv-room.json", 2);
}
TEST(EyeWorkersAllocation, HelicopterTwoThreadsRightEyeTilesAllStolen) {
  expect_no_allocation("helicopter.json", 2, true);
}

TEST(EyeWorkersAllocation, CityFoveatedTwoThreads) {
  expect_no_allocation("city.json", 2, false, EyeKind::kFoveated);
}
TEST(EyeWorkersAllocation, CityDisplayInDisplayOneThread) {
  expect_no_allocation("city.json", 1, false, EyeKind::kDisplayInDisplay);
}

}  // namespace
}  // namespace gazelight::engine::test
