#include "vdl_request_readers.hpp"

#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace gazelight::scene::detail {
namespace {

constexpr NumberRange kVerticalFieldOfView{0.0, 180.0, true, true};

// A direction: any non-zero vector, returned normalised.
glm::vec3 direction(const JsonReader& reader, const ObjectReader& object, std::string_view key,
                    const glm::vec3& fallback) {
  const json* value = object.find(key);
  if (value == nullptr) return fallback;
  glm::vec3 unit;
  if (!unit_direction(reader.vec3(*value, object.path_of(key), kAnyCoordinate), unit))
    reader.fail(object.path_of(key), "must not be the zero vector");
  return unit;
}

glm::vec3 point(const JsonReader& reader, const ObjectReader& object, std::string_view key) {
  const json* value = object.find(key);
  return value == nullptr ? glm::vec3(0.0f) : reader.vec3(*value, object.path_of(key), kAnyCoordinate);
}

lighting::ViewerCamera read_camera(const JsonReader& reader, const json* value) {
  lighting::ViewerCamera camera;
  static const json kEmpty = json::object();
  const ObjectReader object(reader, value != nullptr ? *value : kEmpty, "/camera",
                            {"position", "direction", "up", "fov_y", "aspect", "near", "far"});
  camera.position = point(reader, object, "position");
  camera.direction = direction(reader, object, "direction", {0.0f, 0.0f, -1.0f});
  const glm::vec3 up = direction(reader, object, "up", {0.0f, 1.0f, 0.0f});
  if (glm::length(glm::cross(camera.direction, up)) < 1e-6f) {
    reader.fail(object.path_of("up"), "must not be parallel to the camera direction");
  }
  const float fov_y = object.number_or("fov_y", 45.0f, kVerticalFieldOfView);
  const float aspect = object.number_or("aspect", 4.0f / 3.0f, kPositive);
  const float near_plane = object.number_or("near", 0.1f, kPositive);
  const float far_plane = object.number_or("far", 1000.0f, kPositive);
  if (!(far_plane > near_plane)) reader.fail(object.path_of("far"), "must be greater than near");
  camera.view = glm::lookAt(camera.position, camera.position + camera.direction, up);
  camera.projection = glm::perspective(glm::radians(fov_y), aspect, near_plane, far_plane);
  return camera;
}

}  // namespace

bool unit_direction(const glm::vec3& v, glm::vec3& unit) {
  const float length = glm::length(v);
  if (!(length > 1e-12f)) return false;
  unit = v / length;
  return true;
}

void read_vdl_light(const JsonReader& reader, const json& value, const std::string& path,
                    VdlRequest& request) {
  const ObjectReader light(reader, value, path, {"kind", "position", "direction", "controller"});
  const json* kind_value = light.find("kind");
  const auto kind = kind_value == nullptr ? lighting::GazeLightKind::kPoint
                                          : reader.choice<lighting::GazeLightKind>(
                                                *kind_value, light.path_of("kind"),
                                                {{"directional", lighting::GazeLightKind::kDirectional},
                                                 {"point", lighting::GazeLightKind::kPoint},
                                                 {"spot", lighting::GazeLightKind::kSpot}});
  const glm::vec3 position = point(reader, light, "position");
  const glm::vec3 dir = direction(reader, light, "direction", {0.0f, 0.0f, -1.0f});
  static const json kGaze = json{{"type", "gaze"}};
  const json* controller_value = light.find("controller");
  const std::string controller_path = light.path_of("controller");
  const json& controller_json = controller_value != nullptr ? *controller_value : kGaze;
  if (!controller_json.is_object())
    reader.fail(controller_path, "expected an object, got " + describe(controller_json));
  const json* type_value = controller_json.contains("type") ? &controller_json["type"] : nullptr;
  const bool beam =
      type_value != nullptr && reader.choice<bool>(*type_value, child_path(controller_path, "type"),
                                                   {{"gaze", false}, {"beam", true}});
  if (beam) {
    const ObjectReader c(reader, controller_json, controller_path,
                         {"type", "dist_min", "dist_max", "c0", "c1", "c2"});
    const float dist_min = c.number_or("dist_min", lighting::kDefaultBeamDistMin, kBeamDistMin);
    const float dist_max = c.number_or("dist_max", lighting::kDefaultBeamDistMax, kPositive);
    if (!(dist_max > dist_min)) reader.fail(c.path_of("dist_max"), "must be greater than dist_min");
    request.lights.push_back({true, request.beam_lamps.size()});
    request.beam_lamps.add(position, dir, dist_min, dist_max,
                           c.number_or("c0", lighting::kDefaultBeamC0, kAnyCoefficient),
                           c.number_or("c1", lighting::kDefaultBeamC1, kAnyCoefficient),
                           c.number_or("c2", lighting::kDefaultBeamC2, kAnyCoefficient));
    return;
  }
  const ObjectReader c(reader, controller_json, controller_path, {"type", "gain", "dsc_min"});
  request.lights.push_back({false, request.gaze_lights.size()});
  request.gaze_lights.add(kind, position, dir,
                          c.number_or("gain", lighting::kDefaultGazeGain, kAnyCoefficient),
                          c.number_or("dsc_min", lighting::kDefaultDscMin, kPositive));
}

void read_vdl_luminous(const JsonReader& reader, const json& value, const std::string& path,
                       VdlRequest& request) {
  const ObjectReader object(reader, value, path, {"center", "normal", "half_size", "c1"});
  const glm::vec3 center = point(reader, object, "center");
  const glm::vec3 normal = direction(reader, object, "normal", {0.0f, 0.0f, 1.0f});
  const json* half_size_value = object.find("half_size");
  const glm::vec2 half_size = half_size_value == nullptr
                                  ? glm::vec2(0.5f)
                                  : reader.vec2(*half_size_value, object.path_of("half_size"), kPositive);
  request.luminous.add(center, normal, half_size.x, half_size.y,
                       object.number_or("c1", lighting::kDefaultLuminousC1, kAnyCoefficient));
}

void read_vdl_top_level(const JsonReader& reader, const json& root, VdlRequest& request) {
  const ObjectReader top(reader, root, "", {"camera", "lights", "luminous"});
  request.camera = read_camera(reader, top.find("camera"));
  for (const char* key : {"lights", "luminous"}) {
    // The elements of an array were read while parsing; anything else is refused here.
    const json* list = top.find(key);
    if (list != nullptr && !list->is_array())
      reader.fail(top.path_of(key), "expected an array, got " + describe(*list));
  }
}

}  // namespace gazelight::scene::detail
