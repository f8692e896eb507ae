#include "vertex_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/mat3x3.hpp>

#include "gazelight/lighting/transform.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "point_line_quads.hpp"
#include "user_clip_planes.hpp"

namespace gazelight::gles1 {
namespace {

raster::DepthFunc depth_func(GLenum f) {
  switch (f) {  // GL's order (NEVER, LESS, EQUAL, LEQUAL, …) is not the rasterizer's
    case GL_NEVER:
      return raster::DepthFunc::kNever;
    case GL_LESS:
      return raster::DepthFunc::kLess;
    case GL_EQUAL:
      return raster::DepthFunc::kEqual;
    case GL_LEQUAL:
      return raster::DepthFunc::kLequal;
    case GL_GREATER:
      return raster::DepthFunc::kGreater;
    case GL_NOTEQUAL:
      return raster::DepthFunc::kNotequal;
    case GL_GEQUAL:
      return raster::DepthFunc::kGequal;
    default:
      return raster::DepthFunc::kAlways;
  }
}

raster::BlendFactor blend_factor(GLenum f) {
  switch (f) {
    case GL_ZERO:
      return raster::BlendFactor::kZero;
    case GL_SRC_COLOR:
      return raster::BlendFactor::kSrcColor;
    case GL_ONE_MINUS_SRC_COLOR:
      return raster::BlendFactor::kOneMinusSrcColor;
    case GL_DST_COLOR:
      return raster::BlendFactor::kDstColor;
    case GL_ONE_MINUS_DST_COLOR:
      return raster::BlendFactor::kOneMinusDstColor;
    case GL_SRC_ALPHA:
      return raster::BlendFactor::kSrcAlpha;
    case GL_ONE_MINUS_SRC_ALPHA:
      return raster::BlendFactor::kOneMinusSrcAlpha;
    case GL_DST_ALPHA:
      return raster::BlendFactor::kDstAlpha;
    case GL_ONE_MINUS_DST_ALPHA:
      return raster::BlendFactor::kOneMinusDstAlpha;
    case GL_SRC_ALPHA_SATURATE:
      return raster::BlendFactor::kSrcAlphaSaturate;
    default:
      return raster::BlendFactor::kOne;
  }
}

/// GL ES 1.1's fog factor (section 3.8) at eye distance `distance`, clamped to [0, 1].
float fog_factor(const Context& c, float distance) {
  float f = 1.0f;
  switch (c.fog_mode) {
    case GL_LINEAR:
      f = c.fog_end != c.fog_start ? (c.fog_end - distance) / (c.fog_end - c.fog_start) : 1.0f;
      break;
    case GL_EXP:
      f = std::exp(-c.fog_density * distance);
      break;
    default: {  // GL_EXP2
      const float d = c.fog_density * distance;
      f = std::exp(-d * d);
      break;
    }
  }
  return std::clamp(f, 0.0f, 1.0f);
}

/// The blend mode of glBlendFunc's factors: the three pairs the block fill has kernels for by their
/// own modes, every other pair as factors.
void set_blending(const Context& c, raster::RenderState& state) {
  state.blend = raster::BlendMode::kOff;
  if (!c.blend || (c.blend_src == GL_ONE && c.blend_dst == GL_ZERO)) return;
  if (c.blend_src == GL_SRC_ALPHA && c.blend_dst == GL_ONE_MINUS_SRC_ALPHA) {
    state.blend = raster::BlendMode::kAlpha;
  } else if (c.blend_src == GL_ONE && c.blend_dst == GL_ONE) {
    state.blend = raster::BlendMode::kAdditive;
  } else {
    state.blend = raster::BlendMode::kFactors;
    state.blend_source = blend_factor(c.blend_src);
    state.blend_destination = blend_factor(c.blend_dst);
  }
}

/// Triangles of `mode` over positions 0 … count − 1 of the index list, each as (a, b, provoking).
void assemble(GLenum mode, size_t count, std::vector<uint32_t>& out) {
  out.clear();
  const auto add = [&](size_t a, size_t b, size_t c) {
    out.push_back(static_cast<uint32_t>(a));
    out.push_back(static_cast<uint32_t>(b));
    out.push_back(static_cast<uint32_t>(c));
  };
  if (mode == GL_TRIANGLES) {
    for (size_t i = 0; i + 2 < count; i += 3) add(i, i + 1, i + 2);
  } else if (mode == GL_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < count; ++i) {
      if (i % 2 == 0) {
        add(i, i + 1, i + 2);
      } else {
        add(i + 1, i, i + 2);  // keeps the strip's winding
      }
    }
  } else if (mode == GL_TRIANGLE_FAN) {
    for (size_t i = 1; i + 1 < count; ++i) add(0, i, i + 1);
  }
}

bool texture_complete(const TextureObject& t) {
  if (t.format == 0 || t.image.empty()) return false;
  const bool mipmapped = t.min_filter != GL_NEAREST && t.min_filter != GL_LINEAR;
  if (!mipmapped || t.generate_mipmap) return true;
  // Every level from 0 down to 1 × 1 given (GL ES 1.1 section 3.7.10).
  int levels = 1;
  for (int size = std::max(t.image.width(), t.image.height()); size > 1; size /= 2) ++levels;
  const uint32_t all = levels >= 32 ? 0xFFFFFFFFu : (1u << levels) - 1u;
  return (t.levels_given & all) == all;
}

/// The rasterizer's environment giving GL's result for a texture of base format `format`
/// (GL ES 1.1 table 3.15, with texels stored as gl_texture.cpp says).
raster::TexEnv tex_env(GLenum mode, GLenum format) {
  if (mode == GL_MODULATE) return raster::TexEnv::kModulate;
  if (mode == GL_DECAL) return raster::TexEnv::kDecal;
  // ADD and BLEND of an ALPHA texture leave the colour alone and multiply alpha: MODULATE of its
  // white texels. For the other formats the stored texel gives GL's result (L as (L, L, L), an
  // opaque alpha for RGB and L).
  if (mode == GL_ADD) return format == GL_ALPHA ? raster::TexEnv::kModulate : raster::TexEnv::kAdd;
  if (mode == GL_BLEND) return format == GL_ALPHA ? raster::TexEnv::kModulate : raster::TexEnv::kBlend;
  // REPLACE: RGB and LUMINANCE keep the fragment's alpha — DECAL with an opaque texel does that.
  if (format == GL_RGB || format == GL_LUMINANCE) return raster::TexEnv::kDecal;
  if (format == GL_ALPHA) return raster::TexEnv::kModulate;  // C = Cf: exact for colour, A = Af·At
  return raster::TexEnv::kReplace;
}

/// The rasterizer's state for the context's current fixed-function state.
raster::RenderState render_state(const Context& c, const TextureObject* texture) {
  raster::RenderState state;
  const GLint* vp = c.viewport;
  state.viewport = surface_rect(c, vp[0], vp[1], vp[2], vp[3]);
  state.depth_near = c.depth_near;
  state.depth_far = c.depth_far;
  state.scissor_enabled = c.scissor_test;
  state.scissor = surface_rect(c, c.scissor[0], c.scissor[1], c.scissor[2], c.scissor[3]);
  state.cull = !c.cull_face              ? raster::CullMode::kNone
               : c.cull_mode == GL_FRONT ? raster::CullMode::kFront
                                         : raster::CullMode::kBack;
  state.depth_test = c.depth_test;
  state.depth_func = depth_func(c.depth_func);
  state.depth_write = c.depth_test && c.depth_mask;  // GL writes depth only when testing it
  set_blending(c, state);
  if (c.color_logic_op) {
    // The logic op replaces blending (GL ES 1.1 section 4.1.10); GL's ops are in GL_CLEAR's order.
    state.blend = raster::BlendMode::kOff;
    state.logic_op = static_cast<raster::LogicOp>(c.logic_op - GL_CLEAR);
  }
  state.polygon_offset = c.polygon_offset_fill;
  state.polygon_offset_factor = c.polygon_offset_factor;
  state.polygon_offset_units = c.polygon_offset_units;
  state.color_write_mask = color_write_mask(c);
  state.fog = c.fog;
  const auto byte = [](float v) { return static_cast<uint8_t>(std::lround(v * 255.0f)); };
  state.fog_color = {byte(c.fog_color.r), byte(c.fog_color.g), byte(c.fog_color.b), 255};
  state.alpha_test = c.alpha_test;
  state.alpha_func = depth_func(c.alpha_func);
  state.alpha_reference = raster::alpha_reference_from_unit(c.alpha_ref);
  if (texture != nullptr) {
    state.texture = &texture->image;
    state.sampler.filter =
        texture->mag_filter == GL_LINEAR ? raster::TextureFilter::kBilinear : raster::TextureFilter::kNearest;
    state.sampler.wrap_s =
        texture->wrap_s == GL_REPEAT ? raster::TextureWrap::kRepeat : raster::TextureWrap::kClampToEdge;
    state.sampler.wrap_t =
        texture->wrap_t == GL_REPEAT ? raster::TextureWrap::kRepeat : raster::TextureWrap::kClampToEdge;
    state.tex_env = tex_env(c.tex_env_mode, texture->format);
    const glm::vec4 env = glm::clamp(c.tex_env_color, 0.0f, 1.0f);
    auto byte = [](float v) { return static_cast<uint8_t>(std::lround(v * 255.0f)); };
    state.tex_env_color = {byte(env.r), byte(env.g), byte(env.b), byte(env.a)};
  }
  state.two_sided = c.lighting && c.light_model.two_side;
  return state;
}

/// The enabled user clip planes in clip coordinates (p_eye · P⁻¹), into `out`; none when the
/// projection cannot be inverted.
void clip_space_planes(const Context& c, std::vector<glm::vec4>& out) {
  out.clear();
  if (std::none_of(c.clip_plane_enabled.begin(), c.clip_plane_enabled.end(), [](bool on) { return on; }))
    return;
  const glm::mat4 inverse_projection = glm::inverse(c.projection.back());
  for (size_t i = 0; i < c.clip_planes.size(); ++i) {
    if (!c.clip_plane_enabled[i]) continue;
    const glm::vec4 plane = c.clip_planes[i] * inverse_projection;
    if (!std::isfinite(plane.x + plane.y + plane.z + plane.w)) continue;
    out.push_back(plane);
  }
}

/// The size of each point of the draw (`positions` into the vertices): glPointSize or the point
/// size array, attenuated with the eye distance (GL ES 1.1 section 3.3), clamped to
/// [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX] and the aliased range, rounded to whole pixels.
void point_sizes(const Context& c, std::span<const uint32_t> positions, uint32_t lowest,
                 std::vector<float>& out) {
  const DrawScratch& s = c.scratch;
  const ArrayReader array(c, c.point_size_array);
  const glm::vec3 attenuation = c.point_distance_attenuation;
  const bool attenuated = attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
  out.resize(positions.size());
  for (size_t k = 0; k < positions.size(); ++k) {
    const uint32_t v = positions[k];
    float size = c.point_size_array.enabled ? array.read(v + lowest, 0, c.point_size, false) : c.point_size;
    if (attenuated) {
      const float d = std::sqrt(s.x[v] * s.x[v] + s.y[v] * s.y[v] + s.z[v] * s.z[v]);
      const float denominator = attenuation.x + attenuation.y * d + attenuation.z * d * d;
      size = denominator > 0.0f ? size / std::sqrt(denominator) : kMaxAliasedSize;
    }
    size = std::clamp(size, c.point_size_min, c.point_size_max);
    out[k] = std::clamp(std::round(size), 1.0f, kMaxAliasedSize);
  }
}

/// GL_POINTS and the three line modes, as the rasterizer's triangles (point_line_quads.hpp): never
/// culled, lit with the front colours.
void draw_points_or_lines(Context& c, GLenum mode, std::span<const uint32_t> positions, uint32_t lowest,
                          const TextureObject* texture) {
  DrawScratch& s = c.scratch;
  raster::RenderState state = render_state(c, texture);
  state.cull = raster::CullMode::kNone;
  state.two_sided = false;
  state.polygon_offset = false;  // GL_POLYGON_OFFSET_FILL offsets polygons only
  const QuadViewport viewport{static_cast<float>(c.viewport[2]), static_cast<float>(c.viewport[3])};
  if (viewport.width <= 0.0f || viewport.height <= 0.0f) return;
  s.quads.clear();
  clip_space_planes(c, s.planes_in_clip_space);
  const ClipPlanes planes{s.planes_in_clip_space};
  const bool flat = c.shade_model == GL_FLAT;
  if (mode == GL_POINTS) {
    s.segments.clear();  // the points the clip planes keep
    for (const uint32_t p : positions) {
      if (point_kept(s.vertices[p], planes)) s.segments.push_back(p);
    }
    point_sizes(c, s.segments, lowest, s.point_sizes);
    append_point_quads(s.vertices, s.segments, s.point_sizes, viewport, s.quads);
  } else {
    assemble_segments(mode, positions.size(), s.segments);
    for (uint32_t& p : s.segments) p = positions[p];
    const float width = std::clamp(std::round(c.line_width), 1.0f, kMaxAliasedSize);
    if (planes.planes.empty()) {
      append_line_quads(s.vertices, s.segments, width, flat, viewport, s.quads);
    } else {
      // Flat colours first, so that a cut end keeps its segment's provoking colour.
      s.flat_vertices.clear();
      for (size_t k = 0; k + 1 < s.segments.size(); k += 2) {
        raster::ClipVertex a = s.vertices[s.segments[k]];
        const raster::ClipVertex& b = s.vertices[s.segments[k + 1]];
        if (flat) a.color = b.color;
        s.flat_vertices.insert(s.flat_vertices.end(), {a, b});
      }
      s.segments.resize(s.flat_vertices.size());
      for (size_t i = 0; i < s.segments.size(); ++i) s.segments[i] = static_cast<uint32_t>(i);
      s.clipped.clear();
      clip_segments(s.flat_vertices, s.segments, planes, s.clipped);
      s.segments.resize(s.clipped.size());
      for (size_t i = 0; i < s.segments.size(); ++i) s.segments[i] = static_cast<uint32_t>(i);
      append_line_quads(s.clipped, s.segments, width, false, viewport, s.quads);
    }
  }
  const raster::RenderTarget target{c.draw->color.view(), c.draw->depth.view()};
  raster::draw_triangles(state, s.quads, target);
}

}  // namespace

