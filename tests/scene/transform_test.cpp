// Model matrices (scale, rotate x, y, z, translate) and the scene camera.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "gazelight/scene/scene.hpp"
#include "gazelight/scene/transform.hpp"

namespace gazelight::scene {
namespace {

glm::vec3 apply(const Transform& t, const glm::vec3& p) {
  return glm::vec3(t.matrix() * glm::vec4(p, 1.0f));
}

void expect_near(const glm::vec3& actual, const glm::vec3& expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-5f);
  EXPECT_NEAR(actual.y, expected.y, 1e-5f);
  EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

TEST(SceneTransform, DefaultIsIdentity) {
  EXPECT_EQ(Transform{}.matrix(), glm::mat4(1.0f));
}

TEST(SceneTransform, RotationsFollowTheRightHandRule) {
  Transform about_y;
  about_y.rotate_deg = {0, 90, 0};
  expect_near(apply(about_y, {1, 0, 0}), {0, 0, -1});
  Transform about_x;
  about_x.rotate_deg = {90, 0, 0};
  expect_near(apply(about_x, {0, 1, 0}), {0, 0, 1});
  Transform about_z;
  about_z.rotate_deg = {0, 0, 90};
  expect_near(apply(about_z, {1, 0, 0}), {0, 1, 0});
}

TEST(SceneTransform, RotatesAboutXThenYThenZ) {
  Transform t;
  t.rotate_deg = {90, 90, 0};
  // x first: +y → +z; then y: +z → +x. (y first would leave +y at +y, then x would give +z.)
  expect_near(apply(t, {0, 1, 0}), {1, 0, 0});
  t.rotate_deg = {0, 90, 90};
  // y first: +z → +x; then z: +x → +y.
  expect_near(apply(t, {0, 0, 1}), {0, 1, 0});
}

TEST(SceneTransform, ScalesThenRotatesThenTranslates) {
  Transform t;
  t.scale = {2, 3, 4};
  t.rotate_deg = {0, 0, 90};
  t.translate = {10, 20, 30};
  expect_near(apply(t, {1, 0, 0}), {10, 22, 30});
  expect_near(apply(t, {0, 1, 0}), {7, 20, 30});
  expect_near(apply(t, {0, 0, 1}), {10, 20, 34});
}

TEST(SceneTransform, NormalMatrixKeepsNormalsPerpendicular) {
  Transform t;
  t.scale = {1, 4, 1};
  t.rotate_deg = {0, 0, 30};
  // The plane x + y = 0 with normal (1, 1, 0) and a tangent (1, −1, 0) in it.
  const glm::vec3 tangent = glm::vec3(t.matrix() * glm::vec4(1, -1, 0, 0));
  const glm::vec3 normal = normal_matrix(t.matrix()) * glm::vec3(1, 1, 0);
  EXPECT_NEAR(glm::dot(glm::normalize(tangent), glm::normalize(normal)), 0.0f, 1e-6f);
}

TEST(SceneCamera, LooksAtTheTarget) {
  SceneCamera scene_camera;
  scene_camera.position = {3, 4, 5};
  scene_camera.target = {1, 1, -1};
  scene_camera.fov_y_deg = 40;
  scene_camera.near_plane = 0.5f;
  scene_camera.far_plane = 50;
  const hmd::Camera camera = scene_camera.camera(2.0f);
  EXPECT_FLOAT_EQ(camera.aspect, 2.0f);
  EXPECT_FLOAT_EQ(camera.fov_y_deg, 40.0f);
  const glm::mat4 view_projection = camera.projection_matrix() * camera.view_matrix();
  const glm::vec4 target = view_projection * glm::vec4(scene_camera.target, 1.0f);
  EXPECT_NEAR(target.x / target.w, 0.0f, 1e-5f);
  EXPECT_NEAR(target.y / target.w, 0.0f, 1e-5f);
  EXPECT_GT(target.w, 0.0f) << "the target is in front of the camera";
  // World up stays up on screen.
  const glm::vec4 above = view_projection * glm::vec4(scene_camera.target + glm::vec3(0, 1, 0), 1.0f);
  EXPECT_GT(above.y / above.w, 0.0f);
}

}  // namespace
}  // namespace gazelight::scene
