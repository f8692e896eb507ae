#include "gazelight/scene/scene_loader.hpp"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <set>
#include <sstream>

#include "gazelight/platform/file_input.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/scene/authored_levels.hpp"
#include "gazelight/scene/lighting_json.hpp"
#include "gazelight/scene/obj_loader.hpp"
#include "gazelight/scene/primitives.hpp"
#include "json_reader.hpp"
#include "scene_parsers.hpp"

namespace gazelight::scene {
namespace {

using detail::json;
using detail::JsonReader;
using detail::kAnyCoordinate;
using detail::kPositive;
using detail::NumberRange;
using detail::ObjectReader;

/// Capture size of a video texture unless it names its own, and the largest side it may ask for.
constexpr glm::ivec2 kDefaultVideoSize{640, 480};
constexpr int kMaxVideoSide = 8192;

/// An object's "lod" lists at most as many levels as a frame can choose (engine/lod_selection.hpp).
constexpr size_t kMaxAuthoredLevels = 3;

/// Angles may be any finite number of degrees within the general coordinate bound.
constexpr NumberRange kFieldOfView{0.0, 180.0, true, true};

/// The memory budget's per-item costs: a vertex's attributes (position, normal, texture
/// coordinates, a colour), and the memory an OBJ file takes per byte of its text while it is read
/// and turned into a mesh.
constexpr std::uintmax_t kMemoryPerVertex = 48;
constexpr std::uintmax_t kMemoryPerObjByte = 10;

std::atomic<std::uintmax_t> g_scene_memory_limit{kDefaultSceneMemoryBytes};

enum class PrimitiveType { kBox, kSphere, kCylinder, kCone, kGrid };

class SceneParser {
 public:
  explicit SceneParser(const std::string& path)
      : reader_(path), base_directory_(std::filesystem::path(path).parent_path()) {
    scene_.source_path = path;
  }

  Scene parse(const json& root) {
    const ObjectReader top(reader_, root, "",
                           {"version", "camera", "background", "objects", "lights", "light_model", "lod",
                            "scene_graph"});  // "scene_graph": scene_graph_json.cpp
    if (const json* version = top.find("version")) {
      reader_.integer(*version, top.path_of("version"), 1, 1);
    }
    scene_.camera = parse_camera(top.require("camera"), top.path_of("camera"));
    if (const json* background = top.find("background")) {
      scene_.background = reader_.color(*background, top.path_of("background"));
    }
    const json& objects = top.require("objects");
    if (!objects.is_array()) {
      reader_.fail(top.path_of("objects"), "expected an array of objects, got " + detail::describe(objects));
    }
    check_memory_budget(objects);
    for (size_t i = 0; i < objects.size(); ++i) {
      parse_object(objects[i], detail::child_path(top.path_of("objects"), i));
    }
    // Lights and the light model are parsed by the lighting module's JSON reader (lighting_json.hpp).
    if (const json* lights = top.find("lights")) {
      if (!lights->is_array()) {
        reader_.fail(top.path_of("lights"), "expected an array of lights, got " + detail::describe(*lights));
      }
      for (size_t i = 0; i < lights->size(); ++i) {
        // As in GL, only the first light has white diffuse and specular colours by default.
        scene_.lighting.lights.push_back(
            checked(parse_light((*lights)[i], detail::child_path(top.path_of("lights"), i), i == 0)));
      }
    }
    if (const json* light_model = top.find("light_model")) {
      scene_.lighting.light_model = checked(parse_light_model(*light_model, top.path_of("light_model")));
    }
    if (const json* lod = top.find("lod")) {
      scene_.lod = parse_lod(*lod, top.path_of("lod"));
      build_levels();
    }
    // Levels an object lists are chosen per frame whether or not the file sets how ("lod" above).
    if (std::any_of(scene_.meshes.begin(), scene_.meshes.end(),
                    [](const Mesh& mesh) { return mesh.level_only_vertex_count > 0; })) {
      scene_.lod.enabled = true;
    }
    return std::move(scene_);
  }

 private:
  /// What the scene's meshes, primitives and textures will take, added up before any of them is
  /// built (primitives from their segment counts, OBJ files from their size, images from their
  /// headers), and refused when above scene_memory_limit(). Malformed entries are skipped here:
  /// parsing them reports them properly. Textures an MTL file names are counted when loaded.
  void check_memory_budget(const json& objects) {
    std::set<std::string> files;
    for (const json& object : objects) {
      if (!object.is_object()) continue;
      if (const auto primitive = object.find("primitive"); primitive != object.end()) {
        estimated_bytes_ += primitive_bytes(*primitive);
      }
      auto add_obj_file = [&](const json& name) {
        if (!name.is_string() || name.get_ref<const std::string&>().empty()) return;
        const std::string file = resolve_path(name.get<std::string>());
        std::error_code ec;
        const std::uintmax_t size = std::filesystem::file_size(file, ec);
        if (!ec && files.insert(file).second) estimated_bytes_ += size * kMemoryPerObjByte;
      };
      if (const auto mesh = object.find("mesh"); mesh != object.end()) add_obj_file(*mesh);
      if (const auto lod = object.find("lod"); lod != object.end() && lod->is_array()) {
        for (const json& level : *lod) add_obj_file(level);
      }
      if (const auto texture = object.find("texture"); texture != object.end() && texture->is_object()) {
        if (const auto image = texture->find("image");
            image != texture->end() && image->is_string() && !image->get_ref<const std::string&>().empty()) {
          const std::string file = resolve_path(image->get<std::string>());
          if (files.insert(file).second) {
            if (Result<platform::ImageInfo> info = platform::read_image_info(file); info) {
              estimated_bytes_ += texture_bytes(info->width, info->height);
            }
          }
        }
      }
    }
    check_estimate();
  }

