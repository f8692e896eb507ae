#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <numbers>

#include "gazelight/hmd/stereo_rig.hpp"

namespace gazelight::hmd {
namespace {

HeadPose turned_head() {
  HeadPose head;
  head.position = {1.0f, 1.7f, -2.0f};
  head.orientation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0.0f, 1.0f, 0.0f)) *
                     glm::angleAxis(glm::radians(-10.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  return head;
}

TEST(StereoRig, EyesAreIpdApartAlongTheHeadsRightAxis) {
  const HmdProfile v8 = find_profile("v8").value();
  const StereoRig rig(v8);
  const HeadPose head = turned_head();
  const Camera left = rig.eye_camera(Eye::kLeft, head);
  const Camera right = rig.eye_camera(Eye::kRight, head);
  const Camera centre = rig.eye_camera(Eye::kCentre, head);
  EXPECT_NEAR(glm::length(right.position - left.position), 0.064f, 1e-6f);
  const glm::vec3 head_right = head.orientation * glm::vec3(1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(glm::dot(glm::normalize(right.position - left.position), head_right), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::length((left.position + right.position) * 0.5f - head.position), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(centre.position - head.position), 0.0f, 1e-6f);
}

TEST(StereoRig, ViewAxesAreParallel) {
  const StereoRig rig(find_profile("5dt-800").value());
  const HeadPose head = turned_head();
  const Camera left = rig.eye_camera(Eye::kLeft, head);
  const Camera right = rig.eye_camera(Eye::kRight, head);
  EXPECT_NEAR(glm::dot(left.direction(), right.direction()), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(left.up(), right.up()), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(left.direction(), head.orientation * glm::vec3(0.0f, 0.0f, -1.0f)), 1.0f, 1e-6f);
}

// A point on the edge of the profile's horizontal (vertical) FOV lands on NDC x = ±1 (y = ±1).
TEST(StereoRig, ProjectionSpansTheProfileFov) {
  for (const HmdProfile& profile : builtin_profiles()) {
    const StereoRig rig(profile);
    const Camera eye = rig.eye_camera(Eye::kLeft, HeadPose{});
    const glm::mat4 projection = eye.projection_matrix();
    const double h = profile.fov.horizontal_deg * std::numbers::pi / 360.0;
    const double v = profile.fov.vertical_deg * std::numbers::pi / 360.0;
    const glm::vec4 edge_x = projection * glm::vec4(static_cast<float>(std::tan(h) * 5.0), 0.0f, -5.0f, 1.0f);
    const glm::vec4 edge_y = projection * glm::vec4(0.0f, static_cast<float>(std::tan(v) * 5.0), -5.0f, 1.0f);
    EXPECT_NEAR(edge_x.x / edge_x.w, 1.0f, 1e-5f) << profile.name;
    EXPECT_NEAR(edge_y.y / edge_y.w, 1.0f, 1e-5f) << profile.name;
  }
}

TEST(StereoRig, IpdComesFromTheProfile) {
  HmdProfile profile = find_profile("v8").value();
  profile.ipd_m = 0.058;
  const StereoRig rig(profile);
  const Camera left = rig.eye_camera(Eye::kLeft, HeadPose{});
  const Camera right = rig.eye_camera(Eye::kRight, HeadPose{});
  EXPECT_NEAR(right.position.x - left.position.x, 0.058f, 1e-6f);
  EXPECT_LT(left.position.x, 0.0f);
}

}  // namespace
}  // namespace gazelight::hmd
