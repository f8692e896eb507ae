// A double-precision model of GL 2.1 §2.14.1 written from the equations in docs/lighting.md,
// independent of the library's kernels: the oracle for parts Mesa's feedback cannot check (the
// secondary colour, Mesa's shininess-0 bug) and for hand-computed unit tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include <glm/glm.hpp>

#include "gazelight/lighting/types.hpp"

namespace gazelight::test {

struct ReferenceResult {
  glm::dvec4 primary;
  glm::dvec3 secondary;
};

/// Lights one vertex given in eye space (normal already transformed). `lights` are in eye space.
inline ReferenceResult reference_light(const lighting::SurfaceState& s,
                                       std::span<const lighting::Light> lights, const glm::dvec3& vertex,
                                       glm::dvec3 normal, const glm::dvec4& color, bool back_facing) {
  using namespace lighting;
  const bool back = s.model.two_side && back_facing;
  if (back) normal = -normal;
  const MaterialFace& m = back ? s.material.back : s.material.front;
  glm::dvec4 ambient(m.ambient), diffuse(m.diffuse), specular(m.specular), emission(m.emission);
  const ColorMaterial& cm = s.color_material;
  const bool tracked = cm.enabled && (cm.faces == Faces::kFrontAndBack ||
                                      (back ? cm.faces == Faces::kBack : cm.faces == Faces::kFront));
  if (tracked) {
    if (cm.mode == ColorMaterialMode::kAmbient || cm.mode == ColorMaterialMode::kAmbientAndDiffuse)
      ambient = color;
    if (cm.mode == ColorMaterialMode::kDiffuse || cm.mode == ColorMaterialMode::kAmbientAndDiffuse)
      diffuse = color;
    if (cm.mode == ColorMaterialMode::kSpecular) specular = color;
    if (cm.mode == ColorMaterialMode::kEmission) emission = color;
  }
  const double shininess = m.shininess;
  const auto power = [](double x, double e) { return e == 0.0 ? 1.0 : (x > 0.0 ? std::pow(x, e) : 0.0); };

  glm::dvec3 primary = glm::dvec3(emission) + glm::dvec3(ambient) * glm::dvec3(s.model.ambient);
  glm::dvec3 spec_sum(0.0);
  for (const Light& light : lights) {
    const glm::dvec4 p(light.position);
    glm::dvec3 vp;
    double att = 1.0, spot = 1.0;
    if (p.w != 0.0) {
      const glm::dvec3 offset = glm::dvec3(p) / p.w - vertex;
      const double d = glm::length(offset);
      vp = offset / d;
      att = 1.0 /
            (light.constant_attenuation + light.linear_attenuation * d + light.quadratic_attenuation * d * d);
    } else {
      vp = glm::normalize(glm::dvec3(p));  // directional: no attenuation
    }
    if (light.spot_cutoff != 180.0f) {  // unit(light → vertex) is −VP, for directional lights too
      const double cos_angle = glm::dot(-vp, glm::normalize(glm::dvec3(light.spot_direction)));
      const double cos_cutoff = std::cos(static_cast<double>(light.spot_cutoff) * std::numbers::pi / 180.0);
      // Strict, as Mesa (the spec's ≥ differs only exactly on the cone; see docs/lighting.md).
      spot = cos_angle > static_cast<double>(static_cast<float>(cos_cutoff))
                 ? power(cos_angle, light.spot_exponent)
                 : 0.0;
    }
    const double n_dot_vp = glm::dot(normal, vp);
    const glm::dvec3 eye = s.model.local_viewer ? glm::normalize(-vertex) : glm::dvec3(0, 0, 1);
    const glm::dvec3 h = glm::normalize(vp + eye);
    const double f = n_dot_vp > 0.0 ? 1.0 : 0.0;
    primary += att * spot *
               (glm::dvec3(ambient) * glm::dvec3(light.ambient) +
                std::max(n_dot_vp, 0.0) * glm::dvec3(diffuse) * glm::dvec3(light.diffuse));
    spec_sum += att * spot * f * power(glm::dot(normal, h), shininess) * glm::dvec3(specular) *
                glm::dvec3(light.specular);
  }
  ReferenceResult result;
  const bool separate = s.model.color_control == ColorControl::kSeparateSpecular;
  if (!separate) primary += spec_sum;
  result.primary =
      glm::dvec4(glm::clamp(primary, 0.0, 1.0), std::clamp(static_cast<double>(diffuse.a), 0.0, 1.0));
  result.secondary = separate ? glm::clamp(spec_sum, 0.0, 1.0) : glm::dvec3(0.0);
  return result;
}

/// GL's normal transform in double: inverse transpose of the upper 3×3, then RESCALE or NORMALIZE.
inline glm::dvec3 reference_eye_normal(const glm::mat4& modelview, const glm::vec3& normal,
                                       lighting::NormalMode mode) {
  const glm::dmat3 inverse = glm::inverse(glm::dmat3(glm::dmat4(modelview)));
  glm::dvec3 n = glm::transpose(inverse) * glm::dvec3(normal);
  if (mode == lighting::NormalMode::kRescale) {
    n /= std::sqrt(inverse[0][2] * inverse[0][2] + inverse[1][2] * inverse[1][2] +
                   inverse[2][2] * inverse[2][2]);
  } else if (mode == lighting::NormalMode::kNormalize) {
    n = glm::normalize(n);
  }
  return n;
}

}  // namespace gazelight::test
