// Geometry helpers shared by the mesh tests (primitives, OBJ loading).
#pragma once

#include <cstddef>

#include <glm/geometric.hpp>

#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene::test {

/// Geometric normal of triangle t from its winding (not normalised; length = twice the area).
inline glm::vec3 face_normal(const Mesh& mesh, size_t t) {
  const glm::vec3& a = mesh.positions[mesh.indices[t * 3]];
  const glm::vec3& b = mesh.positions[mesh.indices[t * 3 + 1]];
  const glm::vec3& c = mesh.positions[mesh.indices[t * 3 + 2]];
  return glm::cross(b - a, c - a);
}

}  // namespace gazelight::scene::test
