#include "gazelight/scene/draw_order.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene {
namespace {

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

DrawOrder::DrawOrder(const Scene& scene) {
  for (uint32_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectRenderState& render = scene.objects[i].render;
    (render.blend == raster::BlendMode::kOff ? opaque_ : blended_).push_back(i);
    if (render.blend == raster::BlendMode::kOff && !order_independent(render)) opaque_reorderable_ = false;
    local_centres_.push_back(compute_bounds(scene.meshes[scene.objects[i].mesh]).centre());
  }
  items_.resize(scene.objects.size());
}

std::span<const DrawItem> DrawOrder::sort(const glm::vec3& camera_position,
                                          std::span<const glm::mat4> object_worlds) {
  size_t count = 0;
  auto item = [&](uint32_t object) {
    const glm::vec3 centre(object_worlds[object] * glm::vec4(local_centres_[object], 1.0f));
    const glm::vec3 offset = centre - camera_position;
    return DrawItem{object, glm::dot(offset, offset)};
  };
  for (const uint32_t object : opaque_) items_[count++] = item(object);
  if (opaque_reorderable_) sort_front_to_back(std::span<DrawItem>(items_).first(count));
  const size_t first_blended = count;
  for (const uint32_t object : blended_) items_[count++] = item(object);
  sort_back_to_front(std::span<DrawItem>(items_).subspan(first_blended));
  return items_;
}

}  // namespace gazelight::scene
