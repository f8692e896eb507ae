#include "gazelight/scene/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "gazelight/lighting/transform.hpp"

namespace gazelight::scene {
namespace {

uint8_t to_byte(float channel) {
  return static_cast<uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

// Sorts by distance, `farther_first` or nearer first; the object index breaks ties. std::sort
// (introsort) allocates nothing, unlike std::stable_sort.
void sort_by_distance(std::span<DrawItem> items, bool farther_first) {
  std::sort(items.begin(), items.end(), [farther_first](const DrawItem& a, const DrawItem& b) {
    if (a.distance_squared != b.distance_squared) {
      return farther_first ? a.distance_squared > b.distance_squared
                           : a.distance_squared < b.distance_squared;
    }
    return a.object < b.object;
  });
}

}  // namespace

void LightingScratch::resize(size_t n) {
  for (std::vector<float>* v :
       {&x,  &y,  &z,  &nx,     &ny,     &nz,     &r,      &g,       &b,       &a,
        &sr, &sg, &sb, &back_r, &back_g, &back_b, &back_a, &back_sr, &back_sg, &back_sb}) {
    v->assign(n, 0.0f);
  }
  all_back_facing.assign(n, 1);
}

bool light_mesh(const lighting::PreparedLighting& prepared, lighting::Path path, const Mesh& mesh,
                const glm::mat4& modelview, bool back_faces, LightingScratch& scratch) {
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
  const lighting::VertexBatch front{first_const(scratch.x),
                                    first_const(scratch.y),
                                    first_const(scratch.z),
                                    first_const(scratch.nx),
                                    first_const(scratch.ny),
                                    first_const(scratch.nz),
                                    {},
                                    {},
                                    {},
                                    {},
                                    {}};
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

void sort_back_to_front(std::span<DrawItem> items) {
  sort_by_distance(items, true);
}

void sort_front_to_back(std::span<DrawItem> items) {
  sort_by_distance(items, false);
}

bool order_independent(const ObjectRenderState& state) {
  return state.blend == raster::BlendMode::kOff && state.depth_test && state.depth_write &&
         (state.depth_func == raster::DepthFunc::kLess || state.depth_func == raster::DepthFunc::kLequal);
}

SceneRenderer::SceneRenderer(const Scene& scene) : scene_(scene) {
  size_t largest_mesh = 0;
  for (uint32_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const Mesh& mesh = scene.meshes[object.mesh];
    const glm::mat4 model = object.transform.matrix();
    model_matrices_.push_back(model);
    world_centres_.emplace_back(model * glm::vec4(compute_bounds(mesh).centre(), 1.0f));
    largest_mesh = std::max(largest_mesh, mesh.vertex_count());
    (object.render.blend == raster::BlendMode::kOff ? opaque_objects_ : blended_objects_).push_back(i);
    if (object.render.blend == raster::BlendMode::kOff && !order_independent(object.render))
      opaque_reorderable_ = false;
  }
  draw_order_.resize(scene.objects.size());
  scratch_.resize(largest_mesh);
  if (scene.uses_lighting()) {
    prepared_.resize(scene.objects.size());
    eye_lights_.resize(scene.lighting.lights.size());
    lit_.resize(largest_mesh);
  }
}

void SceneRenderer::render(const hmd::Camera& camera, const raster::RenderTarget& target,
                           raster::DrawStats* stats) {
  render(camera, target, raster::PixelRect{0, 0, target.color.width, target.color.height}, stats);
}

void SceneRenderer::render(const hmd::Camera& camera, const raster::RenderTarget& target,
                           const raster::PixelRect& viewport, raster::DrawStats* stats) {
  const glm::vec4& bg = scene_.background;
  raster::clear_color(target, {to_byte(bg.r), to_byte(bg.g), to_byte(bg.b), to_byte(bg.a)}, &viewport);
  if (target.depth.values != nullptr) {
    raster::clear_depth(target, 1.0, &viewport);
  }

  size_t count = 0;
  for (const uint32_t index : opaque_objects_) {
    const glm::vec3 offset = world_centres_[index] - camera.position;
    draw_order_[count++] = DrawItem{index, glm::dot(offset, offset)};
  }
  if (opaque_reorderable_) sort_front_to_back(std::span<DrawItem>(draw_order_).first(count));
  const size_t first_blended = count;
  for (const uint32_t index : blended_objects_) {
    const glm::vec3 offset = world_centres_[index] - camera.position;
    draw_order_[count++] = DrawItem{index, glm::dot(offset, offset)};
  }
  sort_back_to_front(std::span<DrawItem>(draw_order_).subspan(first_blended));

  const glm::mat4 view = camera.view_matrix();
  const glm::mat4 projection = camera.projection_matrix();
  // Scene lights are fixed in the world: glLight with the view matrix current.
  for (size_t i = 0; i < eye_lights_.size(); ++i) {
    eye_lights_[i] = lighting::light_to_eye(scene_.lighting.lights[i], view);
  }
  for (const DrawItem& item : draw_order_) {
    draw_object(item.object, view, projection, target, viewport, stats);
  }
}

bool SceneRenderer::light_object(uint32_t index, const glm::mat4& modelview) {
  const SceneObject& object = scene_.objects[index];
  const Mesh& mesh = scene_.meshes[object.mesh];
  lighting::SurfaceState surface;
  surface.model = scene_.lighting.light_model.value_or(lighting::LightModel{});
  surface.material = *object.material;
  if (!prepared_[index].prepare(surface, eye_lights_).ok()) return false;
  return light_mesh(prepared_[index], lighting_path_, mesh, modelview, surface.model.two_side, lit_);
}

void SceneRenderer::draw_object(uint32_t index, const glm::mat4& view, const glm::mat4& projection,
                                const raster::RenderTarget& target, const raster::PixelRect& viewport,
                                raster::DrawStats* stats) {
  const SceneObject& object = scene_.objects[index];
  const Mesh& mesh = scene_.meshes[object.mesh];
  const size_t n = mesh.vertex_count();
  const glm::mat4 modelview = view * model_matrices_[index];
  const glm::mat4 model_view_projection = projection * modelview;
  const bool lit = object.material.has_value() && light_object(index, modelview);
  const bool two_sided =
      lit && scene_.lighting.light_model.has_value() && scene_.lighting.light_model->two_side;
  const bool separate_specular =
      lit && scene_.lighting.light_model.has_value() &&
      scene_.lighting.light_model->color_control == lighting::ColorControl::kSeparateSpecular;
  const bool per_vertex_color = !object.vertex_colors.empty();
  const glm::vec2 uv_scale = object.texture.uv_scale;
  for (size_t i = 0; i < n; ++i) {
    raster::ClipVertex& v = scratch_[i];
    v.clip = model_view_projection * glm::vec4(mesh.positions[i], 1.0f);
    if (lit) {
      v.color = {lit_.r[i], lit_.g[i], lit_.b[i], lit_.a[i]};
      v.secondary = {lit_.sr[i], lit_.sg[i], lit_.sb[i]};
      if (two_sided) {
        v.back_color = {lit_.back_r[i], lit_.back_g[i], lit_.back_b[i], lit_.back_a[i]};
        v.back_secondary = {lit_.back_sr[i], lit_.back_sg[i], lit_.back_sb[i]};
      }
    } else {
      v.color = per_vertex_color ? object.vertex_colors[i] : object.color;
      v.secondary = glm::vec3(0.0f);
    }
    v.uv = mesh.uvs[i] * uv_scale;
  }

  raster::RenderState state;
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
  state.fill_path = fill_path_;
  if (object.texture.texture >= 0) {
    state.texture = &scene_.textures[static_cast<size_t>(object.texture.texture)];
    state.sampler = object.texture.sampler;
    state.tex_env = object.texture.env;
  }
  raster::draw_triangles(state, std::span<const raster::ClipVertex>(scratch_.data(), n), mesh.indices, target,
                         stats);
}

}  // namespace gazelight::scene