  void check_estimate() const {
    const std::uintmax_t limit = scene_memory_limit();
    if (estimated_bytes_ > limit) {
      throw detail::LoadError(reader_.file() + ": the scene needs " +
                              platform::format_bytes(estimated_bytes_) +
                              " for meshes and textures, the limit is " + platform::format_bytes(limit) +
                              "; --max-scene-mb raises it");
    }
  }

  static std::uintmax_t texture_bytes(int width, int height) {
    return static_cast<std::uintmax_t>(width) * static_cast<std::uintmax_t>(height) * sizeof(raster::Rgba8);
  }

  static std::uintmax_t mesh_bytes(std::uintmax_t vertices, std::uintmax_t indices) {
    return vertices * kMemoryPerVertex + indices * sizeof(uint32_t);
  }

  /// A primitive's mesh size from its segment counts (clamped to their ranges; defaults when absent).
  static std::uintmax_t primitive_bytes(const json& value) {
    if (!value.is_object()) return 0;
    auto count = [&](const char* key, int fallback, int max) -> std::uintmax_t {
      const auto it = value.find(key);
      if (it == value.end() || !it->is_number()) return static_cast<std::uintmax_t>(fallback);
      const double v = it->get<double>();
      return static_cast<std::uintmax_t>(std::clamp(v, 1.0, static_cast<double>(max)));
    };
    const auto type = value.find("type");
    if (type == value.end() || !type->is_string()) return 0;
    const std::string& name = type->get_ref<const std::string&>();
    if (name == "sphere") {
      const std::uintmax_t segments = count("segments", SphereParams{}.segments, kMaxRoundSegments);
      const std::uintmax_t rings = count("rings", SphereParams{}.rings, kMaxSphereRings);
      return mesh_bytes((segments + 1) * (rings + 1), 6 * segments * rings);
    }
    if (name == "cylinder" || name == "cone") {
      const std::uintmax_t segments = count("segments", CylinderParams{}.segments, kMaxRoundSegments);
      return mesh_bytes(4 * (segments + 2), 12 * segments);
    }
    if (name == "grid") {
      std::uintmax_t x = 1;
      std::uintmax_t y = 1;
      if (const auto segments = value.find("segments"); segments != value.end()) {
        auto side = [](const json& v) {
          return v.is_number() ? static_cast<std::uintmax_t>(
                                     std::clamp(v.get<double>(), 1.0, static_cast<double>(kMaxGridSegments)))
                               : std::uintmax_t{1};
        };
        if (segments->is_array() && segments->size() == 2) {
          x = side((*segments)[0]);
          y = side((*segments)[1]);
        } else {
          x = y = side(*segments);
        }
      }
      return mesh_bytes((x + 1) * (y + 1), 6 * x * y);
    }
    return mesh_bytes(24, 36);  // a box
  }

  std::string resolve_path(const std::string& relative) const {
    const std::filesystem::path file(relative);
    return (file.is_absolute() ? file : base_directory_ / file).lexically_normal().string();
  }

  LodSettings parse_lod(const json& value, const std::string& path) const {
    const ObjectReader lod(
        reader_, value, path,
        {"min_triangles", "max_levels", "max_error", "eccentricity_deg", "radius_px", "bias", "hysteresis"});
    LodSettings settings;
    settings.enabled = true;
    settings.generation.min_triangles = static_cast<uint32_t>(
        lod.integer_or("min_triangles", static_cast<int>(settings.generation.min_triangles), 1, 1 << 30));
    settings.generation.max_levels = lod.integer_or("max_levels", settings.generation.max_levels, 1, 3);
    settings.generation.max_relative_error = lod.number_or(
        "max_error", settings.generation.max_relative_error, NumberRange{0.0, 1.0, true, false});
    // Three bounds each, increasing eccentricity and decreasing size from level to level.
    const auto bounds = [&](const char* key, std::array<float, 3>& out, bool increasing) {
      const json* given = lod.find(key);
      if (given == nullptr) return;
      const glm::vec3 values = reader_.vec3(*given, lod.path_of(key), kPositive);
      for (int k = 0; k < 3; ++k) out[static_cast<size_t>(k)] = values[k];
      for (size_t k = 1; k < 3; ++k) {
        if (increasing ? !(out[k] > out[k - 1]) : !(out[k] < out[k - 1])) {
          reader_.fail(lod.path_of(key), std::string("must be three ") +
                                             (increasing ? "increasing" : "decreasing") +
                                             " numbers, one per coarser level");
        }
      }
    };
    bounds("eccentricity_deg", settings.eccentricity_deg, true);
    if (!(settings.eccentricity_deg[2] < 180.0f)) {
      reader_.fail(lod.path_of("eccentricity_deg"), "angles must be below 180 degrees");
    }
    bounds("radius_px", settings.radius_px, false);
    settings.bias = lod.integer_or("bias", 0, -3, 3);
    settings.hysteresis =
        lod.number_or("hysteresis", settings.hysteresis, NumberRange{0.0, 0.5, false, true});
    return settings;
  }

