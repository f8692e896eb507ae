// The state of one OpenGL ES 1.1 context, the current context of the calling thread, and GL's error
// rule (the first error is kept until glGetError() reads it).
#pragma once

#include <GLES/gl.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "gazelight/lighting/batch.hpp"
#include "gazelight/lighting/types.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/texture.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::gles1 {

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxModelviewDepth = 32;
inline constexpr int kMaxProjectionDepth = 2;
inline constexpr int kMaxTextureDepth = 2;
inline constexpr int kMaxTextureSize = 2048;
inline constexpr int kMaxViewport = 4096;

/// A drawable: colour (RGBA8888, row 0 at the top) and depth. Owned by an EGL surface.
struct Surface {
  raster::ColorBuffer color;
  raster::DepthBuffer depth;
  int width() const { return color.width(); }
  int height() const { return color.height(); }
};

struct TextureObject {
  raster::Texture image;  // level 0; row 0 is t = 0, as glTexImage2D gives it
  GLenum format = 0;      // GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA; 0: none yet
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT;
  GLenum wrap_t = GL_REPEAT;
  bool generate_mipmap = false;
  /// Bit k: level k was given by glTexImage2D with the size level 0 implies (a mipmapped filter
  /// needs every level down to 1 × 1, or GL_GENERATE_MIPMAP).
  uint32_t levels_given = 0;
};

struct BufferObject {
  std::vector<uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
};

/// One client-side vertex array (glVertexPointer etc.).
struct ArrayPointer {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
  GLuint buffer = 0;  // GL_ARRAY_BUFFER bound when the pointer was given (then pointer is an offset)
};

struct LightState {
  bool enabled = false;
  lighting::Light light;  // position and spot direction in eye space, as glLight stores them
};

/// What a draw call works in, sized by the context's largest draw so far (a context is current on
/// one thread at a time, so its draws never share it).
/// The largest aliased point size and line width (GL_ALIASED_POINT_SIZE_RANGE and
/// GL_ALIASED_LINE_WIDTH_RANGE end there).
inline constexpr float kMaxAliasedSize = 64.0f;

struct DrawScratch {
  std::vector<float> x, y, z, nx, ny, nz, r, g, b, a;
  std::vector<float> out_r, out_g, out_b, out_a, back_r, back_g, back_b, back_a;
  std::vector<uint8_t> back_facing;
  std::vector<raster::ClipVertex> vertices, flat_vertices;
  std::vector<uint32_t> triangles;
  std::vector<lighting::Light> eye_lights;
  /// The index list glDrawArrays and glDrawElements hand to the pipeline.
  std::vector<uint32_t> indices;
  /// Points and lines: their vertices (relative to the draw's lowest), segments, sizes, triangles.
  std::vector<uint32_t> primitive_vertices, segments;
  std::vector<float> point_sizes;
  std::vector<raster::ClipVertex> quads;
  /// User clip planes in clip coordinates, and the vertices they leave.
  std::vector<glm::vec4> planes_in_clip_space;
  std::vector<raster::ClipVertex> clipped;
};

struct Context {
  GLenum error = GL_NO_ERROR;
  Surface* draw = nullptr;

  GLenum matrix_mode = GL_MODELVIEW;
  std::vector<glm::mat4> modelview{glm::mat4(1.0f)};
  std::vector<glm::mat4> projection{glm::mat4(1.0f)};
  std::vector<glm::mat4> texture_matrix{glm::mat4(1.0f)};

  // Viewport and scissor in GL's window coordinates (origin at the bottom left).
  GLint viewport[4] = {0, 0, 0, 0};
  GLint scissor[4] = {0, 0, 0, 0};
  bool viewport_set = false;
  float depth_near = 0.0f, depth_far = 1.0f;

  glm::vec4 clear_color{0.0f};
  float clear_depth = 1.0f;
  GLint clear_stencil = 0;

