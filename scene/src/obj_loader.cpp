#include "gazelight/scene/obj_loader.hpp"

#include <tiny_obj_loader.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace gazelight::scene {
namespace {

/// A problem found on one line of an OBJ file.
struct LineProblem {
  size_t line = 0;
  std::string what;
};

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) {
      ++i;
    }
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') {
      ++i;
    }
    if (i > start) {
      tokens.push_back(line.substr(start, i - start));
    }
  }
  return tokens;
}

/// `text` in double quotes. (Built by appending: GCC 12 warns falsely about "literal" + std::string.)
std::string quoted(std::string_view text) {
  std::string result;
  result.reserve(text.size() + 2);
  result.append(1, '"').append(text).append(1, '"');
  return result;
}

bool parse_finite_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
  }
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(value);
}

bool parse_index(std::string_view token, long long& index) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), index);
  return ec == std::errc() && end == token.data() + token.size();
}

/// Checks every line tinyobjloader would read loosely. Returns the first problem, if any.
std::optional<LineProblem> check_obj_text(std::string_view text) {
  if (text.find('\0') != std::string_view::npos) {
    return LineProblem{0, "contains NUL bytes: not an OBJ text file"};
  }
  struct Kind {
    const char* name;
    size_t count = 0;
  };
  Kind positions{"vertex position"};
  Kind texcoords{"texture coordinate"};
  Kind normals{"normal"};
  // Positive indices may in principle refer forward; check them once the whole file is read.
  struct PendingIndex {
    size_t line;
    long long index;
    Kind* kind;
  };
  std::vector<PendingIndex> pending;
  size_t faces = 0;
  size_t line_number = 0;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    const std::vector<std::string_view> tokens = split_whitespace(line);
    if (tokens.empty()) {
      continue;
    }
    const std::string_view command = tokens[0];
    auto numbers = [&](size_t min, size_t max, const char* what) -> std::optional<LineProblem> {
      const size_t count = tokens.size() - 1;
      for (size_t i = 1; i < tokens.size(); ++i) {
        if (!parse_finite_number(tokens[i])) {
          return LineProblem{line_number, quoted(tokens[i]) + " is not a finite number"};
        }
      }
      if (count < min || count > max) {
        return LineProblem{line_number, std::string(what) + " needs " + std::to_string(min) +
                                            (min == max ? "" : " to " + std::to_string(max)) +
                                            " numbers, got " + std::to_string(count)};
      }
      return std::nullopt;
    };
    if (command == "v") {
      // x y z, optionally w or an r g b colour.
      if (auto problem = numbers(3, 7, "a vertex (v)")) {
        return problem;
      }
      ++positions.count;
    } else if (command == "vt") {
      if (auto problem = numbers(1, 3, "a texture coordinate (vt)")) {
        return problem;
      }
      ++texcoords.count;
    } else if (command == "vn") {
      if (auto problem = numbers(3, 3, "a normal (vn)")) {
        return problem;
      }
      ++normals.count;
    } else if (command == "f") {
      if (tokens.size() < 4) {
        return LineProblem{line_number,
                           "a face (f) needs at least 3 vertices, got " + std::to_string(tokens.size() - 1)};
      }
      for (size_t i = 1; i < tokens.size(); ++i) {
        // v, v/vt, v//vn or v/vt/vn
        const std::string_view ref = tokens[i];
        std::vector<std::string_view> fields;
        for (size_t field_start = 0;;) {
          const size_t slash = ref.find('/', field_start);
          fields.push_back(
              ref.substr(field_start, slash == std::string_view::npos ? slash : slash - field_start));
          if (slash == std::string_view::npos) {
            break;
          }
          field_start = slash + 1;
        }
        const bool well_formed = fields.size() <= 3 && !fields[0].empty() &&
                                 !(fields.size() == 2 && fields[1].empty()) &&
                                 !(fields.size() == 3 && fields[2].empty());
        if (!well_formed) {
          return LineProblem{line_number,
                             "face vertex " + quoted(ref) + " is not of the form v, v/vt, v//vn or v/vt/vn"};
        }
        Kind* kinds[3] = {&positions, &texcoords, &normals};
        for (size_t part = 0; part < fields.size(); ++part) {
          if (fields[part].empty()) {
            continue;  // the missing vt of v//vn
          }
          long long index = 0;
          if (!parse_index(fields[part], index) || index == 0) {
            return LineProblem{line_number,
                               "face vertex " + quoted(ref) + " has an index that is not a non-zero integer"};
          }
          Kind& kind = *kinds[part];
          if (index < 0) {
            // Relative to the ones read so far.
            if (static_cast<long long>(kind.count) + index < 0) {
              return LineProblem{line_number, std::string(kind.name) + " index " + std::to_string(index) +
                                                  " reaches before the first one (" +
                                                  std::to_string(kind.count) + " so far)"};
            }
          } else if (static_cast<size_t>(index) > kind.count) {
            pending.push_back({line_number, index, &kind});
          }
        }
      }
      ++faces;
    }
    // Everything else (o, g, s, usemtl, mtllib, l, p, ...) does not affect the triangles we read.
  }
  for (const PendingIndex& p : pending) {
    if (static_cast<size_t>(p.index) > p.kind->count) {
      return LineProblem{p.line, std::string(p.kind->name) + " index " + std::to_string(p.index) +
                                     " is out of range (the file has " + std::to_string(p.kind->count) + ")"};
    }
  }
  if (positions.count > std::numeric_limits<uint32_t>::max() / 2) {
    return LineProblem{0, "too many vertices"};
  }
  if (faces == 0) {
    return LineProblem{0, "contains no faces (f lines)"};
  }
  return std::nullopt;
}