  /// Every mesh that some object draws gets its levels (unless it has authored ones, which
  /// build_mesh_levels() keeps); the objects' per-vertex colours follow the vertices' new order.
  void build_levels() {
    std::vector<uint8_t> drawn(scene_.meshes.size(), 0);
    for (const SceneObject& object : scene_.objects) drawn[object.mesh] = 1;
    for (uint32_t m = 0; m < scene_.meshes.size(); ++m) {
      if (drawn[m] == 0) continue;
      const std::vector<uint32_t> order = build_mesh_levels(scene_.meshes[m], scene_.lod.generation);
      for (SceneObject& object : scene_.objects) {
        if (object.mesh == m) reorder_vertex_values(object.vertex_colors, order);
      }
    }
  }

  SceneCamera parse_camera(const json& value, const std::string& path) {
    const ObjectReader camera(reader_, value, path, {"position", "target", "up", "fov_y_deg", "near", "far"});
    SceneCamera result;
    result.position = reader_.vec3(camera.require("position"), camera.path_of("position"), kAnyCoordinate);
    result.target = reader_.vec3(camera.require("target"), camera.path_of("target"), kAnyCoordinate);
    if (const json* up = camera.find("up")) {
      result.up = reader_.vec3(*up, camera.path_of("up"), kAnyCoordinate);
    }
    result.fov_y_deg = camera.number_or("fov_y_deg", result.fov_y_deg, kFieldOfView);
    result.near_plane = camera.number_or("near", result.near_plane, kPositive);
    result.far_plane = camera.number_or("far", result.far_plane, kPositive);
    if (!(result.far_plane > result.near_plane)) {
      reader_.fail(camera.path_of("far"), "must be greater than near (" + std::to_string(result.near_plane) +
                                              "), got " + std::to_string(result.far_plane));
    }
    const glm::vec3 forward = result.target - result.position;
    if (glm::length(forward) < 1e-6f) {
      reader_.fail(camera.path_of("target"), "must differ from the camera position");
    }
    if (glm::length(result.up) < 1e-6f ||
        glm::length(glm::cross(glm::normalize(forward), glm::normalize(result.up))) < 1e-3f) {
      reader_.fail(camera.path_of("up"),
                   "must not be zero or parallel to the view direction (target − position)");
    }
    return result;
  }

  void parse_object(const json& value, const std::string& path) {
    const ObjectReader object(reader_, value, path,
                              {"name", "mesh", "lod", "primitive", "transform", "color", "vertex_colors",
                               "texture", "render", "material", "color_material"});
    SceneObject result;
    result.json_path = path;
    if (const json* name = object.find("name")) {
      result.name = reader_.string(*name, object.path_of("name"));
      if (result.name.empty()) {
        reader_.fail(object.path_of("name"), "expected a non-empty string");
      }
      const auto [it, inserted] = object_of_name_.emplace(result.name, path);
      if (!inserted) {
        reader_.fail(object.path_of("name"), "\"" + result.name + "\" is already the name of " + it->second);
      }
    }
    const json* mesh = object.find("mesh");
    const json* primitive = object.find("primitive");
    if ((mesh == nullptr) == (primitive == nullptr)) {
      reader_.fail(path, mesh == nullptr ? "needs either \"mesh\" (an OBJ file) or \"primitive\""
                                         : "has both \"mesh\" and \"primitive\"; give one");
    }
    if (mesh != nullptr) {
      result.mesh = load_mesh_file(*mesh, object.path_of("mesh"));
      use_authored_levels(result.mesh, resolve(*mesh, object.path_of("mesh")), object.find("lod"),
                          object.path_of("lod"), path);
    } else {
      if (object.has("lod")) {
        reader_.fail(object.path_of("lod"),
                     "lists coarser forms of a \"mesh\" (OBJ file); a primitive object has no \"mesh\"");
      }
      result.mesh = parse_primitive(*primitive, object.path_of("primitive"));
    }
    if (const json* transform = object.find("transform")) {
      result.transform = parse_transform(*transform, object.path_of("transform"));
    }
    if (const json* color = object.find("color")) {
      result.color = reader_.color(*color, object.path_of("color"));
    }
    if (const json* gradient = object.find("vertex_colors")) {
      result.vertex_colors =
          parse_vertex_colors(*gradient, object.path_of("vertex_colors"), result.mesh, result.color);
    }
    if (const json* texture = object.find("texture")) {
      result.texture = parse_texture(*texture, object.path_of("texture"));
    }
    if (const json* render = object.find("render")) {
      result.render = parse_render(*render, object.path_of("render"));
    }
    if (const json* material = object.find("material")) {
      result.material = parse_material(*material, object.path_of("material"));
    }
    if (mesh != nullptr) {
      apply_file_looks(result, object.find("vertex_colors") != nullptr, object.path_of("mesh"));
    }
    if (const json* color_material = object.find("color_material")) {
      const std::string cm_path = object.path_of("color_material");
      result.color_material = checked(parse_color_material(*color_material, cm_path));
      const bool any_material =
          result.material.has_value() || std::any_of(result.parts.begin(), result.parts.end(),
                                                     [](const ObjectPart& p) { return p.material; });
      if (!any_material) {
        reader_.fail(cm_path, "needs a \"material\" (colour material changes a lit object's material)");
      }
    }
    scene_.objects.push_back(std::move(result));
  }

