// View-dependent level of detail (engine/lod_selection.hpp): levels follow the eccentricity of an
// object's nearest edge and its size on the image, with hysteresis at every bound; a still head
// with tracker jitter changes no level over 300 frames; in the city scene the frame loop draws
// fewer triangles with levels on than off, and objects outside the view are skipped without
// changing the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "engine_test_support.hpp"
#include "gazelight/engine/head_path.hpp"
#include "gazelight/engine/lod_selection.hpp"
#include "gazelight/scene/mesh_levels.hpp"
#include "gazelight/scene/primitives.hpp"

namespace gazelight::engine::test {
namespace {

constexpr float kFocalPx = 400.0f;

// One unit sphere (bounding sphere radius √3 from its box) at (0, 0, −10), with three levels.
scene::Scene one_sphere() {
  scene::Scene scene;
  scene.meshes.push_back(scene::make_sphere({1.0f, 64, 32}));
  scene::build_mesh_levels(scene.meshes[0]);
  scene.objects.emplace_back();
  scene.lod.enabled = true;
  return scene;
}

const glm::mat4 kAt10 = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -10.0f));

// The view of a camera at the origin turned `degrees` to the left of −z.
glm::mat4 turned(float degrees) {
  return glm::inverse(glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0.0f, 1.0f, 0.0f)));
}

int level_turned(LodSelector& selector, float degrees, const glm::mat4& world = kAt10) {
  selector.select(turned(degrees), kFocalPx, std::span<const glm::mat4>(&world, 1));
  return selector.level(0);
}

TEST(LodSelection, EccentricityOfTheNearestEdgeWithHysteresisAtTheBound) {
  scene::Scene scene = one_sphere();
  ASSERT_EQ(scene.meshes[0].levels.size(), 3u);
  scene.lod.radius_px = {4.0f, 2.0f, 1.0f};  // size never decides here
  LodSelector selector(scene);
  // The sphere's edge is asin(√3 / 10) = 9.97° from its centre; the first bound is 10° ± 15 %.
  EXPECT_EQ(level_turned(selector, 0.0f), 0);
  EXPECT_EQ(level_turned(selector, 21.0f), 0) << "edge at 11.0°: past 10° but not past 11.5°";
  EXPECT_EQ(level_turned(selector, 22.0f), 1) << "edge at 12.0°: past 11.5°";
  EXPECT_EQ(level_turned(selector, 19.0f), 1) << "edge at 9.0°: back under 10° but not under 8.5°";
  EXPECT_EQ(level_turned(selector, 18.0f), 0) << "edge at 8.0°: under 8.5°";
  EXPECT_EQ(level_turned(selector, 50.0f), 2) << "edge at 40°: past 25° · 1.15";
  EXPECT_EQ(level_turned(selector, 80.0f), 3);
  EXPECT_EQ(level_turned(selector, 170.0f), 3) << "behind the viewer";
  EXPECT_EQ(level_turned(selector, -19.0f), 1) << "from 3 back to 1: 9° is under 38.25° and 21.25°, not 8.5°";
  EXPECT_EQ(level_turned(selector, -15.0f), 0);
}

TEST(LodSelection, SmallOnTheImageIsCoarseAndTheBiasShiftsEveryChoice) {
  scene::Scene scene = one_sphere();
  LodSelector selector(scene);
  // Radius √3 at 10 m: 69 px, full detail; at 40 m 17 px: below 24 · 0.85 = 20.4, so level 2.
  EXPECT_EQ(level_turned(selector, 0.0f), 0);
  const glm::mat4 far = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -40.0f));
  EXPECT_EQ(level_turned(selector, 0.0f, far), 2);
  // Inside the bounding sphere: always full detail.
  const glm::mat4 around = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  EXPECT_EQ(level_turned(selector, 90.0f, around), 0);

  scene.lod.bias = -1;
  LodSelector finer(scene);
  EXPECT_EQ(level_turned(finer, 80.0f), 2);
  EXPECT_EQ(level_turned(finer, 0.0f), 0) << "clamped at full detail";
  LodSelector off(one_sphere());
  off.set_enabled(false);
  EXPECT_EQ(level_turned(off, 80.0f), 0);
}

TEST(LodSelection, AMeshWithoutLevelsStaysAtFullDetail) {
  scene::Scene scene;
  scene.meshes.push_back(scene::make_box({glm::vec3(1.0f)}));
  scene.objects.emplace_back();
  scene.lod.enabled = true;
  LodSelector selector(scene);
  EXPECT_EQ(level_turned(selector, 80.0f), 0);
}

