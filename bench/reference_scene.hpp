// The benchmark reference scene: a 64×32 sphere over a 32×32 ground grid (6,144 triangles), with
// per-vertex colours, seen by a perspective camera. The same geometry is drawn by gazelight and by
// Mesa so their times can be compared in one run.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gazelight::bench {

struct ReferenceScene {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec4> colors;
  std::vector<uint32_t> indices;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
};

/// Builds the scene for a target of width × height pixels.
ReferenceScene make_reference_scene(int width, int height);

}  // namespace gazelight::bench
