// PreparedLighting::prepare(): validation and the per-light constants of both paths.
#include <bit>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "fixed_math.hpp"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/lighting/fixed_format.hpp"
#include "gazelight/lighting/validation.hpp"

namespace gazelight::lighting {
namespace {

// Float → fixed exactly as the kernel converts per-vertex inputs, saturated to ±limit.
int64_t to_fixed(float value, int frac_bits, int64_t limit) {
  return fixed::saturate(fixed::from_float_bits(std::bit_cast<uint32_t>(value), frac_bits), limit);
}
int32_t to_q24(float value) {
  return static_cast<int32_t>(to_fixed(value, fixed::kColorFracBits, INT32_MAX));
}
int32_t to_q30_unit(float value) {
  return static_cast<int32_t>(to_fixed(value, 30, fixed::kOneQ30));
}

void to_q24(const glm::vec4& v, int32_t out[], int count) {
  for (int i = 0; i < count; ++i) out[i] = to_q24(v[i]);
}
void to_q30_unit(const glm::vec3& v, int32_t out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = to_q30_unit(v[i]);
}

detail::FixedFace to_fixed_face(const MaterialFace& face) {
  detail::FixedFace fixed_face;
  to_q24(face.ambient, fixed_face.ambient, 4);
  to_q24(face.diffuse, fixed_face.diffuse, 4);
  to_q24(face.specular, fixed_face.specular, 4);
  to_q24(face.emission, fixed_face.emission, 4);
  fixed_face.shininess = to_fixed(face.shininess, fixed::kColorFracBits, INT64_MAX);
  return fixed_face;
}

detail::FloatLight prepare_float_light(const Light& light) {
  detail::FloatLight out;
  out.ambient = glm::vec3(light.ambient);
  out.diffuse = glm::vec3(light.diffuse);
  out.specular = glm::vec3(light.specular);
  out.positional = light.position.w != 0.0f;
  if (out.positional) {
    out.position = glm::vec3(light.position) / light.position.w;
    out.attenuated = light.constant_attenuation != 1.0f || light.linear_attenuation != 0.0f ||
                     light.quadratic_attenuation != 0.0f;
  } else {
    out.position = glm::normalize(glm::vec3(light.position));
    const glm::vec3 half = out.position + glm::vec3(0.0f, 0.0f, 1.0f);  // zero for a light from −z
    out.infinite_half = glm::length(half) > 0.0f ? glm::normalize(half) : glm::vec3(0.0f);
  }
  out.spot = light.spot_cutoff != 180.0f;
  out.k0 = light.constant_attenuation;
  out.k1 = light.linear_attenuation;
  out.k2 = light.quadratic_attenuation;
  if (out.spot) {
    out.spot_direction = glm::normalize(light.spot_direction);
    out.spot_exponent = light.spot_exponent;
    // In double, as Mesa does (cos 90° is then a tiny positive number, not −4e-8).
    out.cos_cutoff =
        static_cast<float>(std::cos(static_cast<double>(light.spot_cutoff) * std::numbers::pi / 180.0));
  }
  return out;
}

detail::FixedLight prepare_fixed_light(const detail::FloatLight& light, const Light& source) {
  detail::FixedLight out;
  to_q24(glm::vec4(light.ambient, 0.0f), out.ambient, 3);
  to_q24(glm::vec4(light.diffuse, 0.0f), out.diffuse, 3);
  to_q24(glm::vec4(light.specular, 0.0f), out.specular, 3);
  out.positional = light.positional;
  out.spot = light.spot;
  out.attenuated = light.attenuated;
  if (light.positional) {
    for (int i = 0; i < 3; ++i) {
      out.position[i] =
          static_cast<int32_t>(to_fixed(light.position[i], fixed::kPositionFracBits, INT32_MAX));
    }
  } else {
    to_q30_unit(light.position, out.direction);
    to_q30_unit(light.infinite_half, out.infinite_half);
  }
  // Saturate at 2^10 (kMaxAttenuationCoefficient) in every format.
  out.k0 = to_fixed(source.constant_attenuation, 32, int64_t{1} << 42);
  out.k1 = to_fixed(source.linear_attenuation, 48, int64_t{1} << 58);
  out.k2 = to_fixed(source.quadratic_attenuation, 48, int64_t{1} << 58);
  if (light.spot) {
    to_q30_unit(light.spot_direction, out.spot_direction);
    out.spot_exponent = to_fixed(light.spot_exponent, fixed::kColorFracBits, INT64_MAX);
    out.cos_cutoff = static_cast<int32_t>(std::lround(
        std::cos(static_cast<double>(source.spot_cutoff) * std::numbers::pi / 180.0) * 1073741824.0));
  }
  return out;
}

}  // namespace

void PreparedLighting::reserve(size_t lights) {
  float_lights_.reserve(lights);
  fixed_lights_.reserve(lights);
}

Status PreparedLighting::prepare(const SurfaceState& surface, std::span<const Light> eye_lights) {
  if (Status s = validate_light_model(surface.model, "light model"); !s) return s;
  if (Status s = validate_material_face(surface.material.front, "material front"); !s) return s;
  if (Status s = validate_material_face(surface.material.back, "material back"); !s) return s;
  for (size_t i = 0; i < eye_lights.size(); ++i) {
    if (Status s = validate_light(eye_lights[i], "light " + std::to_string(i)); !s) return s;
  }
  surface_ = surface;
  float_lights_.clear();
  fixed_lights_.clear();
  for (const Light& light : eye_lights) {
    float_lights_.push_back(prepare_float_light(light));
    fixed_lights_.push_back(prepare_fixed_light(float_lights_.back(), light));
  }
  fixed_surface_.front = to_fixed_face(surface.material.front);
  fixed_surface_.back = to_fixed_face(surface.material.back);
  to_q24(surface.model.ambient, fixed_surface_.model_ambient, 3);
  return {};
}

}  // namespace gazelight::lighting
