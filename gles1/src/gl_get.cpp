// glGetBooleanv, glGetIntegerv, glGetFloatv and glGetFixedv for the state programs query: every
// query is answered once, as floats, and converted per GL's rules (section 6.1.2: booleans are
// non-zero, colours and depth ranges map [0, 1] onto the integer range, other values round).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "context.hpp"

namespace gazelight::gles1 {
namespace {

struct Answer {
  std::array<float, 16> values{};
  int count = 0;
  /// Colours, depth values and normals: [0, 1] (or [−1, 1]) maps to the full integer range.
  bool normalized = false;
  bool valid = false;
};

Answer of(std::initializer_list<float> values, bool normalized = false) {
  Answer a;
  for (float v : values) a.values[static_cast<size_t>(a.count++)] = v;
  a.normalized = normalized;
  a.valid = true;
  return a;
}

Answer matrix(const glm::mat4& m) {
  Answer a;
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row)
      a.values[static_cast<size_t>(col) * 4 + static_cast<size_t>(row)] = m[col][row];
  }
  a.count = 16;
  a.valid = true;
  return a;
}

Answer vec4(const glm::vec4& v, bool normalized) {
  return of({v.x, v.y, v.z, v.w}, normalized);
}

float e(GLenum value) {
  return static_cast<float>(value);
}

