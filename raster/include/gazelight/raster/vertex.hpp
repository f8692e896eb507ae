// The rasterizer's input vertex: what the vertex stage (transform and lighting) hands over.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gazelight::raster {

struct ClipVertex {
  /// Position in clip coordinates (after the projection matrix, before the perspective divide).
  glm::vec4 clip{0.0f, 0.0f, 0.0f, 1.0f};
  /// Primary colour, each channel in [0, 1] (values outside are clamped when interpolated).
  glm::vec4 color{1.0f};
  /// Secondary colour (separate specular), used when RenderState::secondary_color is set.
  glm::vec3 secondary{0.0f};
  /// Texture coordinates (s, t).
  glm::vec2 uv{0.0f};
  /// Colours used instead of `color`/`secondary` on back-facing triangles when
  /// RenderState::two_sided is set (GL's LIGHT_MODEL_TWO_SIDE: the back material's result).
  glm::vec4 back_color{1.0f};
  glm::vec3 back_secondary{0.0f};
  /// GL's fog factor f at the vertex, in [0, 1] (1: no fog), used when RenderState::fog is set.
  float fog = 1.0f;
};

}  // namespace gazelight::raster
