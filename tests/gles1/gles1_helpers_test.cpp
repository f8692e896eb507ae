// The helpers a GL ES program uses for an HMD (gazelight/gles1/stereo.h) and for view-dependent GL
// lights (gazelight/gles1/view_dependent.h): the same profile facts and controller results as
// gazelight's own code.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gazelight/gles1/stereo.h"
#include "gazelight/gles1/view_dependent.h"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/lighting/view_dependent.hpp"

namespace {

TEST(Gles1Stereo, V8EyesSideBySideWithTheProfilesFieldAndIpd) {
  gazelight_stereo stereo{};
  ASSERT_EQ(gazelight_stereo_for_hmd("v8", 0.5f, 50.0f, &stereo), 0);
  EXPECT_EQ(stereo.frame_width, 1280);
  EXPECT_EQ(stereo.frame_height, 480);
  EXPECT_EQ(stereo.frame_sequential, 0);
  EXPECT_EQ(stereo.eyes[0].viewport[0], 0);
  EXPECT_EQ(stereo.eyes[1].viewport[0], 640);
  EXPECT_EQ(stereo.eyes[1].viewport[2], 640);
  const gazelight::hmd::HmdProfile v8 = *gazelight::hmd::find_profile("v8");
  // x scale of a symmetric frustum: 1 / tan(h / 2).
  EXPECT_NEAR(stereo.eyes[0].projection[0], 1.0 / std::tan(v8.fov.horizontal_deg * std::numbers::pi / 360.0),
              1e-5);
  EXPECT_NEAR(stereo.eyes[0].projection[5], 1.0 / std::tan(v8.fov.vertical_deg * std::numbers::pi / 360.0),
              1e-5);
  // The left eye is at −IPD/2: the world moves +IPD/2 in its view.
  EXPECT_NEAR(stereo.eyes[0].head_to_eye[12], 0.032f, 1e-6);
  EXPECT_NEAR(stereo.eyes[1].head_to_eye[12], -0.032f, 1e-6);
  gazelight_stereo sequential{};
  ASSERT_EQ(gazelight_stereo_for_hmd("5dt-800", 0.5f, 50.0f, &sequential), 0);
  EXPECT_EQ(sequential.frame_sequential, 1);
  EXPECT_EQ(sequential.eyes[1].viewport[0], 0) << "each eye has the whole frame";
  EXPECT_EQ(gazelight_stereo_for_hmd("nonesuch", 0.5f, 50.0f, &stereo), -1);
  EXPECT_EQ(gazelight_stereo_for_hmd("v8", 0.0f, 50.0f, &stereo), -1);
}

TEST(Gles1ViewDependent, GazeAndBeamIntensitiesAreTheControllers) {
  // The eye at (0, 1.6, 5) looking down −z.
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 1.6f, 5), glm::vec3(0, 1.6f, 0), glm::vec3(0, 1, 0));
  const float* v = glm::value_ptr(view);
  const float ahead[3] = {0.0f, 1.6f, -3.0f};
  const float aside[3] = {6.0f, 1.6f, -3.0f};
  const float down[3] = {0.0f, -1.0f, 0.0f};
  // A point light on the view axis is in the fovea: 1 + gain; one far to the side is less magnified.
  EXPECT_NEAR(gazelight_gaze_light_intensity(v, GAZELIGHT_GAZE_POINT, ahead, down, 2.0f), 3.0f, 1e-5f);
  const float side = gazelight_gaze_light_intensity(v, GAZELIGHT_GAZE_POINT, aside, down, 2.0f);
  EXPECT_GT(side, 1.0f);
  EXPECT_LT(side, 1.5f);
  // The same through the controller loop itself.
  gazelight::lighting::GazeLightSet set;
  set.add(gazelight::lighting::GazeLightKind::kPoint, glm::vec3(6, 1.6f, -3), glm::vec3(0, -1, 0), 2.0f,
          gazelight::lighting::kDefaultDscMin);
  gazelight::lighting::ViewerCamera camera{glm::vec3(0, 1.6f, 5), glm::vec3(0, 0, -1), view, glm::mat4(1.0f)};
  gazelight::lighting::evaluate_gaze_lights(camera, set.inputs(), set.results());
  EXPECT_FLOAT_EQ(side, set.intensity[0]);
  // A beam lamp pointing at the eye glares more than one pointing away.
  const float lamp[3] = {0.0f, 8.0f, -2.0f};
  const glm::vec3 at_eye = glm::normalize(glm::vec3(0, 1.6f, 5) - glm::vec3(0, 8, -2));
  const float towards[3] = {at_eye.x, at_eye.y, at_eye.z};
  const float away[3] = {-at_eye.x, -at_eye.y, -at_eye.z};
  EXPECT_GT(gazelight_beam_lamp_intensity(v, lamp, towards),
            gazelight_beam_lamp_intensity(v, lamp, away) + 1.0f);
  EXPECT_FLOAT_EQ(gazelight_gaze_light_intensity(nullptr, GAZELIGHT_GAZE_POINT, ahead, down, 1.0f), 1.0f);
}

}  // namespace