Answer query(Context& c, GLenum pname) {
  const auto array_state = [](const ArrayPointer& a, GLenum what) {
    switch (what) {
      case 0:
        return static_cast<float>(a.size);
      case 1:
        return static_cast<float>(a.type);
      default:
        return static_cast<float>(a.stride);
    }
  };
  switch (pname) {
    case GL_MAX_LIGHTS:
      return of({kMaxLights});
    case GL_MAX_CLIP_PLANES:
      return of({6});
    case GL_MAX_MODELVIEW_STACK_DEPTH:
      return of({kMaxModelviewDepth});
    case GL_MAX_PROJECTION_STACK_DEPTH:
      return of({kMaxProjectionDepth});
    case GL_MAX_TEXTURE_STACK_DEPTH:
      return of({kMaxTextureDepth});
    case GL_MAX_TEXTURE_SIZE:
      return of({kMaxTextureSize});
    case GL_MAX_TEXTURE_UNITS:
      return of({1});
    case GL_MAX_VIEWPORT_DIMS:
      return of({kMaxViewport, kMaxViewport});
    case GL_NUM_COMPRESSED_TEXTURE_FORMATS:
      return of({0});
    case GL_COMPRESSED_TEXTURE_FORMATS:
      return Answer{{}, 0, false, true};
    case GL_SUBPIXEL_BITS:
      return of({4});
    case GL_RED_BITS:
    case GL_GREEN_BITS:
    case GL_BLUE_BITS:
    case GL_ALPHA_BITS:
      return of({8});
    case GL_DEPTH_BITS:
      return of({24});
    case GL_STENCIL_BITS:
      return of({0});
    case GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES:
      return of({e(GL_RGBA)});
    case GL_IMPLEMENTATION_COLOR_READ_TYPE_OES:
      return of({e(GL_UNSIGNED_BYTE)});
    case GL_ALIASED_POINT_SIZE_RANGE:
    case GL_ALIASED_LINE_WIDTH_RANGE:
      return of({1, kMaxAliasedSize});
    case GL_SMOOTH_POINT_SIZE_RANGE:  // smoothing is refused
    case GL_SMOOTH_LINE_WIDTH_RANGE:
      return of({1, 1});
    case GL_MATRIX_MODE:
      return of({e(c.matrix_mode)});
    case GL_MODELVIEW_MATRIX:
      return matrix(c.modelview.back());
    case GL_PROJECTION_MATRIX:
      return matrix(c.projection.back());
    case GL_TEXTURE_MATRIX:
      return matrix(c.texture_matrix.back());
    case GL_MODELVIEW_STACK_DEPTH:
      return of({static_cast<float>(c.modelview.size())});
    case GL_PROJECTION_STACK_DEPTH:
      return of({static_cast<float>(c.projection.size())});
    case GL_TEXTURE_STACK_DEPTH:
      return of({static_cast<float>(c.texture_matrix.size())});
    case GL_VIEWPORT:
      return of({static_cast<float>(c.viewport[0]), static_cast<float>(c.viewport[1]),
                 static_cast<float>(c.viewport[2]), static_cast<float>(c.viewport[3])});
    case GL_SCISSOR_BOX:
      return of({static_cast<float>(c.scissor[0]), static_cast<float>(c.scissor[1]),
                 static_cast<float>(c.scissor[2]), static_cast<float>(c.scissor[3])});
    case GL_DEPTH_RANGE:
      return of({c.depth_near, c.depth_far}, true);
    case GL_COLOR_CLEAR_VALUE:
      return vec4(c.clear_color, true);
    case GL_DEPTH_CLEAR_VALUE:
      return of({c.clear_depth}, true);
    case GL_STENCIL_CLEAR_VALUE:
      return of({static_cast<float>(c.clear_stencil)});
    case GL_CURRENT_COLOR:
      return vec4(c.color, true);
    case GL_CURRENT_NORMAL:
      return of({c.normal.x, c.normal.y, c.normal.z}, true);
    case GL_CURRENT_TEXTURE_COORDS:
      return vec4(c.tex_coord, false);
    case GL_DEPTH_FUNC:
      return of({e(c.depth_func)});
    case GL_DEPTH_WRITEMASK:
      return of({c.depth_mask ? 1.0f : 0.0f});
    case GL_CULL_FACE_MODE:
      return of({e(c.cull_mode)});
    case GL_FRONT_FACE:
      return of({e(c.front_face)});
    case GL_SHADE_MODEL:
      return of({e(c.shade_model)});
    case GL_BLEND_SRC:
      return of({e(c.blend_src)});
    case GL_BLEND_DST:
      return of({e(c.blend_dst)});
    case GL_ALPHA_TEST_FUNC:
      return of({e(c.alpha_func)});
    case GL_ALPHA_TEST_REF:
      return of({c.alpha_ref}, true);
    case GL_COLOR_WRITEMASK: {
      auto on = [](bool b) { return b ? 1.0f : 0.0f; };
      return of({on(c.color_mask[0]), on(c.color_mask[1]), on(c.color_mask[2]), on(c.color_mask[3])});
    }
    case GL_UNPACK_ALIGNMENT:
      return of({static_cast<float>(c.unpack_alignment)});
    case GL_PACK_ALIGNMENT:
      return of({static_cast<float>(c.pack_alignment)});
    case GL_POINT_SIZE:
      return of({c.point_size});
    case GL_LINE_WIDTH:
      return of({c.line_width});
    case GL_LIGHT_MODEL_AMBIENT:
      return vec4(c.light_model.ambient, true);
    case GL_LIGHT_MODEL_TWO_SIDE:
      return of({c.light_model.two_side ? 1.0f : 0.0f});
    case GL_FOG_COLOR:
      return vec4(c.fog_color, true);
    case GL_FOG_DENSITY:
      return of({c.fog_density});
    case GL_FOG_START:
      return of({c.fog_start});
    case GL_FOG_END:
      return of({c.fog_end});
    case GL_FOG_MODE:
      return of({e(c.fog_mode)});
    case GL_STENCIL_FUNC:
      return of({e(c.stencil_func)});
    case GL_STENCIL_REF:
      return of({static_cast<float>(c.stencil_ref)});
    case GL_STENCIL_VALUE_MASK:
      return of({static_cast<float>(c.stencil_value_mask)});
    case GL_STENCIL_WRITEMASK:
      return of({static_cast<float>(c.stencil_writemask)});
    case GL_STENCIL_FAIL:
      return of({e(c.stencil_fail)});
    case GL_STENCIL_PASS_DEPTH_FAIL:
      return of({e(c.stencil_depth_fail)});
    case GL_STENCIL_PASS_DEPTH_PASS:
      return of({e(c.stencil_depth_pass)});
    case GL_LOGIC_OP_MODE:
      return of({e(c.logic_op)});
    case GL_SAMPLE_COVERAGE_VALUE:
      return of({c.sample_coverage_value});
    case GL_SAMPLE_COVERAGE_INVERT:
      return of({c.sample_coverage_invert ? 1.0f : 0.0f});
    case GL_SAMPLE_BUFFERS:
    case GL_SAMPLES:
      return of({0});
    case GL_POINT_SIZE_MIN:
      return of({c.point_size_min});
    case GL_POINT_SIZE_MAX:
      return of({c.point_size_max});
    case GL_POINT_FADE_THRESHOLD_SIZE:
      return of({c.point_fade_threshold});
    case GL_POINT_DISTANCE_ATTENUATION:
      return of(
          {c.point_distance_attenuation.x, c.point_distance_attenuation.y, c.point_distance_attenuation.z});
    case GL_POINT_SIZE_ARRAY_TYPE_OES:
      return of({e(c.point_size_array.type)});
    case GL_POINT_SIZE_ARRAY_STRIDE_OES:
      return of({static_cast<float>(c.point_size_array.stride)});
    case GL_POINT_SIZE_ARRAY_BUFFER_BINDING_OES:
      return of({static_cast<float>(c.point_size_array.buffer)});
    case GL_POLYGON_OFFSET_FACTOR:
      return of({c.polygon_offset_factor});
    case GL_POLYGON_OFFSET_UNITS:
      return of({c.polygon_offset_units});
    case GL_TEXTURE_BINDING_2D:
      return of({static_cast<float>(c.bound_texture)});
    case GL_ACTIVE_TEXTURE:
    case GL_CLIENT_ACTIVE_TEXTURE:
      return of({e(GL_TEXTURE0)});
    case GL_ARRAY_BUFFER_BINDING:
      return of({static_cast<float>(c.array_buffer)});
    case GL_ELEMENT_ARRAY_BUFFER_BINDING:
      return of({static_cast<float>(c.element_array_buffer)});
    case GL_VERTEX_ARRAY_SIZE:
      return of({array_state(c.vertex_array, 0)});
    case GL_VERTEX_ARRAY_TYPE:
      return of({array_state(c.vertex_array, 1)});
    case GL_VERTEX_ARRAY_STRIDE:
      return of({array_state(c.vertex_array, 2)});
    case GL_NORMAL_ARRAY_TYPE:
      return of({array_state(c.normal_array, 1)});
    case GL_NORMAL_ARRAY_STRIDE:
      return of({array_state(c.normal_array, 2)});
    case GL_COLOR_ARRAY_SIZE:
      return of({array_state(c.color_array, 0)});
    case GL_COLOR_ARRAY_TYPE:
      return of({array_state(c.color_array, 1)});
    case GL_COLOR_ARRAY_STRIDE:
      return of({array_state(c.color_array, 2)});
    case GL_TEXTURE_COORD_ARRAY_SIZE:
      return of({array_state(c.tex_coord_array, 0)});
    case GL_TEXTURE_COORD_ARRAY_TYPE:
      return of({array_state(c.tex_coord_array, 1)});
    case GL_TEXTURE_COORD_ARRAY_STRIDE:
      return of({array_state(c.tex_coord_array, 2)});
    case GL_VERTEX_ARRAY_BUFFER_BINDING:
      return of({static_cast<float>(c.vertex_array.buffer)});
    case GL_NORMAL_ARRAY_BUFFER_BINDING:
      return of({static_cast<float>(c.normal_array.buffer)});
    case GL_COLOR_ARRAY_BUFFER_BINDING:
      return of({static_cast<float>(c.color_array.buffer)});
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING:
      return of({static_cast<float>(c.tex_coord_array.buffer)});
    case GL_PERSPECTIVE_CORRECTION_HINT:
      return of({e(c.hint_perspective)});
    case GL_POINT_SMOOTH_HINT:
      return of({e(c.hint_point)});
    case GL_LINE_SMOOTH_HINT:
      return of({e(c.hint_line)});
    case GL_FOG_HINT:
      return of({e(c.hint_fog)});
    case GL_GENERATE_MIPMAP_HINT:
      return of({e(c.hint_mipmap)});
    default:
      break;
  }
  // Capabilities and client arrays answer as booleans.
  const GLenum before = c.error;
  const GLboolean enabled = glIsEnabled(pname);
  if (c.error != before) {
    c.error = before;  // glIsEnabled's own error is not this query's
    return {};
  }
  return of({enabled != GL_FALSE ? 1.0f : 0.0f});
}

