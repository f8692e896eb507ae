// Moving lights and normals into eye space, as GL does with the modelview matrix.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "gazelight/lighting/types.hpp"

namespace gazelight::lighting {

/// The light as glLight would store it if its position and spot direction were specified while
/// `modelview` was current: position ← modelview · position (w kept, so directional stays
/// directional), spot direction ← upper 3×3 of modelview · direction. Pass the view matrix for a
/// light fixed in the world, view · model for one attached to an object, identity for one attached
/// to the head (camera).
Light light_to_eye(const Light& light, const glm::mat4& modelview);

/// How object-space normals become eye-space normals: n_eye = matrix · n, then optionally made unit
/// length. Built once per object (per modelview).
struct NormalTransform {
  /// Inverse transpose of the modelview's upper 3×3, already multiplied by the GL_RESCALE_NORMAL
  /// factor when that mode is on.
  glm::mat3 matrix{1.0f};
  /// GL_NORMALIZE.
  bool normalize = false;

  /// GL's normal transform for `modelview` in `mode`.
  static NormalTransform from_modelview(const glm::mat4& modelview, NormalMode mode);
};

}  // namespace gazelight::lighting
