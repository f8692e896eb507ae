// Fixed-function state: capabilities, clearing, viewport and scissor, depth, blending, culling and
// the small setters, glGetError, glGetString, glFinish/glFlush and glReadPixels.
//
// What the rasterizer does not do is refused the GL way rather than drawn wrongly: enabling point
// or line smoothing is GL_INVALID_ENUM (the capability is unknown here). The
// stencil test and the multisample coverage operations are accepted and change nothing, as GL
// specifies for a surface without stencil or multisample buffers (GL ES 1.1 sections 4.1.3, 4.1.5).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "context.hpp"
#include "gazelight/raster/rasterizer.hpp"

namespace gazelight::gles1 {
namespace {

bool* capability(Context& c, GLenum cap) {
  switch (cap) {
    case GL_DEPTH_TEST:
      return &c.depth_test;
    case GL_CULL_FACE:
      return &c.cull_face;
    case GL_BLEND:
      return &c.blend;
    case GL_SCISSOR_TEST:
      return &c.scissor_test;
    case GL_LIGHTING:
      return &c.lighting;
    case GL_COLOR_MATERIAL:
      return &c.color_material;
    case GL_NORMALIZE:
      return &c.normalize;
    case GL_RESCALE_NORMAL:
      return &c.rescale_normal;
    case GL_TEXTURE_2D:
      return &c.texture_2d;
    case GL_DITHER:
      return &c.dither;
    case GL_MULTISAMPLE:
      return &c.multisample;
    case GL_SAMPLE_ALPHA_TO_ONE:
      return &c.sample_alpha_to_one;
    case GL_ALPHA_TEST:
      return &c.alpha_test;
    case GL_FOG:
      return &c.fog;
    case GL_COLOR_LOGIC_OP:
      return &c.color_logic_op;
    case GL_POLYGON_OFFSET_FILL:
      return &c.polygon_offset_fill;
    case GL_CLIP_PLANE0:
    case GL_CLIP_PLANE0 + 1:
    case GL_CLIP_PLANE0 + 2:
    case GL_CLIP_PLANE0 + 3:
    case GL_CLIP_PLANE0 + 4:
    case GL_CLIP_PLANE0 + 5:
      return &c.clip_plane_enabled[cap - GL_CLIP_PLANE0];
    case GL_STENCIL_TEST:  // no stencil buffer: the test passes (section 4.1.5)
      return &c.stencil_test;
    case GL_SAMPLE_COVERAGE:  // no multisample buffer: skipped (section 4.1.3)
      return &c.sample_coverage;
    case GL_SAMPLE_ALPHA_TO_COVERAGE:
      return &c.sample_alpha_to_coverage;
    default:
      break;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &c.lights[cap - GL_LIGHT0].enabled;
  return nullptr;
}

/// Caps GL ES 1.1 has that stay false here (their only accepted value).
bool unsupported_capability(GLenum cap) {
  switch (cap) {
    case GL_POINT_SMOOTH:
    case GL_LINE_SMOOTH:
      return true;
    default:
      return false;
  }
}

bool valid_depth_func(GLenum f) {
  return f >= GL_NEVER && f <= GL_ALWAYS;
}

/// GL ES 1.1 table 4.1: the source factors (SRC_COLOR and its inverse are destination-only).
bool valid_source_factor(GLenum f) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
    case GL_SRC_ALPHA_SATURATE:
      return true;
    default:
      return false;
  }
}

/// GL ES 1.1 table 4.1: the destination factors.
bool valid_destination_factor(GLenum f) {
  switch (f) {
    case GL_ZERO:
    case GL_ONE:
    case GL_SRC_COLOR:
    case GL_ONE_MINUS_SRC_COLOR:
    case GL_SRC_ALPHA:
    case GL_ONE_MINUS_SRC_ALPHA:
    case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA:
      return true;
    default:
      return false;
  }
}

}  // namespace

/// The surface rectangle of GL window rectangle (x, y, w, h) — GL's origin is the bottom left.
raster::PixelRect surface_rect(const Context& c, GLint x, GLint y, GLsizei w, GLsizei h) {
  const int height = c.draw != nullptr ? c.draw->height() : 0;
  return {x, height - y - h, w, h};
}

