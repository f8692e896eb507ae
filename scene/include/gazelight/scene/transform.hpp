// An object's placement: scale, then rotation, then translation.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace gazelight::scene {

/// Model matrix M = T · Rz · Ry · Rx · S: the object is scaled, then rotated about the x axis, then
/// about y, then about z (all fixed, parent-space axes, angles in degrees, counter-clockwise looking
/// down the axis towards the origin: the right-hand rule), then translated.
struct Transform {
  glm::vec3 translate{0.0f};
  glm::vec3 rotate_deg{0.0f};
  glm::vec3 scale{1.0f};

  glm::mat4 matrix() const;
};

/// The matrix that transforms normals with `model`: the inverse transpose of its upper 3×3.
glm::mat3 normal_matrix(const glm::mat4& model);

}  // namespace gazelight::scene