  /// The value of a lighting_json.hpp parser; its errors ("<JSON pointer>: <what>") get the file name.
  template <typename T>
  T checked(Result<T> result) const {
    if (!result) {
      throw detail::LoadError(reader_.file() + ": " + result.error().message);
    }
    return std::move(result).value();
  }

  /// A GL material: the front face's parameters, and optionally "back" for the back face (which
  /// otherwise equals the front; two-sided lighting uses it).
  lighting::Material parse_material(const json& value, const std::string& path) const {
    lighting::Material material;
    material.front = checked(parse_material_face(value, path, {"back"}));
    material.back = material.front;
    if (const auto back = value.find("back"); back != value.end()) {
      // A partial back face takes the front's values for the keys it leaves out.
      material.back =
          checked(parse_material_face(*back, detail::child_path(path, "back"), {}, material.front));
    }
    return material;
  }

  /// A number (the same for every component) or an array of N numbers.
  template <int N>
  glm::vec<N, float> number_or_vector(const json& value, const std::string& path, const NumberRange& range) {
    if (value.is_number()) {
      return glm::vec<N, float>(reader_.number(value, path, range));
    }
    if constexpr (N == 2) {
      return reader_.vec2(value, path, range);
    } else {
      return reader_.vec3(value, path, range);
    }
  }

  uint32_t parse_primitive(const json& value, const std::string& path) {
    if (!value.is_object()) {
      reader_.fail(path, "expected an object, got " + detail::describe(value));
    }
    if (!value.contains("type")) {
      reader_.fail(path, "missing required key \"type\" (box, sphere, cylinder, cone or grid)");
    }
    const std::string type_path = detail::child_path(path, "type");
    const PrimitiveType type = reader_.choice<PrimitiveType>(value["type"], type_path,
                                                             {{"box", PrimitiveType::kBox},
                                                              {"sphere", PrimitiveType::kSphere},
                                                              {"cylinder", PrimitiveType::kCylinder},
                                                              {"cone", PrimitiveType::kCone},
                                                              {"grid", PrimitiveType::kGrid}});
    Mesh mesh;
    switch (type) {
      case PrimitiveType::kBox: {
        const ObjectReader box(reader_, value, path, {"type", "size"});
        BoxParams params;
        if (const json* size = box.find("size")) {
          params.size = number_or_vector<3>(*size, box.path_of("size"), kPositive);
        }
        mesh = make_box(params);
        break;
      }
      case PrimitiveType::kSphere: {
        const ObjectReader sphere(reader_, value, path, {"type", "radius", "segments", "rings"});
        SphereParams params;
        params.radius = sphere.number_or("radius", params.radius, kPositive);
        params.segments =
            sphere.integer_or("segments", params.segments, kMinRoundSegments, kMaxRoundSegments);
        params.rings = sphere.integer_or("rings", params.rings, kMinSphereRings, kMaxSphereRings);
        mesh = make_sphere(params);
        break;
      }
      case PrimitiveType::kCylinder: {
        const ObjectReader cylinder(reader_, value, path, {"type", "radius", "height", "segments", "caps"});
        CylinderParams params;
        params.radius = cylinder.number_or("radius", params.radius, kPositive);
        params.height = cylinder.number_or("height", params.height, kPositive);
        params.segments =
            cylinder.integer_or("segments", params.segments, kMinRoundSegments, kMaxRoundSegments);
        params.caps = cylinder.boolean_or("caps", params.caps);
        mesh = make_cylinder(params);
        break;
      }
      case PrimitiveType::kCone: {
        const ObjectReader cone(reader_, value, path, {"type", "radius", "height", "segments", "cap"});
        ConeParams params;
        params.radius = cone.number_or("radius", params.radius, kPositive);
        params.height = cone.number_or("height", params.height, kPositive);
        params.segments = cone.integer_or("segments", params.segments, kMinRoundSegments, kMaxRoundSegments);
        params.cap = cone.boolean_or("cap", params.cap);
        mesh = make_cone(params);
        break;
      }
      case PrimitiveType::kGrid: {
        const ObjectReader grid(reader_, value, path, {"type", "size", "segments"});
        GridParams params;
        if (const json* size = grid.find("size")) {
          params.size = number_or_vector<2>(*size, grid.path_of("size"), kPositive);
        }
        if (const json* segments = grid.find("segments")) {
          params.segments =
              segments->is_array()
                  ? reader_.ivec2(*segments, grid.path_of("segments"), kMinGridSegments, kMaxGridSegments)
                  : glm::ivec2(reader_.integer(*segments, grid.path_of("segments"), kMinGridSegments,
                                               kMaxGridSegments));
        }
        mesh = make_grid(params);
        break;
      }
    }
    scene_.meshes.push_back(std::move(mesh));
    return static_cast<uint32_t>(scene_.meshes.size() - 1);
  }