uint8_t color_write_mask(const Context& c) {
  return static_cast<uint8_t>(
      (c.color_mask[0] ? raster::kWriteRed : 0) | (c.color_mask[1] ? raster::kWriteGreen : 0) |
      (c.color_mask[2] ? raster::kWriteBlue : 0) | (c.color_mask[3] ? raster::kWriteAlpha : 0));
}

}  // namespace gazelight::gles1

namespace raster = gazelight::raster;
using gazelight::gles1::Context;
using gazelight::gles1::current;
using gazelight::gles1::set_error;

// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glEnable(GLenum cap) {
  Context* c = current();
  if (c == nullptr) return;
  if (bool* flag = gazelight::gles1::capability(*c, cap)) {
    *flag = true;
  } else {
    set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glDisable(GLenum cap) {
  Context* c = current();
  if (c == nullptr) return;
  if (bool* flag = gazelight::gles1::capability(*c, cap)) {
    *flag = false;
  } else if (!gazelight::gles1::unsupported_capability(cap)) {
    set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API GLboolean GL_APIENTRY glIsEnabled(GLenum cap) {
  Context* c = current();
  if (c == nullptr) return GL_FALSE;
  if (bool* flag = gazelight::gles1::capability(*c, cap)) return *flag ? GL_TRUE : GL_FALSE;
  switch (cap) {
    case GL_VERTEX_ARRAY:
      return c->vertex_array.enabled ? GL_TRUE : GL_FALSE;
    case GL_NORMAL_ARRAY:
      return c->normal_array.enabled ? GL_TRUE : GL_FALSE;
    case GL_COLOR_ARRAY:
      return c->color_array.enabled ? GL_TRUE : GL_FALSE;
    case GL_TEXTURE_COORD_ARRAY:
      return c->tex_coord_array.enabled ? GL_TRUE : GL_FALSE;
    case GL_POINT_SIZE_ARRAY_OES:
      return c->point_size_array.enabled ? GL_TRUE : GL_FALSE;
    default:
      break;
  }
  if (!gazelight::gles1::unsupported_capability(cap)) set_error(*c, GL_INVALID_ENUM);
  return GL_FALSE;
}

GL_API void GL_APIENTRY glClearColor(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  Context* c = current();
  if (c == nullptr) return;
  c->clear_color = glm::clamp(glm::vec4(r, g, b, a), 0.0f, 1.0f);
}

GL_API void GL_APIENTRY glClearDepthf(GLfloat d) {
  Context* c = current();
  if (c == nullptr) return;
  c->clear_depth = std::clamp(d, 0.0f, 1.0f);
}

GL_API void GL_APIENTRY glClearStencil(GLint s) {
  Context* c = current();
  if (c == nullptr) return;
  c->clear_stencil = s;
}

GL_API void GL_APIENTRY glClear(GLbitfield mask) {
  Context* c = current();
  if (c == nullptr) return;
  if ((mask & ~static_cast<GLbitfield>(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)) !=
      0) {
    return set_error(*c, GL_INVALID_VALUE);
  }
  if (c->draw == nullptr) return;
  const raster::RenderTarget target{c->draw->color.view(), c->draw->depth.view()};
  raster::PixelRect area{0, 0, c->draw->width(), c->draw->height()};
  if (c->scissor_test) {
    area = raster::intersect(
        area, gazelight::gles1::surface_rect(*c, c->scissor[0], c->scissor[1], c->scissor[2], c->scissor[3]));
  }
  if ((mask & GL_COLOR_BUFFER_BIT) != 0) {
    const auto byte = [](float v) { return static_cast<uint8_t>(std::lround(v * 255.0f)); };
    const raster::Rgba8 color{byte(c->clear_color.r), byte(c->clear_color.g), byte(c->clear_color.b),
                              byte(c->clear_color.a)};
    raster::clear_color_masked(target, color, gazelight::gles1::color_write_mask(*c), &area);
  }
  if ((mask & GL_DEPTH_BUFFER_BIT) != 0 && c->depth_mask) raster::clear_depth(target, c->clear_depth, &area);
}

GL_API void GL_APIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  Context* c = current();
  if (c == nullptr) return;
  if (width < 0 || height < 0) return set_error(*c, GL_INVALID_VALUE);
  c->viewport[0] = x, c->viewport[1] = y;
  c->viewport[2] = std::min<GLsizei>(width, gazelight::gles1::kMaxViewport);
  c->viewport[3] = std::min<GLsizei>(height, gazelight::gles1::kMaxViewport);
  c->viewport_set = true;
}

GL_API void GL_APIENTRY glScissor(GLint x, GLint y, GLsizei width, GLsizei height) {
  Context* c = current();
  if (c == nullptr) return;
  if (width < 0 || height < 0) return set_error(*c, GL_INVALID_VALUE);
  c->scissor[0] = x, c->scissor[1] = y, c->scissor[2] = width, c->scissor[3] = height;
}

GL_API void GL_APIENTRY glDepthFunc(GLenum func) {
  Context* c = current();
  if (c == nullptr) return;
  if (!gazelight::gles1::valid_depth_func(func)) return set_error(*c, GL_INVALID_ENUM);
  c->depth_func = func;
}

GL_API void GL_APIENTRY glDepthMask(GLboolean flag) {
  Context* c = current();
  if (c == nullptr) return;
  c->depth_mask = flag != GL_FALSE;
}

GL_API void GL_APIENTRY glDepthRangef(GLfloat n, GLfloat f) {
  Context* c = current();
  if (c == nullptr) return;
  c->depth_near = std::clamp(n, 0.0f, 1.0f);
  c->depth_far = std::clamp(f, 0.0f, 1.0f);
}

GL_API void GL_APIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) {
  Context* c = current();
  if (c == nullptr) return;
  if (!gazelight::gles1::valid_source_factor(sfactor) ||
      !gazelight::gles1::valid_destination_factor(dfactor)) {
    return set_error(*c, GL_INVALID_ENUM);
  }
  c->blend_src = sfactor;
  c->blend_dst = dfactor;
}

GL_API void GL_APIENTRY glCullFace(GLenum mode) {
  Context* c = current();
  if (c == nullptr) return;
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return set_error(*c, GL_INVALID_ENUM);
  c->cull_mode = mode;
}

GL_API void GL_APIENTRY glFrontFace(GLenum mode) {
  Context* c = current();
  if (c == nullptr) return;
  if (mode != GL_CW && mode != GL_CCW) return set_error(*c, GL_INVALID_ENUM);
  c->front_face = mode;
}

GL_API void GL_APIENTRY glShadeModel(GLenum mode) {
  Context* c = current();
  if (c == nullptr) return;
  if (mode != GL_FLAT && mode != GL_SMOOTH) return set_error(*c, GL_INVALID_ENUM);
  c->shade_model = mode;
}

GL_API void GL_APIENTRY glHint(GLenum target, GLenum mode) {
  Context* c = current();
  if (c == nullptr) return;
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return set_error(*c, GL_INVALID_ENUM);
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT:
      c->hint_perspective = mode;
      break;
    case GL_POINT_SMOOTH_HINT:
      c->hint_point = mode;
      break;
    case GL_LINE_SMOOTH_HINT:
      c->hint_line = mode;
      break;
    case GL_FOG_HINT:
      c->hint_fog = mode;
      break;
    case GL_GENERATE_MIPMAP_HINT:
      c->hint_mipmap = mode;
      break;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glPixelStorei(GLenum pname, GLint param) {
  Context* c = current();
  if (c == nullptr) return;
  if (param != 1 && param != 2 && param != 4 && param != 8) return set_error(*c, GL_INVALID_VALUE);
  if (pname == GL_UNPACK_ALIGNMENT) {
    c->unpack_alignment = param;
  } else if (pname == GL_PACK_ALIGNMENT) {
    c->pack_alignment = param;
  } else {
    set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glAlphaFunc(GLenum func, GLfloat ref) {
  Context* c = current();
  if (c == nullptr) return;
  if (!gazelight::gles1::valid_depth_func(func)) return set_error(*c, GL_INVALID_ENUM);
  c->alpha_func = func;
  c->alpha_ref = std::clamp(ref, 0.0f, 1.0f);
}

GL_API void GL_APIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  Context* c = current();
  if (c == nullptr) return;
  c->color_mask = {r != GL_FALSE, g != GL_FALSE, b != GL_FALSE, a != GL_FALSE};
}

GL_API void GL_APIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  Context* c = current();
  if (c == nullptr) return;
  if (!gazelight::gles1::valid_depth_func(func)) return set_error(*c, GL_INVALID_ENUM);
  c->stencil_func = func;
  c->stencil_ref = ref;
  c->stencil_value_mask = mask;
}

GL_API void GL_APIENTRY glStencilMask(GLuint mask) {
  Context* c = current();
  if (c == nullptr) return;
  c->stencil_writemask = mask;
}

GL_API void GL_APIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  Context* c = current();
  if (c == nullptr) return;
  for (const GLenum op : {fail, zfail, zpass}) {
    if (op != GL_KEEP && op != GL_ZERO && op != GL_REPLACE && op != GL_INCR && op != GL_DECR &&
        op != GL_INVERT) {
      return set_error(*c, GL_INVALID_ENUM);
    }
  }
  c->stencil_fail = fail;
  c->stencil_depth_fail = zfail;
  c->stencil_depth_pass = zpass;
}

GL_API void GL_APIENTRY glLogicOp(GLenum opcode) {
  Context* c = current();
  if (c == nullptr) return;
  if (opcode < GL_CLEAR || opcode > GL_SET) return set_error(*c, GL_INVALID_ENUM);
  c->logic_op = opcode;
}

GL_API void GL_APIENTRY glSampleCoverage(GLfloat value, GLboolean invert) {
  Context* c = current();
  if (c == nullptr) return;
  c->sample_coverage_value = std::clamp(value, 0.0f, 1.0f);
  c->sample_coverage_invert = invert != GL_FALSE;
}

GL_API void GL_APIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  Context* c = current();
  if (c == nullptr) return;
  c->polygon_offset_factor = factor;
  c->polygon_offset_units = units;
}

