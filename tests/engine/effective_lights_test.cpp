// The lights the frame loop (and the Mesa bench) build from scene descriptions.
#include <gtest/gtest.h>

#include "gazelight/engine/effective_lights.hpp"

namespace gazelight::engine {
namespace {

TEST(EffectiveLights, HeadLampIsAnEyeSpaceSpotAlongMinusZWithoutSpecular) {
  scene::HeadLampDesc desc;
  desc.diffuse = {0.4f, 0.3f, 0.2f, 1.0f};
  desc.ambient = {0.1f, 0.05f, 0.02f, 1.0f};
  desc.spot_cutoff_deg = 30.0f;
  desc.spot_exponent = 8.0f;
  const lighting::Light lamp = head_lamp_light(desc);
  EXPECT_EQ(lamp.diffuse, desc.diffuse);
  EXPECT_EQ(lamp.ambient, desc.ambient);
  EXPECT_EQ(lamp.specular, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(lamp.position, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  EXPECT_EQ(lamp.spot_direction, glm::vec3(0.0f, 0.0f, -1.0f));
  EXPECT_EQ(lamp.spot_cutoff, 30.0f);
  EXPECT_EQ(lamp.spot_exponent, 8.0f);
}

TEST(EffectiveLights, HeadLampCutoffOf90DegreesOrMoreIsNoCone) {
  scene::HeadLampDesc desc;
  desc.spot_cutoff_deg = 90.0f;
  EXPECT_EQ(head_lamp_light(desc).spot_cutoff, 180.0f);
  desc.spot_cutoff_deg = 89.5f;
  EXPECT_EQ(head_lamp_light(desc).spot_cutoff, 89.5f);
}

TEST(EffectiveLights, ScalingChangesColoursNotAlphaOrPlacement) {
  lighting::Light base;
  base.ambient = {0.1f, 0.2f, 0.3f, 0.5f};
  base.diffuse = {0.4f, 0.5f, 0.6f, 0.25f};
  base.specular = {1.0f, 0.5f, 0.25f, 1.0f};
  base.position = {1.0f, 2.0f, 3.0f, 1.0f};
  const lighting::Light negative = scaled_light(base, -2.0f);
  EXPECT_EQ(negative.ambient, glm::vec4(-0.2f, -0.4f, -0.6f, 0.5f));
  EXPECT_EQ(negative.diffuse, glm::vec4(-0.8f, -1.0f, -1.2f, 0.25f));
  EXPECT_EQ(negative.specular, glm::vec4(-2.0f, -1.0f, -0.5f, 1.0f));
  EXPECT_EQ(negative.position, base.position);
}

}  // namespace
}  // namespace gazelight::engine