  std::string resolve(const json& value, const std::string& path) const {
    const std::string relative = reader_.string(value, path);
    if (relative.empty()) {
      reader_.fail(path, "expected a file name, got an empty string");
    }
    return resolve_path(relative);
  }

  uint32_t load_mesh_file(const json& value, const std::string& path) {
    const std::string file = resolve(value, path);
    if (const auto it = mesh_of_file_.find(file); it != mesh_of_file_.end()) {
      return it->second;
    }
    Result<ObjModel> model = load_obj_model(file);
    if (!model) {
      reader_.fail(path, model.error().message);
    }
    scene_.meshes.push_back(std::move(model->mesh));
    const auto index = static_cast<uint32_t>(scene_.meshes.size() - 1);
    mesh_of_file_.emplace(file, index);
    file_looks_.emplace(index, FileLooks{std::move(model->materials), model->single_material});
    return index;
  }

  /// The levels an object lists for its mesh (`lod`, null when absent) at `lod_path`: loaded and
  /// appended to the mesh (from OBJ file `mesh_file`) for its first object, compared with what that
  /// object listed for every later one (levels belong to the mesh, so objects sharing it agree).
  void use_authored_levels(uint32_t mesh, const std::string& mesh_file, const json* lod,
                           const std::string& lod_path, const std::string& object_path) {
    std::vector<std::string> files;
    if (lod != nullptr) {
      if (!lod->is_array() || lod->empty() || lod->size() > kMaxAuthoredLevels) {
        reader_.fail(lod_path, "expected an array of 1 to " + std::to_string(kMaxAuthoredLevels) +
                                   " OBJ files (coarser levels, finest first), got " +
                                   detail::describe(*lod));
      }
      for (size_t k = 0; k < lod->size(); ++k)
        files.push_back(resolve((*lod)[k], detail::child_path(lod_path, k)));
    }
    const auto [it, first] = level_files_.try_emplace(mesh);
    AuthoredLevelFiles& listed = it->second;
    if (!first) {
      if (files == listed.files) return;
      const std::string rule = "; objects sharing a mesh file list the same \"lod\"";
      if (files.empty()) {
        reader_.fail(object_path, "has no \"lod\", but " + listed.listed_at + " lists levels of detail for " +
                                      listed.mesh_file + rule);
      }
      reader_.fail(lod_path,
                   listed.files.empty()
                       ? listed.mesh_file + " is drawn without levels of detail by " + listed.listed_at + rule
                       : "differs from the levels of detail " + listed.listed_at + " lists for " +
                             listed.mesh_file + rule);
    }
    listed.files = files;
    listed.listed_at = lod != nullptr ? lod_path : object_path;
    listed.mesh_file = mesh_file;
    if (files.empty()) return;

    std::vector<Mesh> levels;
    size_t previous = scene_.meshes[mesh].triangle_count();
    for (size_t k = 0; k < files.size(); ++k) {
      const std::string path = detail::child_path(lod_path, k);
      Result<ObjModel> model = load_obj_model(files[k]);
      if (!model) reader_.fail(path, model.error().message);
      check_level_parts(mesh, mesh_file, *model, files[k], path);
      const size_t triangles = model->mesh.triangle_count();
      if (triangles > previous) {
        reader_.fail(path, files[k] + ": has " + std::to_string(triangles) + " triangles, more than the " +
                               std::to_string(previous) + " of " +
                               (k == 0 ? "the mesh itself" : detail::child_path(lod_path, k - 1)) +
                               "; levels go from fine to coarse");
      }
      previous = triangles;
      levels.push_back(std::move(model->mesh));
    }
    listed.nearest_own_vertex = append_authored_levels(scene_.meshes[mesh], levels);
  }

  /// The material name of each part of an OBJ file (one entry for a file without parts), "" for
  /// faces before any `usemtl`.
  static std::vector<std::string> part_material_names(const Mesh& mesh,
                                                      const std::vector<ObjMaterial>& materials,
                                                      int single_material) {
    auto name = [&](int material) {
      return material < 0 ? std::string() : materials[static_cast<size_t>(material)].name;
    };
    if (mesh.parts.empty()) return {name(single_material)};
    std::vector<std::string> names;
    for (const MeshPart& part : mesh.parts) names.push_back(name(part.material));
    return names;
  }

  /// Fails unless `level` has the parts of `mesh` (its OBJ file's materials, in the same order): a
  /// level is drawn with the mesh's materials and textures, part by part.
  void check_level_parts(uint32_t mesh, const std::string& mesh_file, const ObjModel& level,
                         const std::string& file, const std::string& path) const {
    const FileLooks& looks = file_looks_.at(mesh);
    const std::vector<std::string> wanted =
        part_material_names(scene_.meshes[mesh], looks.materials, looks.single_material);
    const std::vector<std::string> given =
        part_material_names(level.mesh, level.materials, level.single_material);
    if (given == wanted) return;
    auto listed = [](const std::vector<std::string>& names) {
      std::string text;
      for (const std::string& name : names) {
        text += (text.empty() ? "" : ", ") + (name.empty() ? std::string("no material") : "\"" + name + "\"");
      }
      return text;
    };
    reader_.fail(path, file + ": is incompatible with " + mesh_file + ": its material parts are " +
                           listed(given) + ", the mesh's " + listed(wanted) +
                           " (a level has the mesh's parts, in the same order)");
  }

