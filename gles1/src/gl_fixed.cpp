// The Common profile's fixed-point entry points: 16.16 values converted to float and passed to the
// float entry points. Enumerated values (texture environment modes, filters, fog mode) are passed
// as they are, as GL ES 1.1 says for them.
#include <algorithm>
#include <array>

#include "context.hpp"

namespace gazelight::gles1 {
namespace {

float f(GLfixed x) {
  return static_cast<float>(x) / 65536.0f;
}

GLfixed x_of(float v) {
  const double scaled = static_cast<double>(v) * 65536.0;
  return static_cast<GLfixed>(std::clamp(scaled, -2147483648.0, 2147483647.0));
}

template <size_t N>
std::array<float, N> floats(const GLfixed* p) {
  std::array<float, N> out{};
  if (p != nullptr) {
    for (size_t i = 0; i < N; ++i) out[i] = f(p[i]);
  }
  return out;
}

/// Values a light or material parameter takes: 4 for colours and positions, 3 for directions.
size_t light_values(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
    case GL_LIGHT_MODEL_AMBIENT:
    case GL_FOG_COLOR:
    case GL_TEXTURE_ENV_COLOR:
      return 4;
    case GL_SPOT_DIRECTION:
    case GL_POINT_DISTANCE_ATTENUATION:
      return 3;
    default:
      return 1;
  }
}

}  // namespace
}  // namespace gazelight::gles1

using gazelight::gles1::f;
using gazelight::gles1::floats;
using gazelight::gles1::light_values;
using gazelight::gles1::x_of;

// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glAlphaFuncx(GLenum func, GLfixed ref) {
  glAlphaFunc(func, f(ref));
}
GL_API void GL_APIENTRY glClearColorx(GLfixed r, GLfixed g, GLfixed b, GLfixed a) {
  glClearColor(f(r), f(g), f(b), f(a));
}
GL_API void GL_APIENTRY glClearDepthx(GLfixed depth) {
  glClearDepthf(f(depth));
}
GL_API void GL_APIENTRY glClipPlanex(GLenum plane, const GLfixed* equation) {
  const auto e = floats<4>(equation);
  glClipPlanef(plane, equation != nullptr ? e.data() : nullptr);
}
GL_API void GL_APIENTRY glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a) {
  glColor4f(f(r), f(g), f(b), f(a));
}
GL_API void GL_APIENTRY glDepthRangex(GLfixed n, GLfixed fa) {
  glDepthRangef(f(n), f(fa));
}
GL_API void GL_APIENTRY glFogx(GLenum pname, GLfixed param) {
  glFogf(pname, pname == GL_FOG_MODE ? static_cast<GLfloat>(param) : f(param));
}
GL_API void GL_APIENTRY glFogxv(GLenum pname, const GLfixed* param) {
  if (param == nullptr) return;
  if (pname == GL_FOG_MODE) return glFogf(pname, static_cast<GLfloat>(param[0]));
  const auto v = floats<4>(param);
  glFogfv(pname, v.data());
}
GL_API void GL_APIENTRY glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed fa) {
  glFrustumf(f(l), f(r), f(b), f(t), f(n), f(fa));
}
GL_API void GL_APIENTRY glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed fa) {
  glOrthof(f(l), f(r), f(b), f(t), f(n), f(fa));
}
GL_API void GL_APIENTRY glGetClipPlanex(GLenum plane, GLfixed* equation) {
  std::array<float, 4> e{};
  glGetClipPlanef(plane, e.data());
  if (equation != nullptr) {
    for (size_t i = 0; i < 4; ++i) equation[i] = x_of(e[i]);
  }
}
GL_API void GL_APIENTRY glGetLightxv(GLenum light, GLenum pname, GLfixed* params) {
  std::array<float, 4> v{};
  glGetLightfv(light, pname, v.data());
  if (params != nullptr) {
    for (size_t i = 0; i < light_values(pname); ++i) params[i] = x_of(v[i]);
  }
}
GL_API void GL_APIENTRY glGetMaterialxv(GLenum face, GLenum pname, GLfixed* params) {
  std::array<float, 4> v{};
  glGetMaterialfv(face, pname, v.data());
  if (params != nullptr) {
    for (size_t i = 0; i < light_values(pname); ++i) params[i] = x_of(v[i]);
  }
}
GL_API void GL_APIENTRY glGetTexEnvxv(GLenum target, GLenum pname, GLfixed* params) {
  if (pname == GL_TEXTURE_ENV_COLOR) {
    std::array<float, 4> v{};
    glGetTexEnvfv(target, pname, v.data());
    if (params != nullptr) {
      for (size_t i = 0; i < 4; ++i) params[i] = x_of(v[i]);
    }
    return;
  }
  GLint mode = 0;
  glGetTexEnviv(target, pname, &mode);
  if (params != nullptr) params[0] = mode;
}
GL_API void GL_APIENTRY glGetTexParameterxv(GLenum target, GLenum pname, GLfixed* params) {
  GLint value = 0;
  glGetTexParameteriv(target, pname, &value);
  if (params != nullptr) params[0] = value;
}
GL_API void GL_APIENTRY glLightModelx(GLenum pname, GLfixed param) {
  glLightModelf(pname, f(param));
}
GL_API void GL_APIENTRY glLightModelxv(GLenum pname, const GLfixed* param) {
  const auto v = floats<4>(param);
  glLightModelfv(pname, param != nullptr ? v.data() : nullptr);
}
GL_API void GL_APIENTRY glLightx(GLenum light, GLenum pname, GLfixed param) {
  glLightf(light, pname, f(param));
}
GL_API void GL_APIENTRY glLightxv(GLenum light, GLenum pname, const GLfixed* params) {
  std::array<float, 4> v{};
  if (params != nullptr) {
    for (size_t i = 0; i < light_values(pname); ++i) v[i] = f(params[i]);
  }
  glLightfv(light, pname, params != nullptr ? v.data() : nullptr);
}
GL_API void GL_APIENTRY glLineWidthx(GLfixed width) {
  glLineWidth(f(width));
}
GL_API void GL_APIENTRY glLoadMatrixx(const GLfixed* m) {
  const auto v = floats<16>(m);
  glLoadMatrixf(m != nullptr ? v.data() : nullptr);
}
GL_API void GL_APIENTRY glMaterialx(GLenum face, GLenum pname, GLfixed param) {
  glMaterialf(face, pname, f(param));
}
GL_API void GL_APIENTRY glMaterialxv(GLenum face, GLenum pname, const GLfixed* param) {
  std::array<float, 4> v{};
  if (param != nullptr) {
    for (size_t i = 0; i < light_values(pname); ++i) v[i] = f(param[i]);
  }
  glMaterialfv(face, pname, param != nullptr ? v.data() : nullptr);
}
GL_API void GL_APIENTRY glMultMatrixx(const GLfixed* m) {
  const auto v = floats<16>(m);
  glMultMatrixf(m != nullptr ? v.data() : nullptr);
}
GL_API void GL_APIENTRY glMultiTexCoord4x(GLenum texture, GLfixed s, GLfixed t, GLfixed r, GLfixed q) {
  glMultiTexCoord4f(texture, f(s), f(t), f(r), f(q));
}
GL_API void GL_APIENTRY glNormal3x(GLfixed nx, GLfixed ny, GLfixed nz) {
  glNormal3f(f(nx), f(ny), f(nz));
}
GL_API void GL_APIENTRY glPointParameterx(GLenum pname, GLfixed param) {
  glPointParameterf(pname, f(param));
}
GL_API void GL_APIENTRY glPointParameterxv(GLenum pname, const GLfixed* params) {
  const auto v = floats<3>(params);
  glPointParameterfv(pname, params != nullptr ? v.data() : nullptr);
}
GL_API void GL_APIENTRY glPointSizex(GLfixed size) {
  glPointSize(f(size));
}
GL_API void GL_APIENTRY glPolygonOffsetx(GLfixed factor, GLfixed units) {
  glPolygonOffset(f(factor), f(units));
}
GL_API void GL_APIENTRY glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z) {
  glRotatef(f(angle), f(x), f(y), f(z));
}
GL_API void GL_APIENTRY glSampleCoveragex(GLclampx value, GLboolean invert) {
  glSampleCoverage(f(value), invert);
}
GL_API void GL_APIENTRY glScalex(GLfixed x, GLfixed y, GLfixed z) {
  glScalef(f(x), f(y), f(z));
}
GL_API void GL_APIENTRY glTranslatex(GLfixed x, GLfixed y, GLfixed z) {
  glTranslatef(f(x), f(y), f(z));
}
GL_API void GL_APIENTRY glTexEnvx(GLenum target, GLenum pname, GLfixed param) {
  glTexEnvi(target, pname, param);  // the mode is an enum, passed as it is
}
GL_API void GL_APIENTRY glTexEnvxv(GLenum target, GLenum pname, const GLfixed* params) {
  if (params == nullptr) return;
  if (pname == GL_TEXTURE_ENV_COLOR) {
    const auto v = floats<4>(params);
    return glTexEnvfv(target, pname, v.data());
  }
  glTexEnvi(target, pname, params[0]);
}
GL_API void GL_APIENTRY glTexParameterx(GLenum target, GLenum pname, GLfixed param) {
  glTexParameteri(target, pname, param);  // filters and wraps are enums
}
GL_API void GL_APIENTRY glTexParameterxv(GLenum target, GLenum pname, const GLfixed* params) {
  if (params != nullptr) glTexParameteri(target, pname, params[0]);
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
