// The float (reference) lighting kernel: GL 2.1 §2.14.1 per vertex, in single precision.
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "kernels.hpp"

namespace gazelight::lighting::detail {
namespace {

struct FaceTerms {
  glm::vec3 ambient, diffuse, specular, emission;
  float alpha;
  float shininess;
};

FaceTerms face_terms(const SurfaceState& surface, bool back, const glm::vec4& color) {
  const MaterialFace& face = back ? surface.material.back : surface.material.front;
  FaceTerms t{glm::vec3(face.ambient),  glm::vec3(face.diffuse), glm::vec3(face.specular),
              glm::vec3(face.emission), face.diffuse.a,          face.shininess};
  apply_color_material(surface.color_material, back, glm::vec3(color), color.a, t);
  return t;
}

// unit(v), or the zero vector for a zero v (GL leaves that case undefined; the fixed path does the same).
glm::vec3 unit_or_zero(const glm::vec3& v) {
  const float length = glm::length(v);
  return length > 0.0f ? v / length : glm::vec3(0.0f);
}

// max(x, 0)^e with 0^0 = 1.
float power(float x, float exponent) {
  if (exponent == 0.0f) return 1.0f;
  return x > 0.0f ? std::pow(x, exponent) : 0.0f;
}

}  // namespace

void light_float(const PreparedLighting& prepared, const NormalTransform& normals, const VertexBatch& in,
                 const LitBatch& out, size_t n) {
  const SurfaceState& surface = prepared.surface();
  const std::span<const FloatLight> lights = prepared.float_lights();
  const bool separate = surface.model.color_control == ColorControl::kSeparateSpecular;
  const glm::vec3 model_ambient(surface.model.ambient);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 vertex(in.x[i], in.y[i], in.z[i]);
    glm::vec3 normal = normals.matrix * glm::vec3(in.nx[i], in.ny[i], in.nz[i]);
    if (normals.normalize) normal = unit_or_zero(normal);
    const bool back = surface.model.two_side && !in.back_facing.empty() && in.back_facing[i] != 0;
    if (back) normal = -normal;
    const glm::vec4 color =
        surface.color_material.enabled ? glm::vec4(in.r[i], in.g[i], in.b[i], in.a[i]) : glm::vec4(1.0f);
    const FaceTerms face = face_terms(surface, back, color);
    const glm::vec3 to_eye = surface.model.local_viewer ? unit_or_zero(-vertex) : glm::vec3(0, 0, 1);

    // Sums over lights of att·spot·(light colour)·factor; the material multiplies them once after.
    glm::vec3 ambient_sum(0.0f), diffuse_sum(0.0f), specular_sum(0.0f);
    for (const FloatLight& light : lights) {
      glm::vec3 to_light = light.position;
      float scale = 1.0f;
      if (light.positional) {
        const glm::vec3 offset = light.position - vertex;
        const float distance = glm::length(offset);
        to_light = distance > 0.0f ? offset / distance : glm::vec3(0.0f);
        if (light.attenuated) {
          scale = 1.0f / (light.k0 + light.k1 * distance + light.k2 * distance * distance);
        }
      }
      if (light.spot) {  // also for directional lights, as the spec's equation and Mesa do
        const float cos_angle = glm::dot(-to_light, light.spot_direction);
        // Mesa's cone test is strict: a vertex exactly on the cone is outside it.
        scale *= cos_angle > light.cos_cutoff ? power(cos_angle, light.spot_exponent) : 0.0f;
      }
      ambient_sum += scale * light.ambient;
      const float n_dot_l = glm::dot(normal, to_light);
      if (n_dot_l > 0.0f) {
        diffuse_sum += (scale * n_dot_l) * light.diffuse;
        const glm::vec3 half = surface.model.local_viewer ? unit_or_zero(to_light + to_eye)
                               : light.positional         ? unit_or_zero(to_light + glm::vec3(0, 0, 1))
                                                          : light.infinite_half;
        specular_sum += (scale * power(glm::dot(normal, half), face.shininess)) * light.specular;
      }
    }
    glm::vec3 primary =
        face.emission + face.ambient * (model_ambient + ambient_sum) + face.diffuse * diffuse_sum;
    const glm::vec3 specular = face.specular * specular_sum;
    if (!separate) primary += specular;
    primary = glm::clamp(primary, 0.0f, 1.0f);
    out.r[i] = primary.r;
    out.g[i] = primary.g;
    out.b[i] = primary.b;
    out.a[i] = glm::clamp(face.alpha, 0.0f, 1.0f);
    if (!out.sr.empty()) {
      const glm::vec3 secondary = separate ? glm::clamp(specular, 0.0f, 1.0f) : glm::vec3(0.0f);
      out.sr[i] = secondary.r;
      out.sg[i] = secondary.g;
      out.sb[i] = secondary.b;
    }
  }
}

}  // namespace gazelight::lighting::detail