  /// What an OBJ file gives an object the scene file leaves open: its vertex colours (times the
  /// object colour), and its MTL materials and diffuse textures, per part when it has several.
  void apply_file_looks(SceneObject& object, bool scene_vertex_colors, const std::string& mesh_path) {
    const Mesh& mesh = scene_.meshes[object.mesh];
    if (!scene_vertex_colors && !mesh.colors.empty()) {
      object.vertex_colors.clear();
      for (const glm::vec4& c : mesh.colors) object.vertex_colors.push_back(object.color * c);
    }
    const FileLooks& looks = file_looks_.at(object.mesh);
    auto material_of = [&](int material) -> std::optional<lighting::Material> {
      if (object.material.has_value()) return object.material;
      if (material < 0) return std::nullopt;
      const lighting::MaterialFace& face = looks.materials[static_cast<size_t>(material)].face;
      return lighting::Material{face, face};
    };
    auto texture_of = [&](int material) {
      if (object.texture.texture >= 0 || material < 0) return object.texture;
      const ObjMaterial& m = looks.materials[static_cast<size_t>(material)];
      if (m.diffuse_map.empty()) return object.texture;
      TextureBinding binding;
      binding.sampler.filter = raster::TextureFilter::kBilinear;
      binding.texture = static_cast<int>(load_texture_file(m.diffuse_map, mesh_path, m.diffuse_map_origin));
      return binding;
    };
    if (mesh.parts.empty()) {
      object.texture = texture_of(looks.single_material);
      object.material = material_of(looks.single_material);
      return;
    }
    for (const MeshPart& part : mesh.parts) {
      object.parts.push_back({part, material_of(part.material), texture_of(part.material)});
    }
  }

  Transform parse_transform(const json& value, const std::string& path) {
    const ObjectReader transform(reader_, value, path, {"translate", "rotate_deg", "scale"});
    Transform result;
    if (const json* translate = transform.find("translate")) {
      result.translate = reader_.vec3(*translate, transform.path_of("translate"), kAnyCoordinate);
    }
    if (const json* rotate = transform.find("rotate_deg")) {
      result.rotate_deg = reader_.vec3(*rotate, transform.path_of("rotate_deg"), kAnyCoordinate);
    }
    if (const json* scale = transform.find("scale")) {
      // Positive only: a mirroring scale would turn front faces into back faces.
      result.scale = number_or_vector<3>(*scale, transform.path_of("scale"), kPositive);
    }
    return result;
  }

  std::vector<glm::vec4> parse_vertex_colors(const json& value, const std::string& path, uint32_t mesh_index,
                                             const glm::vec4& object_color) {
    const Mesh& mesh = scene_.meshes[mesh_index];
    // One colour per vertex of the mesh itself, in its order; an authored level's vertices take
    // the colours of their nearest own vertices.
    if (value.is_array()) {
      if (value.size() != mesh.own_vertex_count()) {
        reader_.fail(path, "expected " + std::to_string(mesh.own_vertex_count()) +
                               " colours (one per vertex of the mesh), got " + std::to_string(value.size()));
      }
      std::vector<glm::vec4> colors;
      colors.reserve(mesh.vertex_count());
      for (size_t i = 0; i < value.size(); ++i)
        colors.push_back(object_color * reader_.color(value[i], detail::child_path(path, i)));
      if (const auto levels = level_files_.find(mesh_index); levels != level_files_.end()) {
        extend_to_level_vertices(colors, levels->second.nearest_own_vertex);
      }
      return colors;
    }
    if (!value.is_object()) {
      reader_.fail(path, "expected an array of colours (one per vertex) or a gradient object, got " +
                             detail::describe(value));
    }
    const ObjectReader gradient(reader_, value, path, {"axis", "from", "to"});
    int axis = 1;
    if (const json* axis_value = gradient.find("axis")) {
      axis = reader_.choice<int>(*axis_value, gradient.path_of("axis"), {{"x", 0}, {"y", 1}, {"z", 2}});
    }
    const glm::vec4 from = reader_.color(gradient.require("from"), gradient.path_of("from"));
    const glm::vec4 to = reader_.color(gradient.require("to"), gradient.path_of("to"));
    const Bounds bounds = compute_bounds(mesh);
    const float extent = bounds.max[axis] - bounds.min[axis];
    std::vector<glm::vec4> colors;
    colors.reserve(mesh.vertex_count());
    // Over every vertex: the bounds are the mesh's own, so an authored level's vertex beyond them
    // takes the colour at the nearer end.
    for (const glm::vec3& p : mesh.positions) {
      const float t = extent > 0.0f ? std::clamp((p[axis] - bounds.min[axis]) / extent, 0.0f, 1.0f) : 0.0f;
      colors.push_back(object_color * glm::mix(from, to, t));
    }
    return colors;
  }

