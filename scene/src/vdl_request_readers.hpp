// What a vdl-eval request may hold, key by key, on nlohmann::json values: every check, default and
// message of the request schema (docs/view-dependent-lighting.md). The streaming parser
// (vdl_request_parser.cpp) reads the common form of a light or luminous object itself, with the
// ranges below, and hands any other form to these readers, so both give the same results and the
// same messages.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "gazelight/scene/vdl_request.hpp"
#include "json_reader.hpp"

namespace gazelight::scene::detail {

inline constexpr NumberRange kAnyCoefficient{-1e6, 1e6, false, false};
inline constexpr NumberRange kBeamDistMin{0.0, 1e6, false, false};

/// `v` normalised; false for a zero vector (no direction).
bool unit_direction(const glm::vec3& v, glm::vec3& unit);

/// Element `path` ("/lights/3") of "lights": added to the request's sets and to `request.lights`.
void read_vdl_light(const JsonReader& reader, const json& value, const std::string& path,
                    VdlRequest& request);

/// Element `path` of "luminous": added to `request.luminous`.
void read_vdl_luminous(const JsonReader& reader, const json& value, const std::string& path,
                       VdlRequest& request);

/// The top level once the text is read, its "lights" and "luminous" arrays emptied (their elements
/// were read as they came): its keys, "camera" (into `request.camera`), and that the two lists are
/// arrays.
void read_vdl_top_level(const JsonReader& reader, const json& root, VdlRequest& request);

}  // namespace gazelight::scene::detail
