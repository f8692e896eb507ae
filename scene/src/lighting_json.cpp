#include "gazelight/scene/lighting_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "gazelight/lighting/validation.hpp"

namespace gazelight::scene {
namespace {

using nlohmann::json;

std::string type_name(const json& node) {
  return node.type_name();
}

Status check_object(const json& node, const std::string& path, std::initializer_list<std::string_view> keys,
                    ExtraKeys extra_keys) {
  if (!node.is_object()) return Error{path + ": expected an object, got " + type_name(node)};
  for (const auto& item : node.items()) {
    bool known = false;
    for (std::string_view key : keys) known = known || item.key() == key;
    for (std::string_view key : extra_keys) known = known || item.key() == key;
    if (!known) {
      std::string list;
      for (std::string_view key : keys) list += (list.empty() ? "" : ", ") + std::string(key);
      return Error{path + ": unknown key \"" + item.key() + "\" (expected one of: " + list + ")"};
    }
  }
  if (node.contains("name") && !node["name"].is_string()) {
    return Error{path + "/name: expected a string, got " + type_name(node["name"])};
  }
  return {};
}

// A JSON number as float. Values beyond float's range become ±inf, which validation reports.
Result<float> read_number(const json& node, const std::string& path) {
  if (!node.is_number()) return Error{path + ": expected a number, got " + type_name(node)};
  return static_cast<float>(node.get<double>());
}

Status read_float(const json& object, const char* key, const std::string& path, float& out) {
  if (!object.contains(key)) return {};
  Result<float> value = read_number(object[key], path + "/" + key);
  if (!value) return value.error();
  out = *value;
  return {};
}

template <int N>
Status read_vector(const json& object, const char* key, const std::string& path, float* out) {
  if (!object.contains(key)) return {};
  const json& node = object[key];
  const std::string here = path + "/" + key;
  if (!node.is_array() || node.size() != N) {
    return Error{here + ": expected an array of " + std::to_string(N) + " numbers, got " +
                 (node.is_array() ? "an array of " + std::to_string(node.size()) : type_name(node))};
  }
  for (int i = 0; i < N; ++i) {
    Result<float> value = read_number(node[static_cast<size_t>(i)], here + "/" + std::to_string(i));
    if (!value) return value.error();
    out[i] = *value;
  }
  return {};
}

Status read_bool(const json& object, const char* key, const std::string& path, bool& out) {
  if (!object.contains(key)) return {};
  if (!object[key].is_boolean())
    return Error{path + "/" + key + ": expected true or false, got " + type_name(object[key])};
  out = object[key].get<bool>();
  return {};
}

}  // namespace

std::string describe_object(const nlohmann::json& node, const std::string& path) {
  if (node.is_object() && node.contains("name") && node["name"].is_string()) {
    return path + " (\"" + node["name"].get<std::string>() + "\")";
  }
  return path;
}

Result<lighting::MaterialFace> parse_material_face(const nlohmann::json& node, const std::string& path,
                                                   ExtraKeys extra_keys, const lighting::MaterialFace& base) {
  if (Status s = check_object(node, path, {"name", "ambient", "diffuse", "specular", "emission", "shininess"},
                              extra_keys);
      !s) {
    return s.error();
  }
  lighting::MaterialFace face = base;
  for (const Status& s : {read_vector<4>(node, "ambient", path, &face.ambient.x),
                          read_vector<4>(node, "diffuse", path, &face.diffuse.x),
                          read_vector<4>(node, "specular", path, &face.specular.x),
                          read_vector<4>(node, "emission", path, &face.emission.x),
                          read_float(node, "shininess", path, face.shininess)}) {
    if (!s) return s.error();
  }
  if (Status s = lighting::validate_material_face(face, describe_object(node, path)); !s) return s.error();
  return face;
}

Result<lighting::LightModel> parse_light_model(const nlohmann::json& node, const std::string& path,
                                               ExtraKeys extra_keys) {
  if (Status s =
          check_object(node, path, {"ambient", "local_viewer", "two_side", "separate_specular"}, extra_keys);
      !s) {
    return s.error();
  }
  lighting::LightModel model;
  bool separate = false;
  for (const Status& s : {read_vector<4>(node, "ambient", path, &model.ambient.x),
                          read_bool(node, "local_viewer", path, model.local_viewer),
                          read_bool(node, "two_side", path, model.two_side),
                          read_bool(node, "separate_specular", path, separate)}) {
    if (!s) return s.error();
  }
  model.color_control =
      separate ? lighting::ColorControl::kSeparateSpecular : lighting::ColorControl::kSingleColor;
  if (Status s = lighting::validate_light_model(model, path); !s) return s.error();
  return model;
}

Result<lighting::Light> parse_light(const nlohmann::json& node, const std::string& path, bool is_light0,
                                    ExtraKeys extra_keys) {
  if (Status s = check_object(
          node, path,
          {"name", "ambient", "diffuse", "specular", "position", "spot_direction", "spot_exponent",
           "spot_cutoff", "constant_attenuation", "linear_attenuation", "quadratic_attenuation"},
          extra_keys);
      !s) {
    return s.error();
  }
  lighting::Light light = lighting::Light::gl_default(is_light0);
  for (const Status& s : {read_vector<4>(node, "ambient", path, &light.ambient.x),
                          read_vector<4>(node, "diffuse", path, &light.diffuse.x),
                          read_vector<4>(node, "specular", path, &light.specular.x),
                          read_vector<4>(node, "position", path, &light.position.x),
                          read_vector<3>(node, "spot_direction", path, &light.spot_direction.x),
                          read_float(node, "spot_exponent", path, light.spot_exponent),
                          read_float(node, "spot_cutoff", path, light.spot_cutoff),
                          read_float(node, "constant_attenuation", path, light.constant_attenuation),
                          read_float(node, "linear_attenuation", path, light.linear_attenuation),
                          read_float(node, "quadratic_attenuation", path, light.quadratic_attenuation)}) {
    if (!s) return s.error();
  }
  if (Status s = lighting::validate_light(light, describe_object(node, path)); !s) return s.error();
  return light;
}

Result<lighting::ColorMaterial> parse_color_material(const nlohmann::json& node, const std::string& path) {
  if (Status s = check_object(node, path, {"enabled", "face", "mode"}, {}); !s) return s.error();
  lighting::ColorMaterial cm;
  if (Status s = read_bool(node, "enabled", path, cm.enabled); !s) return s.error();
  if (node.contains("face")) {
    const json& face = node["face"];
    const std::string value = face.is_string() ? face.get<std::string>() : "";
    if (value == "front") {
      cm.faces = lighting::Faces::kFront;
    } else if (value == "back") {
      cm.faces = lighting::Faces::kBack;
    } else if (value == "front_and_back") {
      cm.faces = lighting::Faces::kFrontAndBack;
    } else {
      return Error{path + "/face: expected \"front\", \"back\" or \"front_and_back\", got " + face.dump()};
    }
  }
  if (node.contains("mode")) {
    const json& mode = node["mode"];
    const std::string value = mode.is_string() ? mode.get<std::string>() : "";
    static const std::pair<const char*, lighting::ColorMaterialMode> kModes[] = {
        {"ambient", lighting::ColorMaterialMode::kAmbient},
        {"diffuse", lighting::ColorMaterialMode::kDiffuse},
        {"specular", lighting::ColorMaterialMode::kSpecular},
        {"emission", lighting::ColorMaterialMode::kEmission},
        {"ambient_and_diffuse", lighting::ColorMaterialMode::kAmbientAndDiffuse}};
    bool found = false;
    for (const auto& [name, m] : kModes) {
      if (value == name) {
        cm.mode = m;
        found = true;
      }
    }
    if (!found) {
      return Error{path +
                   "/mode: expected \"ambient\", \"diffuse\", \"specular\", \"emission\" or "
                   "\"ambient_and_diffuse\", got " +
                   mode.dump()};
    }
  }
  return cm;
}

}  // namespace gazelight::scene
