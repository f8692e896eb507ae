#include "gazelight/scene/obj_loader.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>
#include "gazelight/platform/file_input.hpp"
#include "mtl_library.hpp"

namespace gazelight::scene {
namespace {

/// Vertices one face may have (tinyobjloader counts a face's vertices in a byte).
constexpr size_t kMaxFaceVertices = 255;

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

/// A name an OBJ line gives (mtllib file, usemtl material), with its line.
struct NamedLine {
  std::string name;
  size_t line = 0;
};

/// What the check found besides problems: the MTL libraries and materials the file names.
struct ObjFacts {
  std::vector<NamedLine> mtllibs;
  std::vector<NamedLine> usemtls;
};

/// Checks every line tinyobjloader would read loosely. Returns the first problem, if any.
std::optional<LineProblem> check_obj_text(std::string_view text, ObjFacts& facts) {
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
  // Vertex colours are all or nothing: the first v line with one and the first without.
  size_t first_colored = 0;
  size_t first_plain = 0;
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
      const size_t count = tokens.size() - 1;
      if (count < 3 || count == 5 || count > 6) {
        return LineProblem{line_number,
                           "a vertex (v) needs 3 (x y z), 4 (x y z w) or 6 (x y z r g b) numbers, got " +
                               std::to_string(count)};
      }
      if (auto problem = numbers(3, 6, "a vertex (v)")) {
        return problem;
      }
      if (count == 6) {
        for (size_t i = 4; i < tokens.size(); ++i) {
          double channel = 0.0;
          std::from_chars(tokens[i].data() + (tokens[i].front() == '+' ? 1 : 0),
                          tokens[i].data() + tokens[i].size(), channel);
          if (channel < 0.0 || channel > 1.0) {
            return LineProblem{line_number, "vertex colour " + quoted(tokens[i]) + " is outside [0, 1]"};
          }
        }
      }
      size_t& first = count == 6 ? first_colored : first_plain;
      if (first == 0) first = line_number;
      if (first_colored > 0 && first_plain > 0) {
        return LineProblem{line_number, "vertex colours must be given for every vertex or none: line " +
                                            std::to_string(first_colored) + " has one, line " +
                                            std::to_string(first_plain) + " has none"};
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
      if (tokens.size() - 1 > kMaxFaceVertices) {
        return LineProblem{line_number, "a face (f) has " + std::to_string(tokens.size() - 1) +
                                            " vertices; at most " + std::to_string(kMaxFaceVertices) +
                                            " are supported (split the polygon)"};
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
    } else if (command == "mtllib") {
      if (tokens.size() < 2) return LineProblem{line_number, "mtllib needs at least one MTL file name"};
      for (size_t i = 1; i < tokens.size(); ++i)
        facts.mtllibs.push_back({std::string(tokens[i]), line_number});
    } else if (command == "usemtl") {
      if (tokens.size() != 2) {
        return LineProblem{line_number, "usemtl needs one material name, got " +
                                            std::to_string(tokens.size() - 1) + " words"};
      }
      facts.usemtls.push_back({std::string(tokens[1]), line_number});
    }
    // Everything else (o, g, s, l, p, ...) does not affect the triangles we read.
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

namespace {

std::string located(const std::string& name, size_t line, const std::string& what) {
  std::string message = name;
  if (line > 0) message.append(":").append(std::to_string(line));
  return message.append(": ").append(what);
}

/// Hands tinyobjloader the names of the materials read beforehand (read_mtl_file()), so that it
/// numbers each face's material as `library` does; the values themselves come from the library.
class KnownMaterials : public tinyobj::MaterialReader {
 public:
  explicit KnownMaterials(const detail::MtlLibrary& library) : library_(library) {}
  bool operator()(const std::string& /*file*/, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* index_of, std::string* /*warnings*/,
                  std::string* /*errors*/) override {
    *index_of = library_.index_of;
    materials->resize(library_.materials.size());
    return true;
  }

 private:
  const detail::MtlLibrary& library_;
};

/// The checked text read by tinyobjloader: triangles, and per triangle its material (−1 none).
struct ParsedObj {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
};

Result<ParsedObj> read_checked(const std::string& text, const std::string& name,
                               tinyobj::MaterialReader* materials) {
  ParsedObj parsed;
  std::vector<tinyobj::material_t> unused;
  std::string warnings;
  std::string errors;
  std::istringstream stream(text);
  bool ok = false;
  try {
    ok = tinyobj::LoadObj(&parsed.attrib, &parsed.shapes, &unused, &warnings, &errors, &stream, materials,
                          /*triangulate=*/false, /*default_vcols_fallback=*/false);
  } catch (const std::exception& e) {
    return Error{name + ": cannot read OBJ: " + e.what()};
  }
  if (!ok)
    return Error{name + ": cannot read OBJ: " + (errors.empty() ? std::string("unknown error") : errors)};
  return parsed;
}

/// The mesh of the triangles whose material is `material` (any material when `all`), appended to
/// `mesh` as its vertices and indices from its current end. Returns false when tinyobjloader gave an
/// index the line check did not expect.
bool append_triangles(const ParsedObj& parsed, bool all, int material, Mesh& mesh,
                      bool& every_vertex_has_normal) {
  const tinyobj::attrib_t& attrib = parsed.attrib;
  std::unordered_map<IndexKey, uint32_t, IndexKeyHash> vertex_of;
  const size_t position_count = attrib.vertices.size() / 3;
  const size_t texcoord_count = attrib.texcoords.size() / 2;
  const size_t normal_count = attrib.normals.size() / 3;
  const bool colored = attrib.colors.size() == attrib.vertices.size() && !attrib.colors.empty();
  // The mesh vertex of one face corner (created on first use), or −1 for an index the line check
  // should have refused: stay safe if tinyobjloader disagrees. Texture coordinate and normal
  // indices are −1 when a face vertex has none.
  auto vertex = [&](const tinyobj::index_t& index) -> int64_t {
    auto optional_out_of_range = [](int i, size_t count) {
      return i < -1 || (i >= 0 && static_cast<size_t>(i) >= count);
    };
    if (index.vertex_index < 0 || static_cast<size_t>(index.vertex_index) >= position_count ||
        optional_out_of_range(index.texcoord_index, texcoord_count) ||
        optional_out_of_range(index.normal_index, normal_count)) {
      return -1;
    }
    const IndexKey key{index.vertex_index, index.texcoord_index, index.normal_index};
    auto [it, inserted] = vertex_of.emplace(key, static_cast<uint32_t>(mesh.positions.size()));
    if (inserted) {
      const auto p = static_cast<size_t>(index.vertex_index) * 3;
      mesh.positions.emplace_back(attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]);
      if (colored)
        mesh.colors.emplace_back(attrib.colors[p], attrib.colors[p + 1], attrib.colors[p + 2], 1.0f);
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
    return it->second;
  };
  for (const tinyobj::shape_t& shape : parsed.shapes) {
    const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
    const std::vector<unsigned char>& corners = shape.mesh.num_face_vertices;
    size_t first = 0;
    for (size_t face = 0; face < corners.size(); first += corners[face], ++face) {
      const int face_material = face < shape.mesh.material_ids.size() ? shape.mesh.material_ids[face] : -1;
      if (!all && face_material != material) continue;
      if (first + corners[face] > indices.size()) return false;
      // A fan from the first corner: linear in the corners, and exact for the convex polygons OBJ
      // exporters write (as GL_POLYGON assumes).
      for (size_t k = 1; k + 1 < corners[face]; ++k) {
        for (const size_t corner : {first, first + k, first + k + 1}) {
          const int64_t v = vertex(indices[corner]);
          if (v < 0) return false;
          mesh.indices.push_back(static_cast<uint32_t>(v));
        }
      }
    }
  }
  return true;
}

Result<Mesh> finish(Mesh mesh, bool every_vertex_has_normal, const std::string& name) {
  if (mesh.indices.empty()) return Error{name + ": contains no faces with at least 3 vertices"};
  if (!every_vertex_has_normal) compute_smooth_normals(mesh);
  return mesh;
}

Result<std::string> read_obj_file(const std::string& path) {
  return platform::read_file(path, "OBJ file", platform::kMaxObjFileBytes);
}

}  // namespace

Result<Mesh> parse_obj(const std::string& text, const std::string& name) {
  ObjFacts facts;
  if (auto problem = check_obj_text(text, facts)) return Error{located(name, problem->line, problem->what)};
  // No material reader: mtllib lines are skipped (materials come from the scene file).
  Result<ParsedObj> parsed = read_checked(text, name, nullptr);
  if (!parsed.ok()) return parsed.error();
  Mesh mesh;
  bool every_vertex_has_normal = true;
  if (!append_triangles(parsed.value(), true, -1, mesh, every_vertex_has_normal)) {
    return Error{name + ": cannot read OBJ: a face index is out of range"};
  }
  return finish(std::move(mesh), every_vertex_has_normal, name);
}

Result<Mesh> load_obj(const std::string& path) {
  Result<std::string> text = read_obj_file(path);
  if (!text.ok()) return text.error();
  return parse_obj(text.value(), path);
}

Result<ObjModel> load_obj_model(const std::string& path) {
  Result<std::string> text = read_obj_file(path);
  if (!text.ok()) return text.error();
  ObjFacts facts;
  if (auto problem = check_obj_text(text.value(), facts))
    return Error{located(path, problem->line, problem->what)};

  detail::MtlLibrary library;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (const NamedLine& mtllib : facts.mtllibs) {
    const std::filesystem::path file(mtllib.name);
    const std::string mtl = (file.is_absolute() ? file : folder / file).lexically_normal().string();
    if (Status read = detail::read_mtl_file(mtl, library); !read.ok()) {
      return Error{located(path, mtllib.line, "mtllib " + mtllib.name + ": " + read.error().message)};
    }
  }
  for (const NamedLine& usemtl : facts.usemtls) {
    if (library.index_of.count(usemtl.name) == 0) {
      return Error{located(
          path, usemtl.line,
          "usemtl " + usemtl.name + ": no such material in " +
              (facts.mtllibs.empty() ? std::string("the file (it names no mtllib)") : "its MTL files"))};
    }
  }
  KnownMaterials reader(library);
  Result<ParsedObj> parsed = read_checked(text.value(), path, &reader);
  if (!parsed.ok()) return parsed.error();

  // The materials the faces use, in first-use order.
  std::vector<int> used;
  for (const tinyobj::shape_t& shape : parsed->shapes) {
    for (const int material : shape.mesh.material_ids) {
      if (std::find(used.begin(), used.end(), material) == used.end()) used.push_back(material);
    }
  }
  ObjModel model;
  model.materials = std::move(library.materials);
  bool every_vertex_has_normal = true;
  if (used.size() <= 1) {
    model.single_material = used.empty() ? -1 : used.front();
    if (!append_triangles(parsed.value(), true, -1, model.mesh, every_vertex_has_normal)) {
      return Error{path + ": cannot read OBJ: a face index is out of range"};
    }
  } else {
    for (const int material : used) {
      MeshPart part;
      part.first_vertex = static_cast<uint32_t>(model.mesh.positions.size());
      part.first_index = static_cast<uint32_t>(model.mesh.indices.size());
      part.material = material;
      if (!append_triangles(parsed.value(), false, material, model.mesh, every_vertex_has_normal)) {
        return Error{path + ": cannot read OBJ: a face index is out of range"};
      }
      part.vertex_count = static_cast<uint32_t>(model.mesh.positions.size()) - part.first_vertex;
      part.index_count = static_cast<uint32_t>(model.mesh.indices.size()) - part.first_index;
      model.mesh.parts.push_back(part);
    }
  }
  Result<Mesh> mesh = finish(std::move(model.mesh), every_vertex_has_normal, path);
  if (!mesh.ok()) return mesh.error();
  model.mesh = std::move(mesh.value());
  return model;
}

}  // namespace gazelight::scene
