// Lights, materials and the light model (glLight*, glMaterial*, glLightModel*, their queries) and
// the current colour, normal and texture coordinates. Positions and spot directions are moved to eye
// space with the modelview current at the call, as GL stores them.
#include <glm/mat3x3.hpp>

#include "context.hpp"

namespace gazelight::gles1 {
namespace {

bool light_index(Context& c, GLenum light, size_t& index) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) {
    set_error(c, GL_INVALID_ENUM);
    return false;
  }
  index = light - GL_LIGHT0;
  return true;
}

glm::vec4 vec4_of(const GLfloat* p) {
  return {p[0], p[1], p[2], p[3]};
}

void copy_out(const glm::vec4& v, GLfloat* out) {
  for (int i = 0; i < 4; ++i) out[i] = v[i];
}

/// False (with the error set) when `pname` or its value is refused.
bool set_material(Context& c, lighting::MaterialFace& face, GLenum pname, const GLfloat* p) {
  switch (pname) {
    case GL_AMBIENT:
      face.ambient = vec4_of(p);
      break;
    case GL_DIFFUSE:
      face.diffuse = vec4_of(p);
      break;
    case GL_AMBIENT_AND_DIFFUSE:
      face.ambient = face.diffuse = vec4_of(p);
      break;
    case GL_SPECULAR:
      face.specular = vec4_of(p);
      break;
    case GL_EMISSION:
      face.emission = vec4_of(p);
      break;
    case GL_SHININESS:
      if (p[0] < 0.0f || p[0] > 128.0f) {
        set_error(c, GL_INVALID_VALUE);
        return false;
      }
      face.shininess = p[0];
      break;
    default:
      set_error(c, GL_INVALID_ENUM);
      return false;
  }
  return true;
}

}  // namespace
}  // namespace gazelight::gles1

namespace raster = gazelight::raster;
using gazelight::gles1::Context;
using gazelight::gles1::current;
using gazelight::gles1::set_error;

// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  size_t index = 0;
  if (!gazelight::gles1::light_index(*c, light, index)) return;
  gazelight::lighting::Light& l = c->lights[index].light;
  const glm::mat4& modelview = c->modelview.back();
  switch (pname) {
    case GL_AMBIENT:
      l.ambient = gazelight::gles1::vec4_of(params);
      break;
    case GL_DIFFUSE:
      l.diffuse = gazelight::gles1::vec4_of(params);
      break;
    case GL_SPECULAR:
      l.specular = gazelight::gles1::vec4_of(params);
      break;
    case GL_POSITION:
      l.position = modelview * gazelight::gles1::vec4_of(params);
      break;
    case GL_SPOT_DIRECTION:
      l.spot_direction = glm::mat3(modelview) * glm::vec3(params[0], params[1], params[2]);
      break;
    case GL_SPOT_EXPONENT:
      if (params[0] < 0.0f || params[0] > 128.0f) return set_error(*c, GL_INVALID_VALUE);
      l.spot_exponent = params[0];
      break;
    case GL_SPOT_CUTOFF:
      if ((params[0] < 0.0f || params[0] > 90.0f) && params[0] != 180.0f)
        return set_error(*c, GL_INVALID_VALUE);
      l.spot_cutoff = params[0];
      break;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (params[0] < 0.0f) return set_error(*c, GL_INVALID_VALUE);
      float& term = pname == GL_CONSTANT_ATTENUATION ? l.constant_attenuation
                    : pname == GL_LINEAR_ATTENUATION ? l.linear_attenuation
                                                     : l.quadratic_attenuation;
      term = params[0];
      break;
    }
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  Context* c = current();
  if (c == nullptr) return;
  if (pname != GL_SPOT_EXPONENT && pname != GL_SPOT_CUTOFF && pname != GL_CONSTANT_ATTENUATION &&
      pname != GL_LINEAR_ATTENUATION && pname != GL_QUADRATIC_ATTENUATION) {
    return set_error(*c, GL_INVALID_ENUM);
  }
  glLightfv(light, pname, &param);
}