  TextureBinding parse_texture(const json& value, const std::string& path) {
    TextureBinding result;
    result.sampler.filter = raster::TextureFilter::kBilinear;
    // "v4l2:/dev/videoN": a live video texture with the default sampling and environment.
    if (value.is_string()) {
      result.texture =
          video_texture(video_device(value, path, /*scheme_required=*/true), kDefaultVideoSize, path);
      return result;
    }
    if (!value.is_object()) {
      reader_.fail(path, "expected a texture object or \"v4l2:/dev/videoN\", got " + detail::describe(value));
    }
    const ObjectReader texture(reader_, value, path,
                               {"image", "video", "size", "filter", "wrap", "env", "uv_scale"});
    if (texture.has("image") == texture.has("video")) {
      reader_.fail(path, texture.has("image")
                             ? "has both \"image\" and \"video\"; give one"
                             : "missing required key \"image\" (an image file; or \"video\", a V4L2 device)");
    }
    if (texture.has("size") && !texture.has("video")) {
      reader_.fail(texture.path_of("size"),
                   "is the capture size of a \"video\" texture; an image has its own");
    }
    if (const json* filter = texture.find("filter")) {
      result.sampler.filter = reader_.choice<raster::TextureFilter>(
          *filter, texture.path_of("filter"),
          {{"nearest", raster::TextureFilter::kNearest}, {"bilinear", raster::TextureFilter::kBilinear}});
    }
    if (const json* wrap = texture.find("wrap")) {
      result.sampler.wrap_s = result.sampler.wrap_t = reader_.choice<raster::TextureWrap>(
          *wrap, texture.path_of("wrap"),
          {{"repeat", raster::TextureWrap::kRepeat}, {"clamp", raster::TextureWrap::kClampToEdge}});
    }
    if (const json* env = texture.find("env")) {
      result.env = reader_.choice<raster::TexEnv>(*env, texture.path_of("env"),
                                                  {{"replace", raster::TexEnv::kReplace},
                                                   {"modulate", raster::TexEnv::kModulate},
                                                   {"decal", raster::TexEnv::kDecal}});
    }
    if (const json* uv_scale = texture.find("uv_scale")) {
      result.uv_scale = number_or_vector<2>(*uv_scale, texture.path_of("uv_scale"), kPositive);
    }
    if (const json* video = texture.find("video")) {
      glm::ivec2 size = kDefaultVideoSize;
      if (const json* wanted = texture.find("size")) {
        size = reader_.ivec2(*wanted, texture.path_of("size"), 2, kMaxVideoSide);
      }
      result.texture = video_texture(
          video_device(*video, texture.path_of("video"), /*scheme_required=*/false), size, path);
      return result;
    }
    // Last, so that mistakes in the cheap fields are reported without decoding the image first.
    result.texture = static_cast<int>(load_texture(texture.require("image"), texture.path_of("image")));
    return result;
  }

  /// The device of a "v4l2:/dev/videoN" string (or, in {"video": ...}, a plain "/dev/videoN").
  std::string video_device(const json& value, const std::string& path, bool scheme_required) const {
    constexpr std::string_view kScheme = "v4l2:";
    if (!value.is_string()) {
      reader_.fail(path, "expected a V4L2 device path such as /dev/video0, got " + detail::describe(value));
    }
    std::string device = value.get<std::string>();
    if (device.starts_with(kScheme)) {
      device.erase(0, kScheme.size());
    } else if (scheme_required) {
      reader_.fail(path, "a texture string must be \"v4l2:\" and a device (\"v4l2:/dev/video0\"), got \"" +
                             device + "\"");
    }
    if (device.empty() || device.front() != '/') {
      reader_.fail(path, "expected a V4L2 device path such as /dev/video0, got \"" + device + "\"");
    }
    return device;
  }

  /// The placeholder texture of `device` (created on first use; objects naming the same device share it).
  int video_texture(const std::string& device, glm::ivec2 size, const std::string& path) {
    for (const VideoTextureSource& source : scene_.video_textures) {
      if (source.device != device) continue;
      if (source.width != size.x || source.height != size.y) {
        reader_.fail(path, device + " is already used at " + std::to_string(source.width) + "x" +
                               std::to_string(source.height) + " by " + source.json_path);
      }
      return static_cast<int>(source.texture);
    }
    const size_t texel_count = static_cast<size_t>(size.x) * static_cast<size_t>(size.y);
    scene_.textures.emplace_back(size.x, size.y,
                                 std::vector<raster::Rgba8>(texel_count, kVideoPlaceholderTexel));
    const auto index = static_cast<uint32_t>(scene_.textures.size() - 1);
    scene_.video_textures.push_back({device, index, size.x, size.y, path});
    return static_cast<int>(index);
  }

  uint32_t load_texture(const json& value, const std::string& path) {
    return load_texture_file(resolve(value, path), path, "");
  }

