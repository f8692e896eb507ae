#include "gazelight/hmd/camera.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace gazelight::hmd {

glm::mat4 Camera::view_matrix() const {
  const glm::mat4 rotation = glm::mat4_cast(glm::conjugate(orientation));
  return rotation * glm::translate(glm::mat4(1.0f), -position);
}

glm::mat4 Camera::projection_matrix() const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_plane, far_plane);
}

glm::vec3 Camera::direction() const {
  return glm::normalize(orientation * glm::vec3(0.0f, 0.0f, -1.0f));
}

glm::vec3 Camera::up() const {
  return glm::normalize(orientation * glm::vec3(0.0f, 1.0f, 0.0f));
}

glm::quat look_at_orientation(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
  const glm::vec3 forward = glm::normalize(target - eye);
  glm::vec3 chosen_up = up;
  if (std::abs(glm::dot(forward, glm::normalize(up))) > 0.9999f) {
    chosen_up = glm::vec3(0.0f, 0.0f, 1.0f);
  }
  // glm::lookAt builds world → camera; its inverse rotation is camera → world.
  const glm::mat4 view = glm::lookAt(eye, target, chosen_up);
  return glm::conjugate(glm::quat_cast(view));
}

}  // namespace gazelight::hmd
