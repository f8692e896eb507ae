// The OpenGL 1.x fixed-function lighting state (GL 2.1 compatibility spec, section 2.14.1), with GL's
// parameter names and default values. Light positions and spot directions here are whatever space the
// caller chose; light_to_eye() (transform.hpp) moves them to eye space as glLight does with the
// modelview current at the time.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gazelight::lighting {

/// One face's material (glMaterial). Colours are not clamped; alpha of the lit colour is diffuse.a.
struct MaterialFace {
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
  /// Specular exponent, GL_SHININESS, in [0, 128].
  float shininess = 0.0f;
};

/// Front and back materials. The back one is used for back-facing vertices under two-sided lighting.
struct Material {
  MaterialFace front;
  MaterialFace back;
};

/// GL_LIGHT_MODEL_COLOR_CONTROL.
enum class ColorControl : uint8_t {
  /// GL_SINGLE_COLOR: specular goes into the primary colour.
  kSingleColor,
  /// GL_SEPARATE_SPECULAR_COLOR: specular goes into the secondary colour, added after texturing.
  kSeparateSpecular,
};

/// glLightModel state.
struct LightModel {
  /// GL_LIGHT_MODEL_AMBIENT (a_cs).
  glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  /// GL_LIGHT_MODEL_LOCAL_VIEWER: half vectors use the direction to the eye instead of (0, 0, 1).
  bool local_viewer = false;
  /// GL_LIGHT_MODEL_TWO_SIDE: back-facing vertices use the back material and the negated normal.
  bool two_side = false;
  ColorControl color_control = ColorControl::kSingleColor;
};

/// One light (glLight). Colours may be negative: such a light subtracts.
struct Light {
  glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 diffuse{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
  /// Homogeneous position; w = 0 is a directional light shining from direction xyz.
  glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};
  glm::vec3 spot_direction{0.0f, 0.0f, -1.0f};
  /// GL_SPOT_EXPONENT in [0, 128].
  float spot_exponent = 0.0f;
  /// GL_SPOT_CUTOFF in degrees, in [0, 90] or exactly 180 (no spot).
  float spot_cutoff = 180.0f;
  float constant_attenuation = 1.0f;
  float linear_attenuation = 0.0f;
  float quadratic_attenuation = 0.0f;

  /// GL's defaults: GL_LIGHT0 is white (diffuse and specular (1,1,1,1)); every other light is black.
  static Light gl_default(bool is_light0) {
    Light light;
    if (is_light0) {
      light.diffuse = glm::vec4(1.0f);
      light.specular = glm::vec4(1.0f);
    }
    return light;
  }
};

/// Which faces GL_COLOR_MATERIAL tracks (glColorMaterial's face).
enum class Faces : uint8_t { kFront, kBack, kFrontAndBack };

/// Which material term(s) the current colour replaces (glColorMaterial's mode).
enum class ColorMaterialMode : uint8_t { kAmbient, kDiffuse, kSpecular, kEmission, kAmbientAndDiffuse };

/// GL_COLOR_MATERIAL: when enabled, each vertex's colour replaces the tracked material term(s).
/// GL's defaults are GL_FRONT_AND_BACK and GL_AMBIENT_AND_DIFFUSE.
struct ColorMaterial {
  bool enabled = false;
  Faces faces = Faces::kFrontAndBack;
  ColorMaterialMode mode = ColorMaterialMode::kAmbientAndDiffuse;
};

/// GL_NORMALIZE / GL_RESCALE_NORMAL. With both enabled in GL, NORMALIZE decides the result.
enum class NormalMode : uint8_t {
  /// Transformed normals are used as they are (GL's default; non-unit normals change the result).
  kAsIs,
  /// GL_RESCALE_NORMAL: scaled by 1/|third row of the inverse modelview| (exact for uniform scale).
  kRescale,
  /// GL_NORMALIZE: transformed normals are made unit length.
  kNormalize,
};

/// Everything but the lights: what glMaterial, glLightModel and glColorMaterial set.
struct SurfaceState {
  LightModel model;
  Material material;
  ColorMaterial color_material;
};

}  // namespace gazelight::lighting