// A head held still, as a tracker reports it: ±0.3° and ±5 mm of noise around one pose, over
// 300 frames, at five places along the city's street. With the hysteresis no level of its few
// hundred objects changes; without it some flip at their bounds (so the test can tell).
int level_changes_while_still(float hysteresis) {
  auto loop = load_shipped("city.json");
  EXPECT_NE(loop, nullptr);
  if (loop == nullptr) return -1;
  scene::Scene scene = loop->scene();
  scene.lod.hysteresis = hysteresis;
  loop->update(0.0);
  const std::span<const glm::mat4> worlds = loop->graph().worlds().first(scene.objects.size());
  std::mt19937 random(7);
  std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
  int changes = 0;
  for (int place = 0; place < 5; ++place) {
    LodSelector selector(scene);
    // On the pavement, looking down the street and a little across it: objects at every
    // eccentricity and size.
    const glm::mat4 pose =
        glm::translate(glm::mat4(1.0f), glm::vec3(-10.5f, 1.7f, 4.0f - 15.0f * static_cast<float>(place))) *
        glm::rotate(glm::mat4(1.0f), glm::radians(-12.0f - 7.0f * static_cast<float>(place)),
                    glm::vec3(0.0f, 1.0f, 0.0f));
    for (int frame = 0; frame < 300; ++frame) {
      const glm::mat4 jitter =
          glm::translate(glm::mat4(1.0f), 0.005f * glm::vec3(noise(random), noise(random), noise(random))) *
          glm::rotate(glm::mat4(1.0f), glm::radians(0.3f * noise(random)), glm::vec3(0.0f, 1.0f, 0.0f)) *
          glm::rotate(glm::mat4(1.0f), glm::radians(0.3f * noise(random)), glm::vec3(1.0f, 0.0f, 0.0f));
      const LodCounts counts = selector.select(glm::inverse(pose * jitter), kFocalPx, worlds);
      if (frame > 0) changes += static_cast<int>(counts.changed);
      if (frame == 0) {
        EXPECT_GT(counts.at_level[0], 0u);
        EXPECT_GT(counts.at_level[3], 0u) << "the street's far end is coarse";
      }
    }
  }
  return changes;
}

TEST(LodSelection, AStillHeadChangesNoLevelOver300Frames) {
  EXPECT_EQ(level_changes_while_still(0.15f), 0);
  EXPECT_GT(level_changes_while_still(0.0f), 0) << "without hysteresis the jitter flips levels at bounds";
}

TEST(LodSelection, TheCityDrawsFewerTrianglesWithLevelsOn) {
  auto loop = load_shipped("city.json");
  ASSERT_NE(loop, nullptr);
  ASSERT_TRUE(loop->level_of_detail()) << "city.json asks for levels";
  EyeTarget eye(160, 120);
  const raster::RenderTarget target = eye.target();
  const auto frame_triangles = [&] {
    raster::DrawStats stats;
    loop->update(2.0);
    const hmd::Camera camera = head_camera(loop->head_path().pose(2.0), loop->scene().camera, 4.0f / 3.0f);
    loop->render_eye(camera, target, eye.viewport(), nullptr, &stats);
    return stats.triangles_submitted;
  };
  const uint64_t with_levels = frame_triangles();
  const LodCounts counts = loop->last_lod_counts();
  loop->set_level_of_detail(false);
  const uint64_t without = frame_triangles();
  EXPECT_EQ(loop->last_lod_counts().at_level[0], loop->scene().objects.size());
  // Objects outside the view are not drawn either way: this is the objects in view.
  EXPECT_LT(with_levels * 5, without * 4) << with_levels << " vs " << without;
  EXPECT_GT(counts.at_level[1] + counts.at_level[2] + counts.at_level[3], 50u);
}

TEST(LodSelection, ObjectsOutsideTheViewAreSkippedWithTheSameImage) {
  auto loop = load_shipped("city.json");
  ASSERT_NE(loop, nullptr);
  EyeTarget culled(160, 120);
  EyeTarget drawn(160, 120);
  const auto frame = [&](EyeTarget& eye, bool cull) {
    raster::DrawStats stats;
    loop->set_cull_outside_view(cull);
    loop->update(2.0);
    const hmd::Camera camera = head_camera(loop->head_path().pose(2.0), loop->scene().camera, 4.0f / 3.0f);
    loop->render_eye(camera, eye.target(), eye.viewport(), nullptr, &stats);
    return stats;
  };
  const raster::DrawStats with_culling = frame(culled, true);
  const uint32_t outside = loop->last_lod_counts().outside_view;
  const raster::DrawStats without_culling = frame(drawn, false);
  EXPECT_EQ(loop->last_lod_counts().outside_view, 0u);
  // The street behind the viewer: dozens of objects, and their triangles, never reach a pixel.
  EXPECT_GT(outside, 20u);
  EXPECT_LT(with_culling.triangles_submitted, without_culling.triangles_submitted);
  EXPECT_EQ(with_culling.triangles_rasterized, without_culling.triangles_rasterized);
  EXPECT_EQ(with_culling.fragments_written, without_culling.fragments_written);
  EXPECT_GT(with_culling.fragments_written, 0u);
  EXPECT_TRUE(std::ranges::equal(culled.color.bytes(), drawn.color.bytes()));
}

}  // namespace
}  // namespace gazelight::engine::test