void draw_primitives(Context& c, GLenum mode, std::span<const uint32_t> indices, bool sequential) {
  if (c.draw == nullptr) return;
  // Culling discards polygons only.
  if (mode >= GL_TRIANGLES && c.cull_face && c.cull_mode == GL_FRONT_AND_BACK) return;
  DrawScratch& s = c.scratch;
  const uint32_t lowest = sequential ? indices.front() : *std::min_element(indices.begin(), indices.end());
  const uint32_t highest = sequential ? indices.back() : *std::max_element(indices.begin(), indices.end());
  const size_t n = static_cast<size_t>(highest - lowest) + 1;
  for (std::vector<float>* v : {&s.x, &s.y, &s.z, &s.nx, &s.ny, &s.nz, &s.r, &s.g, &s.b, &s.a, &s.out_r,
                                &s.out_g, &s.out_b, &s.out_a, &s.back_r, &s.back_g, &s.back_b, &s.back_a}) {
    v->resize(n);
  }
  s.vertices.resize(n);

  const glm::mat4& modelview = c.modelview.back();
  const glm::mat4 clip_matrix = c.projection.back() * modelview;
  const TextureObject* texture = nullptr;
  if (c.texture_2d) {
    const auto found = c.textures.find(c.bound_texture);
    if (found != c.textures.end() && texture_complete(found->second)) texture = &found->second;
  }
  const glm::mat4& texture_matrix = c.texture_matrix.back();
  const ArrayReader positions(c, c.vertex_array);
  const ArrayReader colors(c, c.color_array);
  const ArrayReader normals_in(c, c.normal_array);
  const ArrayReader tex_coords(c, c.tex_coord_array);
  for (size_t k = 0; k < n; ++k) {
    const auto i = static_cast<uint32_t>(lowest + k);
    const glm::vec4 object = positions.read_vec4(i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), false);
    raster::ClipVertex& v = s.vertices[k];
    v.clip = clip_matrix * object;
    const glm::vec4 eye = modelview * object;
    if (eye.w == 1.0f || eye.w == 0.0f) {
      s.x[k] = eye.x, s.y[k] = eye.y, s.z[k] = eye.z;
    } else {
      s.x[k] = eye.x / eye.w, s.y[k] = eye.y / eye.w, s.z[k] = eye.z / eye.w;
    }
    const glm::vec4 color = c.color_array.enabled ? colors.read_vec4(i, glm::vec4(1.0f), true) : c.color;
    s.r[k] = color.r, s.g[k] = color.g, s.b[k] = color.b, s.a[k] = color.a;
    const glm::vec3 normal = c.normal_array.enabled
                                 ? glm::vec3(normals_in.read_vec4(i, glm::vec4(c.normal, 0.0f), true))
                                 : c.normal;
    s.nx[k] = normal.x, s.ny[k] = normal.y, s.nz[k] = normal.z;
    v.color = glm::clamp(color, 0.0f, 1.0f);  // lighting, when on, replaces it
    // The eye distance approximated by |z_e|, as the spec allows (and as Mesa does).
    v.fog = c.fog ? fog_factor(c, std::fabs(s.z[k])) : 1.0f;
    v.back_color = v.color;
    if (texture != nullptr) {
      glm::vec4 st = c.tex_coord;
      if (c.tex_coord_array.enabled) {
        st = tex_coords.read_vec4(i, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), false);
      }
      st = texture_matrix * st;
      const float q = st.w != 0.0f ? st.w : 1.0f;
      v.uv = glm::vec2(st.x / q, st.y / q);
    }
  }

  if (c.lighting) {
    s.eye_lights.clear();
    for (const LightState& light : c.lights) {
      if (light.enabled) s.eye_lights.push_back(light.light);
    }
    lighting::SurfaceState surface;
    surface.model = c.light_model;
    surface.material = c.material;
    surface.color_material.enabled = c.color_material;  // ES 1.1: front and back, ambient and diffuse
    if (c.prepared.prepare(surface, s.eye_lights)) {
      const lighting::NormalMode normal_mode = c.normalize        ? lighting::NormalMode::kNormalize
                                               : c.rescale_normal ? lighting::NormalMode::kRescale
                                                                  : lighting::NormalMode::kAsIs;
      const lighting::NormalTransform normals =
          lighting::NormalTransform::from_modelview(modelview, normal_mode);
      const lighting::VertexBatch in{s.x, s.y, s.z, s.nx, s.ny, s.nz, s.r, s.g, s.b, s.a};
      if (lighting::light_vertices(c.prepared, lighting::Path::kFloat, normals, in,
                                   {s.out_r, s.out_g, s.out_b, s.out_a})) {
        for (size_t k = 0; k < n; ++k) {
          s.vertices[k].color = glm::vec4(s.out_r[k], s.out_g[k], s.out_b[k], s.out_a[k]);
          s.vertices[k].back_color = s.vertices[k].color;
        }
      }
      if (c.light_model.two_side) {
        s.back_facing.assign(n, 1);
        lighting::VertexBatch back = in;
        back.back_facing = s.back_facing;
        if (lighting::light_vertices(c.prepared, lighting::Path::kFloat, normals, back,
                                     {s.back_r, s.back_g, s.back_b, s.back_a})) {
          for (size_t k = 0; k < n; ++k) {
            s.vertices[k].back_color = glm::vec4(s.back_r[k], s.back_g[k], s.back_b[k], s.back_a[k]);
          }
        }
      }
    }
  }

  if (mode < GL_TRIANGLES) {
    s.primitive_vertices.resize(indices.size());
    for (size_t i = 0; i < indices.size(); ++i) s.primitive_vertices[i] = indices[i] - lowest;
    draw_points_or_lines(c, mode, s.primitive_vertices, lowest, texture);
    return;
  }

  // glDrawArrays(GL_TRIANGLES) drawn smooth with the default front face: the vertices are the
  // triangles, in order, with no index list.
  clip_space_planes(c, s.planes_in_clip_space);
  const bool in_order = sequential && mode == GL_TRIANGLES && c.shade_model == GL_SMOOTH &&
                        c.front_face == GL_CCW && s.planes_in_clip_space.empty();
  // Otherwise triangles: positions in the index list, then vertices relative to `lowest`.
  s.triangles.clear();
  if (!in_order) assemble(mode, indices.size(), s.triangles);
  for (uint32_t& position : s.triangles) position = indices[position] - lowest;
  std::span<const raster::ClipVertex> vertices = s.vertices;
  if (c.shade_model == GL_FLAT) {
    // Every vertex of a triangle takes the colour of its provoking (last) vertex.
    s.flat_vertices.resize(s.triangles.size());
    for (size_t t = 0; t < s.triangles.size(); t += 3) {
      const raster::ClipVertex& provoking = s.vertices[s.triangles[t + 2]];
      for (size_t j = 0; j < 3; ++j) {
        raster::ClipVertex v = s.vertices[s.triangles[t + j]];
        v.color = provoking.color;
        v.back_color = provoking.back_color;
        s.flat_vertices[t + j] = v;
        s.triangles[t + j] = static_cast<uint32_t>(t + j);
      }
    }
    vertices = s.flat_vertices;
  }
  if (c.front_face == GL_CW) {
    // The rasterizer's front faces are counter-clockwise: reverse every triangle's winding.
    for (size_t t = 0; t < s.triangles.size(); t += 3) std::swap(s.triangles[t], s.triangles[t + 1]);
  }

  raster::RenderState state = render_state(c, texture);
  const raster::RenderTarget target{c.draw->color.view(), c.draw->depth.view()};
  if (!s.planes_in_clip_space.empty()) {
    s.clipped.clear();
    clip_triangles(vertices, s.triangles, ClipPlanes{s.planes_in_clip_space}, s.clipped);
    raster::draw_triangles(state, s.clipped, target);
  } else if (in_order) {
    raster::draw_triangles(state, vertices.first(indices.size() / 3 * 3), target);
  } else {
    raster::draw_triangles(state, vertices, s.triangles, target);
  }
}

}  // namespace gazelight::gles1
