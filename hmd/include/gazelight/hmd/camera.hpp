// A pinhole camera for one eye: pose plus perspective projection, in GL's conventions
// (camera looks down −z, +y up, right-handed world with +y up).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gazelight::hmd {

struct Camera {
  glm::vec3 position{0.0f, 0.0f, 0.0f};
  /// Rotation from camera space to world space.
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
  /// Vertical field of view in degrees.
  float fov_y_deg = 45.0f;
  float aspect = 4.0f / 3.0f;
  float near_plane = 0.1f;
  float far_plane = 1000.0f;

  /// World → camera (eye) space.
  glm::mat4 view_matrix() const;
  /// Camera space → clip space, as gluPerspective.
  glm::mat4 projection_matrix() const;
  /// Unit view direction in world space.
  glm::vec3 direction() const;
  /// Unit up vector in world space.
  glm::vec3 up() const;
};

/// Orientation that looks from `eye` towards `target` with `up` as the approximate up vector.
/// When the view direction is parallel to `up`, world +z is used as up instead.
glm::quat look_at_orientation(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up);

}  // namespace gazelight::hmd
