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
                const glm::mat4& modelview, bool back_faces, LightingScratch& scratch,
                std::span<const glm::vec4> vertex_colors, const glm::vec4& color) {
  const size_t n = mesh.vertex_count();
  for (size_t i = 0; i < n; ++i) {
    const glm::vec4 eye = modelview * glm::vec4(mesh.positions[i], 1.0f);
    scratch.x[i] = eye.x, scratch.y[i] = eye.y, scratch.z[i] = eye.z;
    scratch.nx[i] = mesh.normals[i].x, scratch.ny[i] = mesh.normals[i].y, scratch.nz[i] = mesh.normals[i].z;
  }
  const lighting::NormalTransform normals =
      lighting::NormalTransform::from_modelview(modelview, lighting::NormalMode::kNormalize);
  auto first = [n](std::vector<float>& v) { return std::span<float>(v.data(), n); };
  auto first_const = [n](const std::vector<float>& v) { return std::span<const float>(v.data(), n); };
  lighting::VertexBatch front{first_const(scratch.x),  first_const(scratch.y),  first_const(scratch.z),
                              first_const(scratch.nx), first_const(scratch.ny), first_const(scratch.nz)};
  if (prepared.surface().color_material.enabled) {
    for (size_t i = 0; i < n; ++i) {
      const glm::vec4& c = vertex_colors.empty() ? color : vertex_colors[i];
      scratch.color_r[i] = c.r, scratch.color_g[i] = c.g, scratch.color_b[i] = c.b, scratch.color_a[i] = c.a;
    }
    front.r = first_const(scratch.color_r);
    front.g = first_const(scratch.color_g);
    front.b = first_const(scratch.color_b);
    front.a = first_const(scratch.color_a);
  }
  const lighting::LitBatch front_out{first(scratch.r),  first(scratch.g),  first(scratch.b), first(scratch.a),
                                     first(scratch.sr), first(scratch.sg), first(scratch.sb)};
  if (!lighting::light_vertices(prepared, path, normals, front, front_out)) return false;
  if (back_faces) {
    lighting::VertexBatch back = front;
    back.back_facing = std::span<const uint8_t>(scratch.all_back_facing.data(), n);
    const lighting::LitBatch back_out{first(scratch.back_r), first(scratch.back_g),  first(scratch.back_b),
                                      first(scratch.back_a), first(scratch.back_sr), first(scratch.back_sg),
                                      first(scratch.back_sb)};
    if (!lighting::light_vertices(prepared, path, normals, back, back_out)) return false;
  }
  return true;
}

glm::vec4 scaled_color(const glm::vec4& color, float brightness) {
  if (brightness == 1.0f) return color;
  return {glm::vec3(color) * brightness, std::min(1.0f, color.a * brightness)};
}

ObjectDrawer::ObjectDrawer(const Scene& scene, size_t extra_lights) : scene_(scene) {
  prepared_.reserve(scene.lighting.lights.size() + extra_lights);
  size_t largest_mesh = 0;
  for (const SceneObject& object : scene.objects)
    largest_mesh = std::max(largest_mesh, scene.meshes[object.mesh].vertex_count());
  vertices_.resize(largest_mesh);
  if (scene.uses_lighting()) lit_.resize(largest_mesh);
}

ObjectDraw ObjectDrawer::prepare(uint32_t index, const glm::mat4& model, const glm::mat4& view,
                                 const glm::mat4& projection, const raster::PixelRect& viewport,
                                 std::span<const lighting::Light> eye_lights,
                                 const ObjectDrawOptions& options) {
  const glm::mat4 modelview = view * model;
  const bool lit = light(index, modelview, eye_lights, options);
  return draw(index, modelview, projection, viewport, lit, options);
}

bool ObjectDrawer::light(uint32_t index, const glm::mat4& modelview,
                         std::span<const lighting::Light> eye_lights, const ObjectDrawOptions& options) {
  const SceneObject& object = scene_.objects[index];
  if (!options.lighting || !object.material.has_value()) return false;
  lighting::SurfaceState surface;
  surface.model = scene_.lighting.light_model.value_or(lighting::LightModel{});
  surface.material = *object.material;
  surface.color_material = object.color_material;
  return prepared_.prepare(surface, eye_lights).ok() &&
         light_mesh(prepared_, options.lighting_path, scene_.meshes[object.mesh], modelview,
                    surface.model.two_side, lit_, object.vertex_colors, object.color);
}

ObjectDraw ObjectDrawer::draw(uint32_t index, const glm::mat4& modelview, const glm::mat4& projection,
                              const raster::PixelRect& viewport, bool lit, const ObjectDrawOptions& options) {
  const SceneObject& object = scene_.objects[index];
  const Mesh& mesh = scene_.meshes[object.mesh];
  const size_t n = mesh.vertex_count();
  const glm::mat4 model_view_projection = projection * modelview;
  const lighting::LightModel light_model = scene_.lighting.light_model.value_or(lighting::LightModel{});
  const bool two_sided = lit && light_model.two_side;
  const bool separate_specular =
      lit && light_model.color_control == lighting::ColorControl::kSeparateSpecular;

  const glm::vec4 color = scaled_color(object.color, options.brightness);
  const bool per_vertex_color = !object.vertex_colors.empty();
  const glm::vec2 uv_scale = object.texture.uv_scale;
  for (size_t i = 0; i < n; ++i) {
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
    v.uv = mesh.uvs[i] * uv_scale;
  }

  ObjectDraw draw;
  raster::RenderState& state = draw.state;
  state.viewport = viewport;
  state.scissor_enabled = true;  // confine the draw to the viewport (e.g. one eye of a side-by-side target)
  state.scissor = viewport;
  state.cull = object.render.cull;
  state.blend = object.render.blend;
  state.depth_test = object.render.depth_test;
  state.depth_func = object.render.depth_func;
  state.depth_write = object.render.depth_write;
  state.two_sided = two_sided;
  state.secondary_color = separate_specular;
  state.fill_path = options.fill_path;
  if (object.texture.texture >= 0) {
    state.texture = &scene_.textures[static_cast<size_t>(object.texture.texture)];
    state.sampler = object.texture.sampler;
    state.tex_env = object.texture.env;
  }
  draw.vertices = std::span<const raster::ClipVertex>(vertices_.data(), n);
  draw.indices = mesh.indices;
  return draw;
}

}  // namespace gazelight::scene
