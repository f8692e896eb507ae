#include "gazelight/scene/scene_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "gazelight/lighting/transform.hpp"

namespace gazelight::scene {
namespace {

uint8_t to_byte(float channel) {
  return static_cast<uint8_t>(std::lround(std::clamp(channel, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

SceneRenderer::SceneRenderer(const Scene& scene)
    : scene_(scene), draw_order_(scene), drawer_(scene), eye_lights_(scene.lighting.lights.size()) {
  for (const SceneObject& object : scene.objects) model_matrices_.push_back(object.transform.matrix());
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
  const glm::mat4 view = camera.view_matrix();
  const glm::mat4 projection = camera.projection_matrix();
  // Scene lights are fixed in the world: glLight with the view matrix current.
  for (size_t i = 0; i < eye_lights_.size(); ++i) {
    eye_lights_[i] = lighting::light_to_eye(scene_.lighting.lights[i], view);
  }
  for (const DrawItem& item : draw_order_.sort(camera.position, model_matrices_)) {
    const ObjectDraw draw = drawer_.prepare(item.object, model_matrices_[item.object], view, projection,
                                            viewport, eye_lights_, options_);
    for (const DrawCall& call : draw.calls)
      raster::draw_triangles(call.state, draw.vertices, call.indices, target, stats);
  }
}

}  // namespace gazelight::scene
