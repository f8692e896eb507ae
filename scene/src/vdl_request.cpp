#include "gazelight/scene/vdl_request.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "json_reader.hpp"

namespace gazelight::scene {
namespace {

using detail::child_path;
using detail::JsonReader;
using detail::kAnyCoordinate;
using detail::kPositive;
using detail::NumberRange;
using detail::ObjectReader;
using nlohmann::json;

constexpr NumberRange kVerticalFieldOfView{0.0, 180.0, true, true};
constexpr NumberRange kAnyCoefficient{-1e6, 1e6, false, false};

// A direction: any non-zero vector, returned normalised.
glm::vec3 direction(const JsonReader& reader, const ObjectReader& object, std::string_view key,
                    const glm::vec3& fallback) {
  const json* value = object.find(key);
  if (value == nullptr) return fallback;
  const glm::vec3 v = reader.vec3(*value, object.path_of(key), kAnyCoordinate);
  const float length = glm::length(v);
  if (!(length > 1e-12f)) reader.fail(object.path_of(key), "must not be the zero vector");
  return v / length;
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

void read_light(const JsonReader& reader, const json& value, const std::string& path, VdlRequest& request) {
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
    reader.fail(controller_path, "expected an object, got " + detail::describe(controller_json));
  const json* type_value = controller_json.contains("type") ? &controller_json["type"] : nullptr;
  const bool beam =
      type_value != nullptr && reader.choice<bool>(*type_value, child_path(controller_path, "type"),
                                                   {{"gaze", false}, {"beam", true}});
  if (beam) {
    const ObjectReader c(reader, controller_json, controller_path,
                         {"type", "dist_min", "dist_max", "c0", "c1", "c2"});
    const float dist_min = c.number_or("dist_min", lighting::kDefaultBeamDistMin, {0.0, 1e6, false, false});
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

void read_luminous(const JsonReader& reader, const json& value, const std::string& path,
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

/// Builds the request's JSON document event by event (nlohmann's SAX interface) with two
/// differences from a whole-document parse: each element of the top-level "lights" and "luminous"
/// arrays is handed to `on_element` as soon as it is complete and then dropped, so a million lights
/// never sit in memory as JSON values, and a key repeated within one object is an error.
class StreamingDocument {
 public:
  using ElementHandler = std::function<void(bool lights, size_t index, const json& element)>;

  StreamingDocument(std::string_view text, const std::string& source, ElementHandler on_element)
      : text_(text), source_(source), on_element_(std::move(on_element)) {}

  json& root() { return root_; }

  // The SAX interface.
  bool null() { return add(json(nullptr)); }
  bool boolean(bool value) { return add(json(value)); }
  bool number_integer(json::number_integer_t value) { return add(json(value)); }
  bool number_unsigned(json::number_unsigned_t value) { return add(json(value)); }
  bool number_float(json::number_float_t value, const std::string& /*text*/) { return add(json(value)); }
  bool string(std::string& value) { return add(json(std::move(value))); }
  bool binary(json::binary_t& value) { return add(json(std::move(value))); }
  bool start_object(size_t /*size*/) { return open(json::object()); }
  bool start_array(size_t /*size*/) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& key) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(key).second) {
      throw detail::LoadError(source_ + ": " + child_path(path(), key) +
                              ": key given twice in the same object");
    }
    frame.key = std::move(key);
    return true;
  }
  bool parse_error(size_t position, const std::string& /*token*/, const nlohmann::detail::exception& error) {
    // The error's text is "[json.exception.parse_error.101] parse error at line 1, column 5: why";
    // keep only "why", since the place goes in front.
    std::string reason = error.what();
    const size_t column_at = reason.find("column ");
    const size_t colon = reason.find(": ", column_at == std::string::npos ? 0 : column_at);
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    const size_t bracket = reason.find("] ");
    if (reason.starts_with("[json.exception") && bracket != std::string::npos)
      reason = reason.substr(bracket + 2);
    if (reason.size() > 100) reason = reason.substr(0, 100) + "...";  // it may quote a huge token
    const auto [line, column] = detail::line_and_column(text_, position == 0 ? 0 : position - 1);
    throw detail::LoadError(source_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                            ": malformed JSON: " + reason);
  }

 private:
  struct Frame {
    json* value = nullptr;
    std::string key;             // the key of the member being read (objects)
    std::set<std::string> keys;  // the keys read so far (objects)
    bool streamed = false;       // a top-level "lights" or "luminous" array
    bool lights = false;
    size_t elements = 0;  // arrays: elements read so far
  };

  // Where the next value goes: the document's root, a member of the innermost object or an
  // element of the innermost array.
  json* insert(json value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& frame = frames_.back();
    if (frame.value->is_object()) return &((*frame.value)[frame.key] = std::move(value));
    ++frame.elements;
    frame.value->push_back(std::move(value));
    return &frame.value->back();
  }

  bool add(json value) {
    insert(std::move(value));
    finish_element();
    return true;
  }

  bool open(json value) {
    const bool top_level_list = frames_.size() == 1 && value.is_array() &&
                                (frames_.back().key == "lights" || frames_.back().key == "luminous");
    const bool lights = top_level_list && frames_.back().key == "lights";
    json* inserted = insert(std::move(value));
    frames_.push_back(Frame{inserted, {}, {}, top_level_list, lights, 0});
    return true;
  }

  bool close() {
    frames_.pop_back();
    finish_element();
    return true;
  }

  // Hands a completed element of a streamed array to the handler and drops it.
  void finish_element() {
    if (frames_.empty()) return;
    Frame& frame = frames_.back();
    if (!frame.streamed || frame.value->empty()) return;
    on_element_(frame.lights, frame.elements - 1, frame.value->back());
    frame.value->erase(frame.value->size() - 1);
  }

  // The JSON pointer of the innermost open object or array: each outer frame's member or element
  // that leads to the next one.
  std::string path() const {
    std::string result;
    for (size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& frame = frames_[i];
      result =
          frame.value->is_array() ? child_path(result, frame.elements - 1) : child_path(result, frame.key);
    }
    return result;
  }

  std::string_view text_;
  const std::string& source_;
  ElementHandler on_element_;
  json root_;
  std::vector<Frame> frames_;
};

}  // namespace

Result<VdlRequest> parse_vdl_request(const std::string& text, const std::string& source) {
  try {
    const JsonReader reader(source);
    VdlRequest request;
    StreamingDocument document(text, source, [&](bool lights, size_t index, const json& element) {
      const std::string path = child_path(lights ? "/lights" : "/luminous", index);
      if (lights) {
        read_light(reader, element, path, request);
      } else {
        read_luminous(reader, element, path, request);
      }
    });
    json::sax_parse(text, &document, json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
    const ObjectReader top(reader, document.root(), "", {"camera", "lights", "luminous"});
    request.camera = read_camera(reader, top.find("camera"));
    for (const char* key : {"lights", "luminous"}) {
      // The elements of an array were read while parsing; anything else is refused here.
      const json* list = top.find(key);
      if (list != nullptr && !list->is_array())
        reader.fail(top.path_of(key), "expected an array, got " + detail::describe(*list));
    }
    return request;
  } catch (const detail::LoadError& error) {
    return Error{error.what()};
  } catch (const std::exception& error) {
    // Not expected (every check names its problem), but never let it escape.
    return Error{source + ": cannot read the request: " + error.what()};
  }
}

}  // namespace gazelight::scene