GL_API void GL_APIENTRY glPointSize(GLfloat size) {
  Context* c = current();
  if (c == nullptr) return;
  if (!(size > 0.0f)) return set_error(*c, GL_INVALID_VALUE);
  c->point_size = size;
}

GL_API void GL_APIENTRY glLineWidth(GLfloat width) {
  Context* c = current();
  if (c == nullptr) return;
  if (!(width > 0.0f)) return set_error(*c, GL_INVALID_VALUE);
  c->line_width = width;
}

GL_API void GL_APIENTRY glPointParameterf(GLenum pname, GLfloat param) {
  Context* c = current();
  if (c == nullptr) return;
  if (param < 0.0f) return set_error(*c, GL_INVALID_VALUE);
  switch (pname) {
    case GL_POINT_SIZE_MIN:
      c->point_size_min = param;
      return;
    case GL_POINT_SIZE_MAX:
      c->point_size_max = param;
      return;
    case GL_POINT_FADE_THRESHOLD_SIZE:
      c->point_fade_threshold = param;
      return;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (pname == GL_POINT_DISTANCE_ATTENUATION) {
    c->point_distance_attenuation = glm::vec3(params[0], params[1], params[2]);
    return;
  }
  glPointParameterf(pname, params[0]);
}

GL_API void GL_APIENTRY glFogf(GLenum pname, GLfloat param) {
  Context* c = current();
  if (c == nullptr) return;
  switch (pname) {
    case GL_FOG_MODE: {
      const auto mode = static_cast<GLenum>(param);
      if (mode != GL_LINEAR && mode != GL_EXP && mode != GL_EXP2) return set_error(*c, GL_INVALID_ENUM);
      c->fog_mode = mode;
      return;
    }
    case GL_FOG_DENSITY:
      if (param < 0.0f) return set_error(*c, GL_INVALID_VALUE);
      c->fog_density = param;
      return;
    case GL_FOG_START:
      c->fog_start = param;
      return;
    case GL_FOG_END:
      c->fog_end = param;
      return;
    default:
      set_error(*c, GL_INVALID_ENUM);
  }
}

GL_API void GL_APIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  Context* c = current();
  if (c == nullptr || params == nullptr) return;
  if (pname == GL_FOG_COLOR) {
    c->fog_color = glm::clamp(glm::vec4(params[0], params[1], params[2], params[3]), 0.0f, 1.0f);
    return;
  }
  glFogf(pname, params[0]);
}