GL_API void GL_APIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  size_t index = 0;
  if (!gazelight::gles1::light_index(*c, light, index)) return;
  const gazelight::lighting::Light& l = c->lights[index].light;
  switch (pname) {
    case GL_AMBIENT:
      return gazelight::gles1::copy_out(l.ambient, params);
    case GL_DIFFUSE:
      return gazelight::gles1::copy_out(l.diffuse, params);
    case GL_SPECULAR:
      return gazelight::gles1::copy_out(l.specular, params);
    case GL_POSITION:
      return gazelight::gles1::copy_out(l.position, params);
    case GL_SPOT_DIRECTION:
      params[0] = l.spot_direction.x, params[1] = l.spot_direction.y, params[2] = l.spot_direction.z;
      return;
    case GL_SPOT_EXPONENT:
      params[0] = l.spot_exponent;
      return;
    case GL_SPOT_CUTOFF:
      params[0] = l.spot_cutoff;
      return;
    case GL_CONSTANT_ATTENUATION:
      params[0] = l.constant_attenuation;
      return;
    case GL_LINEAR_ATTENUATION:
      params[0] = l.linear_attenuation;
      return;
    case GL_QUADRATIC_ATTENUATION:
      params[0] = l.quadratic_attenuation;
      return;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glLightModelfv(GLenum pname, const GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      c->light_model.ambient = gazelight::gles1::vec4_of(params);
      break;
    case GL_LIGHT_MODEL_TWO_SIDE:
      c->light_model.two_side = params[0] != 0.0f;
      break;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glLightModelf(GLenum pname, GLfloat param) {
  Context* c = current();
  if (c == nullptr) return;
  if (pname != GL_LIGHT_MODEL_TWO_SIDE) return set_error(*c, GL_INVALID_ENUM);
  glLightModelfv(pname, &param);
}

GL_API void GL_APIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (face != GL_FRONT_AND_BACK) return set_error(*c, GL_INVALID_ENUM);  // the only face ES 1.1 takes
  if (gazelight::gles1::set_material(*c, c->material.front, pname, params)) {
    gazelight::gles1::set_material(*c, c->material.back, pname, params);
  }
}

GL_API void GL_APIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  Context* c = current();
  if (c == nullptr) return;
  if (pname != GL_SHININESS) return set_error(*c, GL_INVALID_ENUM);
  glMaterialfv(face, pname, &param);
}

GL_API void GL_APIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (face != GL_FRONT && face != GL_BACK) return set_error(*c, GL_INVALID_ENUM);
  const gazelight::lighting::MaterialFace& m = face == GL_FRONT ? c->material.front : c->material.back;
  switch (pname) {
    case GL_AMBIENT:
      return gazelight::gles1::copy_out(m.ambient, params);
    case GL_DIFFUSE:
      return gazelight::gles1::copy_out(m.diffuse, params);
    case GL_SPECULAR:
      return gazelight::gles1::copy_out(m.specular, params);
    case GL_EMISSION:
      return gazelight::gles1::copy_out(m.emission, params);
    case GL_SHININESS:
      params[0] = m.shininess;
      return;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glColor4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  Context* c = current();
  if (c == nullptr) return;
  c->color = glm::vec4(r, g, b, a);
}

GL_API void GL_APIENTRY glColor4ub(GLubyte r, GLubyte g, GLubyte b, GLubyte a) {
  glColor4f(r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f);
}

GL_API void GL_APIENTRY glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
  Context* c = current();
  if (c == nullptr) return;
  c->normal = glm::vec3(x, y, z);
}

GL_API void GL_APIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) {
  Context* c = current();
  if (c == nullptr) return;
  if (target != GL_TEXTURE0) {
    if (target < GL_TEXTURE0 || target > GL_TEXTURE31) set_error(*c, GL_INVALID_ENUM);
    return;  // units beyond the one this implementation has
  }
  c->tex_coord = glm::vec4(s, t, r, q);
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
