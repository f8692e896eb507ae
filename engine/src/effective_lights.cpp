#include "gazelight/engine/effective_lights.hpp"

namespace gazelight::engine {

lighting::Light head_lamp_light(const scene::HeadLampDesc& desc) {
  lighting::Light lamp;
  lamp.ambient = desc.ambient;
  lamp.diffuse = desc.diffuse;
  lamp.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  lamp.position = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  lamp.spot_direction = glm::vec3(0.0f, 0.0f, -1.0f);
  lamp.spot_cutoff = desc.spot_cutoff_deg >= 90.0f ? 180.0f : desc.spot_cutoff_deg;
  lamp.spot_exponent = desc.spot_exponent;
  return lamp;
}

lighting::Light scaled_light(const lighting::Light& base, float factor) {
  lighting::Light light = base;
  light.ambient = glm::vec4(glm::vec3(base.ambient) * factor, base.ambient.a);
  light.diffuse = glm::vec4(glm::vec3(base.diffuse) * factor, base.diffuse.a);
  light.specular = glm::vec4(glm::vec3(base.specular) * factor, base.specular.a);
  return light;
}

}  // namespace gazelight::engine
