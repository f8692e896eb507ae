// The order a frame draws a scene's objects in.
//
// Every opaque object (blend off) first: front to back by the distance from the camera to the
// centre of its world-space bounding box when every opaque object is order_independent() (hidden
// pixels are then rejected before shading), else in file order. Then every blended object (alpha or
// additive), back to front by the same distance. Ties keep file order. Blended objects should
// usually set depth_write false so they do not hide each other.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "gazelight/scene/scene.hpp"

namespace gazelight::scene {

/// One entry of a frame's draw order.
struct DrawItem {
  uint32_t object = 0;
  /// Squared distance from the camera to the object's centre (the sorting key).
  float distance_squared = 0.0f;
};

/// Sorts blended draws back to front (largest distance first; ties by object index). Allocation-free.
void sort_back_to_front(std::span<DrawItem> items);

/// Sorts opaque draws front to back (smallest distance first; ties by object index), so that the
/// depth test rejects hidden pixels before they are shaded. Allocation-free.
void sort_front_to_back(std::span<DrawItem> items);

/// True when an opaque object's pixels do not depend on its place in the draw order: depth tested
/// with LESS or LEQUAL and written (up to fragments at exactly equal depth). When every opaque object
/// of a scene is, opaque objects are drawn front to back.
bool order_independent(const ObjectRenderState& state);

/// A scene's draw order, recomputed per frame without allocating.
class DrawOrder {
 public:
  DrawOrder() = default;
  /// Classifies `scene`'s objects (opaque or blended; whether opaque ones may be reordered) and
  /// keeps the centre of each one's mesh bounding box.
  explicit DrawOrder(const Scene& scene);

  /// The order for a camera at `camera_position`, each object placed by its model-to-world matrix
  /// (`object_worlds`, indexed by object). Valid until the next call.
  std::span<const DrawItem> sort(const glm::vec3& camera_position, std::span<const glm::mat4> object_worlds);

  /// The order of the last sort().
  std::span<const DrawItem> last() const { return items_; }

 private:
  std::vector<uint32_t> opaque_;
  std::vector<uint32_t> blended_;
  /// Every opaque object is order_independent(): they are drawn front to back.
  bool opaque_reorderable_ = true;
  std::vector<glm::vec3> local_centres_;  // per object, its mesh's bounding box centre
  std::vector<DrawItem> items_;
};

}  // namespace gazelight::scene
