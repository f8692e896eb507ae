// SceneRenderer::render() allocates nothing: every global operator new in this binary is counted.
#include <gtest/gtest.h>

#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"

namespace gazelight::scene {
namespace {

// Renders `frames` frames of a scene with a moving viewer (which re-sorts the blended objects) after
// one warm-up frame (the lighting state sizes its buffers on first use), counting allocations.
void expect_steady_state_allocates_nothing(const std::string& scene_file) {
  Result<Scene> scene = load_scene(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + scene_file);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  raster::ColorBuffer color(160, 120, raster::PixelFormat::kXrgb8888);
  raster::DepthBuffer depth(160, 120);
  SceneRenderer renderer(*scene);
  hmd::Camera camera = scene->camera.camera(160.0f / 120.0f);
  raster::DrawStats stats;
  renderer.render(camera, {color.view(), depth.view()}, &stats);

  ASSERT_TRUE(allocation_counting_available()) << "this build does not count allocations";
  const AllocationScope scope;
  for (int frame = 0; frame < 3; ++frame) {
    camera.position.x += 0.5f;
    renderer.render(camera, {color.view(), depth.view()}, &stats);
  }
  EXPECT_EQ(scope.allocations(), 0u) << scene_file << ": render() allocated";
  EXPECT_GT(stats.fragments_written, 0u) << "the frames drew something";
}

TEST(SceneRendererAllocation, UnlitRenderAllocatesNothing) {
  expect_steady_state_allocates_nothing("demo.json");
}

TEST(SceneRendererAllocation, LitRenderAllocatesNothing) {
  expect_steady_state_allocates_nothing("lit-demo.json");
}

}  // namespace
}  // namespace gazelight::scene