GL_API void GL_APIENTRY glClipPlanef(GLenum plane, const GLfloat* equation) {
  Context* c = current();
  if (c == nullptr) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + 6) return set_error(*c, GL_INVALID_ENUM);
  if (equation == nullptr) return;
  // Stored in eye space, as GL does, with the inverse of the modelview current now.
  const glm::vec4 e(equation[0], equation[1], equation[2], equation[3]);
  c->clip_planes[plane - GL_CLIP_PLANE0] = e * glm::inverse(c->modelview.back());
}

GL_API void GL_APIENTRY glGetClipPlanef(GLenum plane, GLfloat* equation) {
  Context* c = current();
  if (c == nullptr) return;
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + 6) return set_error(*c, GL_INVALID_ENUM);
  if (equation == nullptr) return;
  const glm::vec4& e = c->clip_planes[plane - GL_CLIP_PLANE0];
  for (int i = 0; i < 4; ++i) equation[i] = e[i];
}

GL_API GLenum GL_APIENTRY glGetError() {
  Context* c = current();
  if (c == nullptr) return GL_NO_ERROR;
  const GLenum error = c->error;
  c->error = GL_NO_ERROR;
  return error;
}

GL_API const GLubyte* GL_APIENTRY glGetString(GLenum name) {
  Context* c = current();
  if (c == nullptr) return nullptr;
  const char* text = nullptr;
  switch (name) {
    case GL_VENDOR:
      text = "gazelight";
      break;
    case GL_RENDERER:
      text = "gazelight fixed-point software rasterizer";
      break;
    case GL_VERSION:
      text = "OpenGL ES-CM 1.1";
      break;
    case GL_EXTENSIONS:
      text = "GL_OES_read_format GL_OES_point_size_array";
      break;
    default:
      set_error(*c, GL_INVALID_ENUM);
      return nullptr;
  }
  return reinterpret_cast<const GLubyte*>(text);
}

