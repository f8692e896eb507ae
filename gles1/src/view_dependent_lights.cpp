// The C API of gazelight/gles1/view_dependent.h: one light through the same controller loops the
// frame loop runs over all of a scene's lights (lighting/view_dependent.hpp).
#include "gazelight/gles1/view_dependent.h"

#include <array>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "gazelight/lighting/view_dependent.hpp"

namespace {

gazelight::lighting::ViewerCamera viewer_of(const float* view) {
  gazelight::lighting::ViewerCamera camera;
  camera.view = glm::make_mat4(view);
  const glm::mat4 eye_to_world = glm::inverse(camera.view);
  camera.position = glm::vec3(eye_to_world[3]);
  camera.direction = glm::normalize(-glm::vec3(eye_to_world[2]));
  return camera;
}

}  // namespace

// NOLINTBEGIN(readability-identifier-naming): the C API's names
extern "C" float gazelight_gaze_light_intensity(const float view[16], int kind, const float position[3],
                                                const float direction[3], float gain) {
  using gazelight::lighting::GazeLightKind;
  if (view == nullptr || kind < GAZELIGHT_GAZE_DIRECTIONAL || kind > GAZELIGHT_GAZE_SPOT) return 1.0f;
  const std::array<GazeLightKind, 1> kinds{static_cast<GazeLightKind>(kind)};
  const std::array<float, 3> p = position != nullptr
                                     ? std::array<float, 3>{position[0], position[1], position[2]}
                                     : std::array<float, 3>{};
  std::array<float, 3> d = direction != nullptr
                               ? std::array<float, 3>{direction[0], direction[1], direction[2]}
                               : std::array<float, 3>{0.0f, 0.0f, -1.0f};
  const glm::vec3 unit = glm::length(glm::vec3(d[0], d[1], d[2])) > 0.0f
                             ? glm::normalize(glm::vec3(d[0], d[1], d[2]))
                             : glm::vec3(0.0f, 0.0f, -1.0f);
  d = {unit.x, unit.y, unit.z};
  const std::array<float, 1> gains{gain}, dsc_min{gazelight::lighting::kDefaultDscMin};
  std::array<float, 1> factor{}, intensity{};
  gazelight::lighting::GazeLightsView lights{kinds,      {&p[0], 1}, {&p[1], 1}, {&p[2], 1}, {&d[0], 1},
                                             {&d[1], 1}, {&d[2], 1}, gains,      dsc_min};
  gazelight::lighting::evaluate_gaze_lights(viewer_of(view), lights, {factor, intensity});
  return intensity[0];
}

extern "C" float gazelight_beam_lamp_intensity(const float view[16], const float position[3],
                                               const float direction[3]) {
  if (view == nullptr || position == nullptr || direction == nullptr) return 1.0f;
  const glm::vec3 unit = glm::length(glm::make_vec3(direction)) > 0.0f
                             ? glm::normalize(glm::make_vec3(direction))
                             : glm::vec3(0.0f, -1.0f, 0.0f);
  const std::array<float, 1> px{position[0]}, py{position[1]}, pz{position[2]}, dx{unit.x}, dy{unit.y},
      dz{unit.z};
  namespace l = gazelight::lighting;
  const std::array<float, 1> dist_min{l::kDefaultBeamDistMin}, dist_max{l::kDefaultBeamDistMax},
      c0{l::kDefaultBeamC0}, c1{l::kDefaultBeamC1}, c2{l::kDefaultBeamC2};
  std::array<float, 1> distance_term{}, angle_term{}, intensity{};
  l::evaluate_beam_lamps(viewer_of(view), {px, py, pz, dx, dy, dz, dist_min, dist_max, c0, c1, c2},
                         {distance_term, angle_term, intensity});
  return intensity[0];
}
// NOLINTEND(readability-identifier-naming)
