// JSON → lighting state, with GL's parameter names and defaults (used by `gazelight light-eval` and
// by the scene loader).
//
//   material / back material: { "ambient": [r,g,b,a], "diffuse": [..4], "specular": [..4],
//                               "emission": [..4], "shininess": s }
//   light model:  { "ambient": [..4], "local_viewer": bool, "two_side": bool, "separate_specular": bool }
//   light:        { "ambient": [..4], "diffuse": [..4], "specular": [..4], "position": [x,y,z,w],
//                   "spot_direction": [x,y,z], "spot_exponent": e, "spot_cutoff": c,
//                   "constant_attenuation": k0, "linear_attenuation": k1, "quadratic_attenuation": k2 }
//   colour material: { "enabled": bool, "face": "front" | "back" | "front_and_back",
//                      "mode": "ambient" | "diffuse" | "specular" | "emission" | "ambient_and_diffuse" }
// Every key is optional and defaults to GL's value (a light's colours default to GL_LIGHT0's only
// when is_light0). Materials and lights may carry a "name" string, used in error messages. Unknown
// keys are errors (a typo would otherwise silently give a default) unless listed in `extra_keys`,
// which lets the scene format add its own keys (e.g. what a light is attached to).
//
// Every error names the JSON path (and the name, if any) and what was wrong, e.g.
//   /lights/1 ("head lamp"): spot_cutoff is 95, must be in [0, 90] or exactly 180
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "gazelight/core/result.hpp"
#include "gazelight/lighting/types.hpp"

namespace gazelight::scene {

using ExtraKeys = std::initializer_list<std::string_view>;

/// `path` is the node's JSON pointer (e.g. "/material"), used in error messages. Keys the node
/// leaves out keep their value in `base` (GL's defaults unless given).
Result<lighting::MaterialFace> parse_material_face(const nlohmann::json& node, const std::string& path,
                                                   ExtraKeys extra_keys = {},
                                                   const lighting::MaterialFace& base = {});
Result<lighting::LightModel> parse_light_model(const nlohmann::json& node, const std::string& path,
                                               ExtraKeys extra_keys = {});
Result<lighting::Light> parse_light(const nlohmann::json& node, const std::string& path, bool is_light0,
                                    ExtraKeys extra_keys = {});
Result<lighting::ColorMaterial> parse_color_material(const nlohmann::json& node, const std::string& path);

/// "path (\"name\")" when the object has a "name" string, else "path": how errors name an object.
std::string describe_object(const nlohmann::json& node, const std::string& path);

}  // namespace gazelight::scene
