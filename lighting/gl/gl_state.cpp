#include "gazelight/lighting/gl_state.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace gazelight::lighting {

void load_gl_light(GLenum id, const Light& light) {
  glEnable(id);
  glLightfv(id, GL_AMBIENT, glm::value_ptr(light.ambient));
  glLightfv(id, GL_DIFFUSE, glm::value_ptr(light.diffuse));
  glLightfv(id, GL_SPECULAR, glm::value_ptr(light.specular));
  glLightfv(id, GL_POSITION, glm::value_ptr(light.position));
  glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(light.spot_direction));
  glLightf(id, GL_SPOT_EXPONENT, light.spot_exponent);
  glLightf(id, GL_SPOT_CUTOFF, light.spot_cutoff);
  glLightf(id, GL_CONSTANT_ATTENUATION, light.constant_attenuation);
  glLightf(id, GL_LINEAR_ATTENUATION, light.linear_attenuation);
  glLightf(id, GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation);
}

void load_gl_material(GLenum face, const MaterialFace& material) {
  glMaterialfv(face, GL_AMBIENT, glm::value_ptr(material.ambient));
  glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(material.diffuse));
  glMaterialfv(face, GL_SPECULAR, glm::value_ptr(material.specular));
  glMaterialfv(face, GL_EMISSION, glm::value_ptr(material.emission));
  glMaterialf(face, GL_SHININESS, material.shininess);
}

void load_gl_light_model(const LightModel& model) {
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(model.ambient));
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, model.local_viewer ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, model.two_side ? GL_TRUE : GL_FALSE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, model.color_control == ColorControl::kSeparateSpecular
                                                  ? GL_SEPARATE_SPECULAR_COLOR
                                                  : GL_SINGLE_COLOR);
}

void load_gl_color_material(const ColorMaterial& color_material) {
  const GLenum face = color_material.faces == Faces::kFront  ? GL_FRONT
                      : color_material.faces == Faces::kBack ? GL_BACK
                                                             : GL_FRONT_AND_BACK;
  GLenum mode = GL_AMBIENT_AND_DIFFUSE;
  switch (color_material.mode) {
    case ColorMaterialMode::kAmbient:
      mode = GL_AMBIENT;
      break;
    case ColorMaterialMode::kDiffuse:
      mode = GL_DIFFUSE;
      break;
    case ColorMaterialMode::kSpecular:
      mode = GL_SPECULAR;
      break;
    case ColorMaterialMode::kEmission:
      mode = GL_EMISSION;
      break;
    case ColorMaterialMode::kAmbientAndDiffuse:
      break;
  }
  glColorMaterial(face, mode);
  if (color_material.enabled) {
    glEnable(GL_COLOR_MATERIAL);
  } else {
    glDisable(GL_COLOR_MATERIAL);
  }
}

void load_gl_lit_surface(const Material& material, const ColorMaterial& color_material,
                         std::span<const glm::vec4> vertex_colors, const glm::vec4& color) {
  glEnable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
  load_gl_material(GL_FRONT, material.front);
  load_gl_material(GL_BACK, material.back);
  load_gl_color_material(color_material);
  if (color_material.enabled && !vertex_colors.empty()) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, vertex_colors.data());
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
    glColor4f(color.r, color.g, color.b, color.a);
  }
}

}  // namespace gazelight::lighting