struct IndexKey {
  int position, texcoord, normal;
  bool operator==(const IndexKey&) const = default;
};
struct IndexKeyHash {
  size_t operator()(const IndexKey& k) const {
    return std::hash<long long>()((static_cast<long long>(k.position) * 73856093) ^
                                  (static_cast<long long>(k.texcoord) * 19349663) ^
                                  (static_cast<long long>(k.normal) * 83492791));
  }
};

}  // namespace

Result<Mesh> parse_obj(const std::string& text, const std::string& name) {
  if (auto problem = check_obj_text(text)) {
    std::string message = name;
    if (problem->line > 0) {
      message.append(":").append(std::to_string(problem->line));
    }
    return Error{message.append(": ").append(problem->what)};
  }
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings;
  std::string errors;
  std::istringstream stream(text);
  bool parsed = false;
  try {
    // No material reader: mtllib lines are skipped (materials come from the scene file).
    parsed = tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &stream, nullptr,
                              /*triangulate=*/true, /*default_vcols_fallback=*/false);
  } catch (const std::exception& e) {
    return Error{name + ": cannot read OBJ: " + e.what()};
  }
  if (!parsed) {
    return Error{name + ": cannot read OBJ: " + (errors.empty() ? std::string("unknown error") : errors)};
  }

  Mesh mesh;
  std::unordered_map<IndexKey, uint32_t, IndexKeyHash> vertex_of;
  bool every_vertex_has_normal = true;
  const size_t position_count = attrib.vertices.size() / 3;
  const size_t texcoord_count = attrib.texcoords.size() / 2;
  const size_t normal_count = attrib.normals.size() / 3;
  for (const tinyobj::shape_t& shape : shapes) {
    for (const tinyobj::index_t& index : shape.mesh.indices) {
      // The line check above guarantees these; stay safe if tinyobjloader disagrees.
      // Texture coordinate and normal indices are -1 when a face vertex has none.
      auto optional_out_of_range = [](int i, size_t count) {
        return i < -1 || (i >= 0 && static_cast<size_t>(i) >= count);
      };
      if (index.vertex_index < 0 || static_cast<size_t>(index.vertex_index) >= position_count ||
          optional_out_of_range(index.texcoord_index, texcoord_count) ||
          optional_out_of_range(index.normal_index, normal_count)) {
        return Error{name + ": cannot read OBJ: a face index is out of range"};
      }
      const IndexKey key{index.vertex_index, index.texcoord_index, index.normal_index};
      auto [it, inserted] = vertex_of.emplace(key, static_cast<uint32_t>(mesh.positions.size()));
      if (inserted) {
        const auto p = static_cast<size_t>(index.vertex_index) * 3;
        mesh.positions.emplace_back(attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]);
        if (index.texcoord_index >= 0) {
          const auto t = static_cast<size_t>(index.texcoord_index) * 2;
          mesh.uvs.emplace_back(attrib.texcoords[t], attrib.texcoords[t + 1]);
        } else {
          mesh.uvs.emplace_back(0.0f, 0.0f);
        }
        glm::vec3 normal(0.0f);
        if (index.normal_index >= 0) {
          const auto n = static_cast<size_t>(index.normal_index) * 3;
          normal = glm::vec3(attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]);
        }
        const float length = glm::length(normal);
        every_vertex_has_normal = every_vertex_has_normal && length > 0.0f;
        mesh.normals.push_back(length > 0.0f ? normal / length : normal);
      }
      mesh.indices.push_back(it->second);
    }
  }
  if (mesh.indices.empty()) {
    return Error{name + ": contains no faces with at least 3 vertices"};
  }
  if (!every_vertex_has_normal) {
    compute_smooth_normals(mesh);
  }
  return mesh;
}

Result<Mesh> load_obj(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return Error{path + ": cannot open OBJ file: " + std::strerror(errno)};
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) {
    return Error{path + ": cannot read OBJ file"};
  }
  return parse_obj(contents.str(), path);
}

}  // namespace gazelight::scene