GL_API void GL_APIENTRY glFinish() {}
GL_API void GL_APIENTRY glFlush() {}

GL_API void GL_APIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                                     GLenum type, void* pixels) {
  Context* c = current();
  if (c == nullptr) return;
  if (width < 0 || height < 0) return set_error(*c, GL_INVALID_VALUE);
  if ((format != GL_RGBA && format != GL_RGB && format != GL_ALPHA && format != GL_LUMINANCE &&
       format != GL_LUMINANCE_ALPHA) ||
      (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT_5_6_5 && type != GL_UNSIGNED_SHORT_4_4_4_4 &&
       type != GL_UNSIGNED_SHORT_5_5_5_1)) {
    return set_error(*c, GL_INVALID_ENUM);
  }
  // The one pair every implementation reads (and GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES names).
  if (format != GL_RGBA || type != GL_UNSIGNED_BYTE) return set_error(*c, GL_INVALID_OPERATION);
  if (c->draw == nullptr || pixels == nullptr) return;
  const int alignment = c->pack_alignment;
  const size_t row_bytes = (static_cast<size_t>(width) * 4 + alignment - 1) / alignment * alignment;
  auto* out = static_cast<uint8_t*>(pixels);
  const int surface_height = c->draw->height();
  for (int row = 0; row < height; ++row) {
    const int gl_y = y + row;
    if (gl_y < 0 || gl_y >= surface_height) continue;  // outside the surface: left as it is
    const int sy = surface_height - 1 - gl_y;
    for (int col = 0; col < width; ++col) {
      const int sx = x + col;
      if (sx < 0 || sx >= c->draw->width()) continue;
      const raster::Rgba8 p = c->draw->color.pixel(sx, sy);
      uint8_t* o = out + static_cast<size_t>(row) * row_bytes + static_cast<size_t>(col) * 4;
      o[0] = p.r, o[1] = p.g, o[2] = p.b, o[3] = p.a;
    }
  }
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