  /// The texture of image `file` (decoded once per file); errors name `path` and, for an image an
  /// MTL file names, `origin` ("<mtl file>:<line>").
  uint32_t load_texture_file(const std::string& file, const std::string& path, const std::string& origin) {
    if (const auto it = texture_of_file_.find(file); it != texture_of_file_.end()) {
      return it->second;
    }
    if (!origin.empty()) {
      // An MTL file's texture: not in the estimate made before the objects were read.
      Result<platform::ImageInfo> info = platform::read_image_info(file);
      if (!info) reader_.fail(path, origin + ": map_Kd: " + info.error().message);
      estimated_bytes_ += texture_bytes(info->width, info->height);
      check_estimate();
    }
    Result<platform::RgbaImage> image = platform::load_image(file);
    if (!image) {
      reader_.fail(path,
                   origin.empty() ? image.error().message : origin + ": map_Kd: " + image.error().message);
    }
    // Images are stored top row first; GL's t = 0 is the bottom row, so flip while copying.
    const int width = image->width;
    const int height = image->height;
    std::vector<raster::Rgba8> texels(static_cast<size_t>(width) * height);
    for (int y = 0; y < height; ++y) {
      const uint8_t* row = image->rgba.data() + static_cast<size_t>(height - 1 - y) * width * 4;
      for (int x = 0; x < width; ++x) {
        const uint8_t* texel = row + static_cast<size_t>(x) * 4;
        texels[static_cast<size_t>(y) * width + x] = {texel[0], texel[1], texel[2], texel[3]};
      }
    }
    scene_.textures.emplace_back(width, height, std::move(texels));
    const auto index = static_cast<uint32_t>(scene_.textures.size() - 1);
    texture_of_file_.emplace(file, index);
    return index;
  }

  ObjectRenderState parse_render(const json& value, const std::string& path) {
    const ObjectReader render(reader_, value, path,
                              {"cull", "blend", "depth_test", "depth_func", "depth_write"});
    ObjectRenderState result;
    if (const json* cull = render.find("cull")) {
      result.cull = reader_.choice<raster::CullMode>(*cull, render.path_of("cull"),
                                                     {{"none", raster::CullMode::kNone},
                                                      {"back", raster::CullMode::kBack},
                                                      {"front", raster::CullMode::kFront}});
    }
    if (const json* blend = render.find("blend")) {
      result.blend = reader_.choice<raster::BlendMode>(*blend, render.path_of("blend"),
                                                       {{"off", raster::BlendMode::kOff},
                                                        {"alpha", raster::BlendMode::kAlpha},
                                                        {"additive", raster::BlendMode::kAdditive}});
    }
    result.depth_test = render.boolean_or("depth_test", result.depth_test);
    if (const json* func = render.find("depth_func")) {
      result.depth_func = reader_.choice<raster::DepthFunc>(*func, render.path_of("depth_func"),
                                                            {{"never", raster::DepthFunc::kNever},
                                                             {"less", raster::DepthFunc::kLess},
                                                             {"lequal", raster::DepthFunc::kLequal},
                                                             {"equal", raster::DepthFunc::kEqual},
                                                             {"greater", raster::DepthFunc::kGreater},
                                                             {"gequal", raster::DepthFunc::kGequal},
                                                             {"notequal", raster::DepthFunc::kNotequal},
                                                             {"always", raster::DepthFunc::kAlways}});
    }
    result.depth_write = render.boolean_or("depth_write", result.depth_write);
    return result;
  }

  JsonReader reader_;
  std::filesystem::path base_directory_;
  std::uintmax_t estimated_bytes_ = 0;
  Scene scene_;
  std::map<std::string, uint32_t> mesh_of_file_;
  std::map<std::string, uint32_t> texture_of_file_;
  /// The MTL materials of each mesh loaded from an OBJ file, by mesh index.
  struct FileLooks {
    std::vector<ObjMaterial> materials;
    int single_material = -1;
  };
  std::map<uint32_t, FileLooks> file_looks_;
  /// What the first object drawing each OBJ mesh listed as its "lod", by mesh index.
  struct AuthoredLevelFiles {
    /// The level files, resolved; empty: the mesh has no authored levels.
    std::vector<std::string> files;
    /// The object's "lod" (or the object, when it has none), for messages.
    std::string listed_at;
    std::string mesh_file;
    /// Per level-only vertex of the mesh, its nearest own vertex (append_authored_levels()).
    std::vector<uint32_t> nearest_own_vertex;
  };
  std::map<uint32_t, AuthoredLevelFiles> level_files_;
  std::map<std::string, std::string> object_of_name_;
};

}  // namespace

void set_scene_memory_limit(std::uintmax_t bytes) {
  g_scene_memory_limit.store(bytes, std::memory_order_relaxed);
}

std::uintmax_t scene_memory_limit() {
  return g_scene_memory_limit.load(std::memory_order_relaxed);
}

namespace detail {

Scene parse_scene_root(const json& root, const std::string& path) {
  return SceneParser(path).parse(root);
}

Result<std::string> read_scene_text(const std::string& path) {
  return platform::read_file(path, "scene file", platform::kMaxSceneFileBytes);
}

}  // namespace detail

Result<Scene> parse_scene(const std::string& text, const std::string& path) {
  return detail::catch_load_errors(path, "load scene", [&] {
    return detail::parse_scene_root(detail::parse_json_text(text, path), path);
  });
}

Result<Scene> load_scene(const std::string& path) {
  Result<std::string> text = detail::read_scene_text(path);
  if (!text.ok()) return text.error();
  return parse_scene(text.value(), path);
}

}  // namespace gazelight::scene
