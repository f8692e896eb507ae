// The lamp flare: its glare profile, the mesh it builds per eye, and the occlusion taps.
#include <algorithm>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/engine/lamp_flare.hpp"
#include "gazelight/raster/fixed_point.hpp"

namespace gazelight::engine {
namespace {

scene::FlareDesc flare_desc() {
  scene::FlareDesc desc;
  desc.color = glm::vec3(1.0f, 0.5f, 0.25f);
  desc.core_deg = 2.0f;
  desc.radius_deg = 30.0f;
  desc.rays = 4;
  return desc;
}

const glm::mat4 kProjection = glm::perspective(glm::radians(50.0f), 4.0f / 3.0f, 0.5f, 100.0f);

TEST(LampFlare, ProfileIsHalfAtTheCoreAndZeroAtTheRim) {
  const LampFlare flare(flare_desc());
  EXPECT_FLOAT_EQ(flare.profile(0.0f, 3.0f), 3.0f);
  // 1 / (1 + 1) · (1 − (2/30)²)²
  EXPECT_NEAR(flare.profile(2.0f, 1.0f), 0.5f * (1.0f - 4.0f / 900.0f) * (1.0f - 4.0f / 900.0f), 1e-6f);
  EXPECT_FLOAT_EQ(flare.profile(30.0f, 100.0f), 0.0f);
  EXPECT_LT(flare.profile(10.0f, 1.0f), flare.profile(5.0f, 1.0f));
}

TEST(LampFlare, NothingToDrawBehindTheEyeOrWithoutStrength) {
  LampFlare flare(flare_desc());
  EXPECT_FALSE(flare.build(glm::vec3(0.0f, 0.0f, 5.0f), 1.0f, kProjection));
  EXPECT_FALSE(flare.build(glm::vec3(0.0f, 0.0f, 0.0f), 1.0f, kProjection));
  EXPECT_FALSE(flare.build(glm::vec3(0.0f, 0.0f, -5.0f), 0.0f, kProjection));
  EXPECT_TRUE(flare.build(glm::vec3(0.0f, 0.0f, -5.0f), 1.0f, kProjection));
}

/// Vertices of the glow (not the streaks) whose red channel is saturated.
int saturated_glow_vertices(const LampFlare& flare) {
  const size_t glow = 1 + static_cast<size_t>(LampFlare::kRings) * LampFlare::kSegments;
  return static_cast<int>(std::count_if(flare.vertices().begin(), flare.vertices().begin() + glow,
                                        [](const raster::ClipVertex& v) { return v.color.r >= 1.0f; }));
}

TEST(LampFlare, StrongerLampSaturatesAWiderDiscAndColoursStayInRange) {
  LampFlare flare(flare_desc());
  ASSERT_TRUE(flare.build(glm::vec3(1.0f, 2.0f, -20.0f), 1.0f, kProjection));
  const int weak = saturated_glow_vertices(flare);
  EXPECT_EQ(weak, 1) << "strength 1 saturates only the centre";
  ASSERT_TRUE(flare.build(glm::vec3(1.0f, 2.0f, -20.0f), 16.0f, kProjection));
  const int strong = saturated_glow_vertices(flare);
  EXPECT_GE(strong, 1 + 4 * LampFlare::kSegments) << "strength 16 saturates several rings";
  for (const raster::ClipVertex& v : flare.vertices()) {
    EXPECT_GE(v.color.b, 0.0f);
    EXPECT_LE(v.color.r, 1.0f);
    EXPECT_LE(v.color.b, v.color.r) << "the colour's hue is kept below saturation";
  }
  // The centre projects onto the lamp; the rim is radius_deg away from it, seen from the eye.
  const glm::vec4 centre = flare.vertices()[0].clip;
  const glm::vec4 lamp = kProjection * glm::vec4(1.0f, 2.0f, -20.0f, 1.0f);
  EXPECT_NEAR(glm::distance(centre, lamp), 0.0f, 1e-4f);
  EXPECT_EQ(flare.indices().size() % 3, 0u);
  for (const uint32_t index : flare.indices()) EXPECT_LT(index, flare.vertices().size());
}

TEST(LampVisibility, CountsTapsWhereNothingNearerWasDrawn) {
  raster::DepthBuffer depth(40, 30);
  const raster::PixelRect viewport{0, 0, 40, 30};
  const glm::vec4 lamp = kProjection * glm::vec4(0.0f, 0.0f, -20.0f, 1.0f);
  depth.clear(1.0);
  EXPECT_FLOAT_EQ(lamp_visibility(depth.view(), viewport, lamp), 1.0f);
  depth.clear(0.0);
  EXPECT_FLOAT_EQ(lamp_visibility(depth.view(), viewport, lamp), 0.0f);
  // Without depth memory nothing can hide the lamp; behind the eye or off the viewport it is gone.
  EXPECT_FLOAT_EQ(lamp_visibility(raster::DepthView{}, viewport, lamp), 1.0f);
  depth.clear(1.0);
  EXPECT_FLOAT_EQ(lamp_visibility(depth.view(), viewport, kProjection * glm::vec4(0.0f, 0.0f, 5.0f, 1.0f)),
                  0.0f);
  EXPECT_FLOAT_EQ(lamp_visibility(depth.view(), viewport, kProjection * glm::vec4(50.0f, 0.0f, -5.0f, 1.0f)),
                  0.0f);
  // Half hidden: the left half of the buffer is nearer than the lamp → the centre tap is on the
  // boundary; of the five taps the one 2 px left is hidden.
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 19; ++x) depth.view().row(y)[x] = 0;
  }
  EXPECT_FLOAT_EQ(lamp_visibility(depth.view(), viewport, lamp), 0.8f);
}

}  // namespace
}  // namespace gazelight::engine
