#include "mtl_library.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string_view>

#include "gazelight/lighting/validation.hpp"
#include "gazelight/platform/file_input.hpp"

namespace gazelight::scene::detail {
namespace {

/// What one material's lines gave, as the check saw them (tinyobjloader does not say which keys it
/// read, and a left-out key must keep GL's default).
struct GivenKeys {
  std::string name;
  size_t line = 0;
  bool ambient = false, diffuse = false, specular = false, emission = false, shininess = false;
  bool dissolve = false, transparency = false;
  size_t diffuse_map_line = 0;
};

std::vector<std::string_view> tokens_of(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::optional<double> number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// Checks every line of an MTL text; fills `given` per material. Returns the first problem as
/// "<line>: <what>" (line 0: the whole file).
std::optional<std::pair<size_t, std::string>> check_mtl_text(std::string_view text,
                                                             std::vector<GivenKeys>& given) {
  if (text.find('\0') != std::string_view::npos)
    return std::pair<size_t, std::string>{0, "contains NUL bytes: not an MTL text file"};
  size_t line_number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const std::vector<std::string_view> tokens = tokens_of(line);
    if (tokens.empty()) continue;
    const std::string_view key = tokens[0];
    const size_t count = tokens.size() - 1;
    auto problem = [&](std::string what) {
      return std::pair<size_t, std::string>{line_number, std::move(what)};
    };
    if (key == "newmtl") {
      if (count != 1)
        return problem("newmtl needs one material name, got " + std::to_string(count) + " words");
      GivenKeys material;
      material.name = std::string(tokens[1]);
      material.line = line_number;
      for (const GivenKeys& other : given) {
        if (other.name == material.name) {
          return problem("material \"" + material.name + "\" is already defined on line " +
                         std::to_string(other.line));
        }
      }
      given.push_back(material);
      continue;
    }
    const bool known = key == "Ka" || key == "Kd" || key == "Ks" || key == "Ke" || key == "Ns" ||
                       key == "d" || key == "Tr" || key == "map_Kd";
    if (!known) continue;  // illum, Ni, Tf, other maps, ...: not part of a GL material
    if (given.empty()) return problem(std::string(key) + " before the first newmtl");
    GivenKeys& material = given.back();
    if (key == "map_Kd") {
      if (count == 0) return problem("map_Kd needs an image file name");
      if (tokens[1].front() == '-') {
        return problem("map_Kd options (" + std::string(tokens[1]) +
                       " ...) are not supported: give only the file name");
      }
      if (count != 1)
        return problem("map_Kd needs one file name (without spaces), got " + std::to_string(count) +
                       " words");
      material.diffuse_map_line = line_number;
      continue;
    }
    const bool color = key[0] == 'K';
    const size_t wanted = color ? 3 : 1;
    if (count != wanted) {
      return problem(std::string(key) + (color ? " needs 3 numbers (r g b), got " : " needs 1 number, got ") +
                     std::to_string(count));
    }
    for (size_t i = 1; i < tokens.size(); ++i) {
      const std::optional<double> value = number(tokens[i]);
      if (!value)
        return problem(std::string(key) + ": \"" + std::string(tokens[i]) + "\" is not a finite number");
      if (*value < 0.0) return problem(std::string(key) + ": " + std::string(tokens[i]) + " is negative");
      if ((key == "d" || key == "Tr") && *value > 1.0) {
        return problem(std::string(key) + ": " + std::string(tokens[i]) + " is outside [0, 1]");
      }
    }
    if (key == "Ka") material.ambient = true;
    if (key == "Kd") material.diffuse = true;
    if (key == "Ks") material.specular = true;
    if (key == "Ke") material.emission = true;
    if (key == "Ns") material.shininess = true;
    if (key == "d") material.dissolve = true;
    if (key == "Tr") material.transparency = true;
  }
  return std::nullopt;
}

glm::vec4 opaque(const tinyobj::real_t (&rgb)[3]) {
  return {rgb[0], rgb[1], rgb[2], 1.0f};
}

}  // namespace

Status read_mtl_file(const std::string& path, MtlLibrary& library) {
  Result<std::string> contents = platform::read_file(path, "MTL file", platform::kMaxMtlFileBytes);
  if (!contents) return contents.error();
  const std::string& text = *contents;

  std::vector<GivenKeys> given;
  if (auto problem = check_mtl_text(text, given)) {
    std::string message = path;
    if (problem->first > 0) message.append(":").append(std::to_string(problem->first));
    return Error{message.append(": ").append(problem->second)};
  }
  std::map<std::string, int> index_of;
  std::vector<tinyobj::material_t> parsed;
  std::string warnings;
  std::string errors;
  std::istringstream stream(text);
  try {
    tinyobj::LoadMtl(&index_of, &parsed, &stream, &warnings, &errors);
  } catch (const std::exception& e) {
    return Error{path + ": cannot read MTL file: " + e.what()};
  }
  if (parsed.size() != given.size()) return Error{path + ": cannot read MTL file: " + errors};

  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (size_t i = 0; i < parsed.size(); ++i) {
    const tinyobj::material_t& m = parsed[i];
    const GivenKeys& keys = given[i];
    const std::string origin = path + ":" + std::to_string(keys.line);
    if (library.index_of.count(keys.name) != 0) {
      return Error{origin + ": material \"" + keys.name + "\" is already defined in " +
                   library.origin[static_cast<size_t>(library.index_of[keys.name])]};
    }
    ObjMaterial material;
    material.name = keys.name;
    lighting::MaterialFace& face = material.face;
    if (keys.ambient) face.ambient = opaque(m.ambient);
    if (keys.diffuse) {
      face.diffuse = opaque(m.diffuse);
    } else if (keys.diffuse_map_line > 0) {
      face.diffuse = glm::vec4(1.0f);  // a texture alone shows as drawn
    }
    if (keys.specular) face.specular = opaque(m.specular);
    if (keys.emission) face.emission = opaque(m.emission);
    if (keys.shininess) face.shininess = std::min(m.shininess, 128.0f);
    // `d` wins over `Tr` when both are given.
    if (keys.dissolve || keys.transparency) face.diffuse.a = m.dissolve;
    if (Status valid = lighting::validate_material_face(face, "material \"" + keys.name + "\""); !valid) {
      return Error{origin + ": " + valid.error().message};
    }
    if (keys.diffuse_map_line > 0) {
      const std::filesystem::path image(m.diffuse_texname);
      material.diffuse_map = (image.is_absolute() ? image : folder / image).lexically_normal().string();
      material.diffuse_map_origin = path + ":" + std::to_string(keys.diffuse_map_line);
    }
    library.index_of.emplace(keys.name, static_cast<int>(library.materials.size()));
    library.materials.push_back(std::move(material));
    library.origin.push_back(origin);
  }
  return {};
}

}  // namespace gazelight::scene::detail
