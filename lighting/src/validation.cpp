#include "gazelight/lighting/validation.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace gazelight::lighting {
namespace {

std::string format_value(float value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

Error make_error(std::string_view label, std::string_view parameter, const std::string& problem) {
  return Error{std::string(label) + ": " + std::string(parameter) + " " + problem};
}

Status check_finite(std::string_view label, std::string_view parameter, const float* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) {
      return make_error(label, parameter, "has a non-finite component (" + format_value(values[i]) + ")");
    }
  }
  return {};
}

Status check_finite(std::string_view label, std::string_view parameter, const glm::vec4& v) {
  return check_finite(label, parameter, &v.x, 4);
}
Status check_finite(std::string_view label, std::string_view parameter, const glm::vec3& v) {
  return check_finite(label, parameter, &v.x, 3);
}
Status check_finite(std::string_view label, std::string_view parameter, float v) {
  if (!std::isfinite(v)) return make_error(label, parameter, "is not finite (" + format_value(v) + ")");
  return {};
}

// Both GL_SHININESS and GL_SPOT_EXPONENT: GL_INVALID_VALUE outside [0, 128].
Status check_exponent(std::string_view label, std::string_view parameter, float v) {
  if (Status finite = check_finite(label, parameter, v); !finite) return finite;
  if (v < 0.0f || v > 128.0f) {
    return make_error(label, parameter, "is " + format_value(v) + ", must be in [0, 128]");
  }
  return {};
}

}  // namespace

Status validate_material_face(const MaterialFace& face, std::string_view label) {
  if (Status s = check_finite(label, "ambient", face.ambient); !s) return s;
  if (Status s = check_finite(label, "diffuse", face.diffuse); !s) return s;
  if (Status s = check_finite(label, "specular", face.specular); !s) return s;
  if (Status s = check_finite(label, "emission", face.emission); !s) return s;
  return check_exponent(label, "shininess", face.shininess);
}

Status validate_light_model(const LightModel& model, std::string_view label) {
  return check_finite(label, "ambient", model.ambient);
}

Status validate_light(const Light& light, std::string_view label) {
  if (Status s = check_finite(label, "ambient", light.ambient); !s) return s;
  if (Status s = check_finite(label, "diffuse", light.diffuse); !s) return s;
  if (Status s = check_finite(label, "specular", light.specular); !s) return s;
  if (Status s = check_finite(label, "position", light.position); !s) return s;
  if (Status s = check_finite(label, "spot_direction", light.spot_direction); !s) return s;
  if (Status s = check_exponent(label, "spot_exponent", light.spot_exponent); !s) return s;
  if (Status s = check_finite(label, "spot_cutoff", light.spot_cutoff); !s) return s;
  if ((light.spot_cutoff < 0.0f || light.spot_cutoff > 90.0f) && light.spot_cutoff != 180.0f) {
    return make_error(label, "spot_cutoff",
                      "is " + format_value(light.spot_cutoff) + ", must be in [0, 90] or exactly 180");
  }
  const struct {
    std::string_view name;
    float value;
  } attenuations[] = {{"constant_attenuation", light.constant_attenuation},
                      {"linear_attenuation", light.linear_attenuation},
                      {"quadratic_attenuation", light.quadratic_attenuation}};
  for (const auto& [name, value] : attenuations) {
    if (Status s = check_finite(label, name, value); !s) return s;
    if (value < 0.0f) return make_error(label, name, "is " + format_value(value) + ", must be ≥ 0");
  }
  const bool positional = light.position.w != 0.0f;
  if (positional && light.constant_attenuation == 0.0f && light.linear_attenuation == 0.0f &&
      light.quadratic_attenuation == 0.0f) {
    return Error{std::string(label) +
                 ": constant_attenuation, linear_attenuation and quadratic_attenuation are all 0 (the "
                 "attenuation 1/0 is infinite)"};
  }
  if (positional) {
    const glm::vec3 p = glm::vec3(light.position) / light.position.w;
    if (Status s = check_finite(label, "position (xyz/w)", p); !s) return s;
  } else if (light.position.x == 0.0f && light.position.y == 0.0f && light.position.z == 0.0f) {
    return Error{std::string(label) + ": position is (0, 0, 0, 0): a directional light needs a direction"};
  }
  if (light.spot_cutoff != 180.0f && light.spot_direction == glm::vec3(0.0f)) {
    return Error{std::string(label) + ": spot_direction is (0, 0, 0) on a spot light"};
  }
  return {};
}

}  // namespace gazelight::lighting