  bool depth_test = false, cull_face = false, blend = false, scissor_test = false, lighting = false,
       color_material = false, normalize = false, rescale_normal = false, texture_2d = false, dither = true,
       alpha_test = false, fog = false, polygon_offset_fill = false, stencil_test = false,
       color_logic_op = false, multisample = true, sample_coverage = false, sample_alpha_to_coverage = false,
       sample_alpha_to_one = false, point_smooth = false, line_smooth = false, point_sprite = false;
  std::array<bool, 6> clip_plane_enabled{};
  GLenum depth_func = GL_LESS;
  bool depth_mask = true;
  GLenum cull_mode = GL_BACK;
  GLenum front_face = GL_CCW;
  GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
  GLenum shade_model = GL_SMOOTH;
  // State of refused capabilities, kept for glGet (stencil, logic op, coverage, point parameters).
  GLenum stencil_func = GL_ALWAYS;
  GLint stencil_ref = 0;
  GLuint stencil_value_mask = 0xFFFFFFFFu, stencil_writemask = 0xFFFFFFFFu;
  GLenum stencil_fail = GL_KEEP, stencil_depth_fail = GL_KEEP, stencil_depth_pass = GL_KEEP;
  GLenum logic_op = GL_COPY;
  float sample_coverage_value = 1.0f;
  bool sample_coverage_invert = false;
  float point_size_min = 0.0f, point_size_max = kMaxAliasedSize, point_fade_threshold = 1.0f;
  glm::vec3 point_distance_attenuation{1.0f, 0.0f, 0.0f};
  GLenum alpha_func = GL_ALWAYS;
  float alpha_ref = 0.0f;
  std::array<bool, 4> color_mask{true, true, true, true};
  GLint unpack_alignment = 4, pack_alignment = 4;
  float point_size = 1.0f, line_width = 1.0f;
  float polygon_offset_factor = 0.0f, polygon_offset_units = 0.0f;
  GLenum hint_perspective = GL_DONT_CARE, hint_point = GL_DONT_CARE, hint_line = GL_DONT_CARE,
         hint_fog = GL_DONT_CARE, hint_mipmap = GL_DONT_CARE;
  GLenum fog_mode = GL_EXP;
  float fog_density = 1.0f, fog_start = 0.0f, fog_end = 1.0f;
  glm::vec4 fog_color{0.0f};
  std::array<glm::vec4, 6> clip_planes{};

  // Current vertex attributes.
  glm::vec4 color{1.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec4 tex_coord{0.0f, 0.0f, 0.0f, 1.0f};

  // Lighting.
  std::array<LightState, kMaxLights> lights;
  lighting::LightModel light_model;
  lighting::Material material;

  // Texture environment and objects (name 0 is the default texture).
  GLenum tex_env_mode = GL_MODULATE;
  glm::vec4 tex_env_color{0.0f};
  std::map<GLuint, TextureObject> textures;
  /// Names glGenTextures / glGenBuffers gave out that are not objects yet (GL: a name becomes one
  /// when first bound).
  std::set<GLuint> reserved_textures, reserved_buffers;
  GLuint bound_texture = 0;
  GLuint next_texture_name = 1;

  // Arrays and buffers.
  ArrayPointer vertex_array, normal_array, color_array, tex_coord_array, point_size_array;
  std::map<GLuint, BufferObject> buffers;
  GLuint array_buffer = 0, element_array_buffer = 0;
  GLuint next_buffer_name = 1;

  // Per draw scratch, kept so that a steady stream of draws reuses its memory.
  lighting::PreparedLighting prepared;
  DrawScratch scratch;

  Context();
  /// The matrix stack glMatrixMode selected.
  std::vector<glm::mat4>& current_stack();
  TextureObject& bound() { return textures[bound_texture]; }
};

// What EGL (egl.cpp, its own library) uses to make surfaces and contexts and bind them.
std::unique_ptr<Surface> create_surface(int width, int height);
std::unique_ptr<Context> create_context();
/// Makes `context` current on this thread drawing into `draw` (both may be null). The first time a
/// context is made current with a surface, its viewport and scissor become the surface's size.
void make_current(Context* context, Surface* draw);

/// The calling thread's current context, or null (GL calls then do nothing).
Context* current();
void set_current(Context* context);

/// Records `code` unless an error is already pending (GL keeps the first until glGetError()).
void set_error(Context& context, GLenum code);

/// The draw surface's pixel rectangle (row 0 at the top) of GL window rectangle (x, y, w, h), whose
/// origin is the bottom left.
raster::PixelRect surface_rect(const Context& c, GLint x, GLint y, GLsizei w, GLsizei h);

/// glColorMask's channels as raster::ColorWriteBits.
uint8_t color_write_mask(const Context& c);

}  // namespace gazelight::gles1
