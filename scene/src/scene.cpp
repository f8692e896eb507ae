#include "gazelight/scene/scene.hpp"

#include <algorithm>

namespace gazelight::scene {

hmd::Camera SceneCamera::camera(float aspect) const {
  hmd::Camera result;
  result.position = position;
  result.orientation = hmd::look_at_orientation(position, target, up);
  result.fov_y_deg = fov_y_deg;
  result.aspect = aspect;
  result.near_plane = near_plane;
  result.far_plane = far_plane;
  return result;
}

bool Scene::uses_lighting() const {
  return !lighting.lights.empty() || lighting.light_model.has_value() ||
         std::any_of(objects.begin(), objects.end(), [](const SceneObject& o) {
           return o.material.has_value() ||
                  std::any_of(o.parts.begin(), o.parts.end(),
                              [](const ObjectPart& p) { return p.material.has_value(); });
         });
}

}  // namespace gazelight::scene
