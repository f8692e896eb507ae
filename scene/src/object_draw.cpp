#include "gazelight/scene/object_draw.hpp"

#include <algorithm>

#include "gazelight/lighting/transform.hpp"

namespace gazelight::scene {

void LightingScratch::resize(size_t n) {
  for (std::vector<float>* v :
       {&x,      &y,       &z,       &nx,      &ny,      &nz,      &r,       &g,
        &b,      &a,       &sr,      &sg,      &sb,      &back_r,  &back_g,  &back_b,
        &back_a, &back_sr, &back_sg, &back_sb, &color_r, &color_g, &color_b, &color_a}) {
    v->assign(n, 0.0f);
  }
  all_back_facing.assign(n, 1);
}

bool light_mesh(const lighting::PreparedLighting& prepared, lighting::Path path, const Mesh& mesh,
                size_t first, size_t count, const glm::mat4& modelview, bool back_faces,
                LightingScratch& scratch, std::span<const glm::vec4> vertex_colors, const glm::vec4& color) {
  const size_t end = first + count;
  for (size_t i = first; i < end; ++i) {
    const glm::vec4 eye = modelview * glm::vec4(mesh.positions[i], 1.0f);
    scratch.x[i] = eye.x, scratch.y[i] = eye.y, scratch.z[i] = eye.z;
    scratch.nx[i] = mesh.normals[i].x, scratch.ny[i] = mesh.normals[i].y, scratch.nz[i] = mesh.normals[i].z;
  }
  const lighting::NormalTransform normals =
      lighting::NormalTransform::from_modelview(modelview, lighting::NormalMode::kNormalize);
  auto range = [first, count](std::vector<float>& v) { return std::span<float>(v.data() + first, count); };
  auto range_const = [first, count](const std::vector<float>& v) {
    return std::span<const float>(v.data() + first, count);
  };
  lighting::VertexBatch front{range_const(scratch.x),  range_const(scratch.y),  range_const(scratch.z),
                              range_const(scratch.nx), range_const(scratch.ny), range_const(scratch.nz)};
  if (prepared.surface().color_material.enabled) {
    for (size_t i = first; i < end; ++i) {
      const glm::vec4& c = vertex_colors.empty() ? color : vertex_colors[i];
      scratch.color_r[i] = c.r, scratch.color_g[i] = c.g, scratch.color_b[i] = c.b, scratch.color_a[i] = c.a;
    }
    front.r = range_const(scratch.color_r);
    front.g = range_const(scratch.color_g);
    front.b = range_const(scratch.color_b);
    front.a = range_const(scratch.color_a);
  }
  const lighting::LitBatch front_out{range(scratch.r),  range(scratch.g),  range(scratch.b), range(scratch.a),
                                     range(scratch.sr), range(scratch.sg), range(scratch.sb)};
  if (!lighting::light_vertices(prepared, path, normals, front, front_out)) return false;
  if (back_faces) {
    lighting::VertexBatch back = front;
    back.back_facing = std::span<const uint8_t>(scratch.all_back_facing.data() + first, count);
    const lighting::LitBatch back_out{range(scratch.back_r), range(scratch.back_g),  range(scratch.back_b),
                                      range(scratch.back_a), range(scratch.back_sr), range(scratch.back_sg),
                                      range(scratch.back_sb)};
    if (!lighting::light_vertices(prepared, path, normals, back, back_out)) return false;
  }
  return true;
}

glm::vec4 scaled_color(const glm::vec4& color, float brightness) {
  if (brightness == 1.0f) return color;
  return {glm::vec3(color) * brightness, std::min(1.0f, color.a * brightness)};
}

namespace {

/// The looks of an object's draw calls: its parts, or the whole mesh with the object's own.
struct Look {
  MeshPart range;
  const std::optional<lighting::Material>* material;
  const TextureBinding* texture;
};

/// The triangles a level of detail draws: the mesh's own (level 0) or one of its levels.
struct LevelView {
  std::span<const uint32_t> indices;
  /// The level's ranges per part (empty for level 0: the object's own).
  std::span<const MeshPart> ranges;
};

LevelView level_view(const Mesh& mesh, int level) {
  const int k = std::min(level, static_cast<int>(mesh.levels.size()));
  if (k <= 0) return {mesh.indices, {}};
  const MeshLevel& chosen = mesh.levels[static_cast<size_t>(k - 1)];
  return {chosen.indices, chosen.parts};
}

template <typename Visit>
void for_each_look(const SceneObject& object, const Mesh& mesh, const LevelView& level, Visit&& visit) {
  if (object.parts.empty()) {
    // Level 0 is the mesh's own vertices: an authored level's appended ones are not its to light.
    const MeshPart whole = level.ranges.empty() ? MeshPart{0, static_cast<uint32_t>(mesh.own_vertex_count()),
                                                           0, static_cast<uint32_t>(mesh.indices.size()), -1}
                                                : level.ranges[0];
    visit(0, Look{whole, &object.material, &object.texture});
    return;
  }
  for (size_t k = 0; k < object.parts.size(); ++k) {
    const ObjectPart& part = object.parts[k];
    visit(k, Look{level.ranges.empty() ? part.range : level.ranges[k], &part.material, &part.texture});
  }
}

}  // namespace

ObjectDrawer::ObjectDrawer(const Scene& scene, size_t extra_lights)
    : scene_(scene), lit_object_(static_cast<uint32_t>(scene.objects.size())) {
  prepared_.reserve(scene.lighting.lights.size() + extra_lights);
  size_t largest_mesh = 0;
  size_t most_parts = 1;
  for (const SceneObject& object : scene.objects) {
    largest_mesh = std::max(largest_mesh, scene.meshes[object.mesh].vertex_count());
    most_parts = std::max(most_parts, object.parts.size());
  }
  vertices_.resize(largest_mesh);
  calls_.resize(most_parts);
  part_lit_.resize(most_parts);
  if (scene.uses_lighting()) lit_.resize(largest_mesh);
}

ObjectDraw ObjectDrawer::prepare(uint32_t index, const glm::mat4& model, const glm::mat4& view,
                                 const glm::mat4& projection, const raster::PixelRect& viewport,
                                 std::span<const lighting::Light> eye_lights,
                                 const ObjectDrawOptions& options) {
  const glm::mat4 modelview = view * model;
  light(index, modelview, eye_lights, options);
  return draw(index, modelview, projection, viewport, options);
}

bool ObjectDrawer::light(uint32_t index, const glm::mat4& modelview,
                         std::span<const lighting::Light> eye_lights, const ObjectDrawOptions& options) {
  const SceneObject& object = scene_.objects[index];
  const Mesh& mesh = scene_.meshes[object.mesh];
  lit_object_ = index;
  lit_level_ = options.level;
  bool any = false;
  lighting::SurfaceState surface;
  surface.model = scene_.lighting.light_model.value_or(lighting::LightModel{});
  surface.color_material = object.color_material;
  for_each_look(object, mesh, level_view(mesh, options.level), [&](size_t k, const Look& look) {
    bool lit = false;
    if (options.lighting && look.material->has_value()) {
      surface.material = **look.material;
      lit =
          prepared_.prepare(surface, eye_lights).ok() &&
          light_mesh(prepared_, options.lighting_path, mesh, look.range.first_vertex, look.range.vertex_count,
                     modelview, surface.model.two_side, lit_, object.vertex_colors, object.color);
    }
    part_lit_[k] = lit ? 1 : 0;
    any = any || lit;
  });
  return any;
}

ObjectDraw ObjectDrawer::draw(uint32_t index, const glm::mat4& modelview, const glm::mat4& projection,
                              const raster::PixelRect& viewport, const ObjectDrawOptions& options) {
  const SceneObject& object = scene_.objects[index];
  const Mesh& mesh = scene_.meshes[object.mesh];
  const glm::mat4 model_view_projection = projection * modelview;
  const lighting::LightModel light_model = scene_.lighting.light_model.value_or(lighting::LightModel{});
  const glm::vec4 color =
      options.flat_color != nullptr ? *options.flat_color : scaled_color(object.color, options.brightness);
  const bool per_vertex_color = !object.vertex_colors.empty() && options.flat_color == nullptr;
  size_t call_count = 0;
  const LevelView level = level_view(mesh, options.level);
  for_each_look(object, mesh, level, [&](size_t k, const Look& look) {
    const bool lit = lit_object_ == index && lit_level_ == options.level && part_lit_[k] != 0 &&
                     options.flat_color == nullptr;
    const bool two_sided = lit && light_model.two_side;
    const uint32_t end = look.range.first_vertex + look.range.vertex_count;
    for (uint32_t i = look.range.first_vertex; i < end; ++i) {
      raster::ClipVertex& v = vertices_[i];
      v.clip = model_view_projection * glm::vec4(mesh.positions[i], 1.0f);
      if (lit) {
        v.color = {lit_.r[i], lit_.g[i], lit_.b[i], lit_.a[i]};
        v.secondary = {lit_.sr[i], lit_.sg[i], lit_.sb[i]};
        if (two_sided) {
          v.back_color = {lit_.back_r[i], lit_.back_g[i], lit_.back_b[i], lit_.back_a[i]};
          v.back_secondary = {lit_.back_sr[i], lit_.back_sg[i], lit_.back_sb[i]};
        }
      } else {
        v.color = per_vertex_color ? scaled_color(object.vertex_colors[i], options.brightness) : color;
        v.secondary = glm::vec3(0.0f);
      }
      v.uv = mesh.uvs[i] * look.texture->uv_scale;
    }
    DrawCall& call = calls_[call_count++];
    raster::RenderState& state = call.state;
    state = raster::RenderState{};
    state.viewport = viewport;
    state.scissor_enabled = true;  // confine the draw to the viewport (e.g. one eye of a side-by-side target)
    state.scissor = options.scissor != nullptr ? raster::intersect(*options.scissor, viewport) : viewport;
    state.cull = object.render.cull;
    state.blend = object.render.blend;
    state.depth_test = object.render.depth_test;
    state.depth_func = object.render.depth_func;
    state.depth_write = object.render.depth_write;
    state.two_sided = two_sided;
    state.secondary_color = lit && light_model.color_control == lighting::ColorControl::kSeparateSpecular;
    state.fill_path = options.fill_path;
    const TextureBinding& texture = *look.texture;
    if (texture.texture >= 0 && options.flat_color == nullptr) {
      state.texture = &scene_.textures[static_cast<size_t>(texture.texture)];
      state.sampler = texture.sampler;
      state.tex_env = texture.env;
    }
    call.indices = level.indices.subspan(look.range.first_index, look.range.index_count);
  });
  return {std::span<const raster::ClipVertex>(vertices_.data(), mesh.vertex_count()),
          std::span<const DrawCall>(calls_.data(), call_count)};
}

}  // namespace gazelight::scene