int32_t to_integer(const Answer& a, float v) {
  if (a.normalized) {
    const double scaled = static_cast<double>(v) * 2147483647.0;
    return static_cast<int32_t>(std::clamp(scaled, -2147483648.0, 2147483647.0));
  }
  return static_cast<int32_t>(std::lround(std::clamp(v, -2147483648.0f, 2147483520.0f)));
}

}  // namespace
}  // namespace gazelight::gles1

namespace raster = gazelight::raster;
using gazelight::gles1::Context;
using gazelight::gles1::current;
using gazelight::gles1::set_error;

// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

GL_API void GL_APIENTRY glGetFloatv(GLenum pname, GLfloat* data) {
  Context* c = current();
  if (c == nullptr) return;
  const gazelight::gles1::Answer a = gazelight::gles1::query(*c, pname);
  if (!a.valid) return set_error(*c, GL_INVALID_ENUM);
  if (data == nullptr) return;
  for (int i = 0; i < a.count; ++i) data[i] = a.values[static_cast<size_t>(i)];
}

GL_API void GL_APIENTRY glGetIntegerv(GLenum pname, GLint* data) {
  Context* c = current();
  if (c == nullptr) return;
  const gazelight::gles1::Answer a = gazelight::gles1::query(*c, pname);
  if (!a.valid) return set_error(*c, GL_INVALID_ENUM);
  if (data == nullptr) return;
  for (int i = 0; i < a.count; ++i)
    data[i] = gazelight::gles1::to_integer(a, a.values[static_cast<size_t>(i)]);
}

GL_API void GL_APIENTRY glGetBooleanv(GLenum pname, GLboolean* data) {
  Context* c = current();
  if (c == nullptr) return;
  const gazelight::gles1::Answer a = gazelight::gles1::query(*c, pname);
  if (!a.valid) return set_error(*c, GL_INVALID_ENUM);
  if (data == nullptr) return;
  for (int i = 0; i < a.count; ++i) data[i] = a.values[static_cast<size_t>(i)] != 0.0f ? GL_TRUE : GL_FALSE;
}

GL_API void GL_APIENTRY glGetFixedv(GLenum pname, GLfixed* data) {
  Context* c = current();
  if (c == nullptr) return;
  const gazelight::gles1::Answer a = gazelight::gles1::query(*c, pname);
  if (!a.valid) return set_error(*c, GL_INVALID_ENUM);
  if (data == nullptr) return;
  for (int i = 0; i < a.count; ++i) {
    const double v = static_cast<double>(a.values[static_cast<size_t>(i)]) * 65536.0;
    data[i] = static_cast<GLfixed>(std::clamp(v, -2147483648.0, 2147483647.0));
  }
}

}  // extern "C"
// NOLINTEND(readability-identifier-naming)
