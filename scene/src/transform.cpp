#include "gazelight/scene/transform.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace gazelight::scene {

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
  m = glm::rotate(m, glm::radians(rotate_deg.z), glm::vec3(0.0f, 0.0f, 1.0f));
  m = glm::rotate(m, glm::radians(rotate_deg.y), glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::rotate(m, glm::radians(rotate_deg.x), glm::vec3(1.0f, 0.0f, 0.0f));
  return glm::scale(m, scale);
}

glm::mat3 normal_matrix(const glm::mat4& model) {
  return glm::inverseTranspose(glm::mat3(model));
}

}  // namespace gazelight::scene
