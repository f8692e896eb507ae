// Per-light and per-surface constants precomputed by PreparedLighting::prepare() (batch.hpp) for
// the two kernels. Not meant to be filled in by hand.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gazelight::lighting::detail {

struct FloatLight {
  glm::vec3 ambient{0.0f};
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  /// xyz/w for a positional light; the unit direction towards the light for a directional one.
  glm::vec3 position{0.0f};
  /// unit(direction + (0,0,1)): the half vector of a directional light for an infinite viewer.
  glm::vec3 infinite_half{0.0f};
  /// Unit spot direction.
  glm::vec3 spot_direction{0.0f};
  float cos_cutoff = -1.0f;
  float spot_exponent = 0.0f;
  float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;
  bool positional = false;
  /// Cutoff ≠ 180. Directional lights have a spot term too (the spec's equation, and Mesa): the
  /// light-to-vertex direction is then −position.
  bool spot = false;
  /// Positional with attenuation other than (1, 0, 0).
  bool attenuated = false;
};

/// The fixed-point form of a light (formats in fixed_format.hpp).
struct FixedLight {
  int32_t ambient[3] = {};         // Q.24
  int32_t diffuse[3] = {};         // Q.24
  int32_t specular[3] = {};        // Q.24
  int32_t position[3] = {};        // Q.20, positional lights
  int32_t direction[3] = {};       // Q.30 unit, directional lights
  int32_t infinite_half[3] = {};   // Q.30 unit
  int32_t spot_direction[3] = {};  // Q.30 unit
  int32_t cos_cutoff = 0;          // Q.30
  int64_t spot_exponent = 0;       // Q.24
  int64_t k0 = 0;                  // Q.32
  int64_t k1 = 0, k2 = 0;          // Q.48: quadratic coefficients for large scenes are tiny
  bool positional = false;
  bool spot = false;
  bool attenuated = false;
};

struct FixedFace {
  int32_t ambient[4] = {};   // Q.24
  int32_t diffuse[4] = {};   // Q.24
  int32_t specular[4] = {};  // Q.24
  int32_t emission[4] = {};  // Q.24
  int64_t shininess = 0;     // Q.24
};

struct FixedSurface {
  FixedFace front;
  FixedFace back;
  int32_t model_ambient[3] = {};  // Q.24
};

}  // namespace gazelight::lighting::detail
