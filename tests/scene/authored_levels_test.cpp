// Levels of detail an object lists ("lod": coarser OBJ files, scene/authored_levels.hpp): loaded
// with exactly the files' triangles, drawn at level k as the level's file is drawn on its own,
// level 0 unchanged by the appended vertices, per-vertex colours carried onto the level's vertices,
// and one clear message for each kind of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "gazelight/lighting/transform.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/scene/object_draw.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"
#include "scene_test_support.hpp"

namespace gazelight::scene {
namespace {

using test::TempDir;
using ::testing::HasSubstr;

constexpr int kWidth = 80;
constexpr int kHeight = 60;

/// How a test square looks in its OBJ file.
struct Square {
  /// Cells per side: 2·cells² triangles.
  int cells = 8;
  /// Height of the waves (0: flat).
  float amplitude = 0.2f;
  /// Moves every vertex along z.
  float lift = 0.0f;
  /// `v x y z r g b` lines.
  bool colors = false;
  /// Left half of the cells in material "red", right half in "blue" (mtllib parts.mtl); with
  /// `one_material`, every face in that one.
  bool two_materials = false;
  const char* one_material = nullptr;
};

/// A wavy square over [−1, 1]² in the xy plane, facing +z, as OBJ text with normals. Its grid
/// points are those of every finer square whose cell count it divides (the same numbers, printed
/// the same), so a coarser square's vertices are a subset of a finer one's.
std::string square_obj(const Square& square) {
  const int n = square.cells;
  std::string text;
  if (square.two_materials || square.one_material != nullptr) text += "mtllib parts.mtl\n";
  char line[200];
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = -1.0 + 2.0 * i / n;
      const double y = -1.0 + 2.0 * j / n;
      const double z = square.amplitude * std::sin(3.0 * x) * std::cos(3.0 * y) + square.lift;
      if (square.colors) {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g %.6g %.6g 0.5\n", x, y, z, (x + 1.0) / 2.0,
                      (y + 1.0) / 2.0);
      } else {
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", x, y, z);
      }
      text += line;
      const double dx = 3.0 * square.amplitude * std::cos(3.0 * x) * std::cos(3.0 * y);
      const double dy = -3.0 * square.amplitude * std::sin(3.0 * x) * std::sin(3.0 * y);
      const double length = std::sqrt(dx * dx + dy * dy + 1.0);
      std::snprintf(line, sizeof line, "vn %.9g %.9g %.9g\n", -dx / length, -dy / length, 1.0 / length);
      text += line;
    }
  }
  auto vertex = [n](int i, int j) { return std::to_string(j * (n + 1) + i + 1); };
  auto cell = [&](int i, int j) {
    const std::string a = vertex(i, j) + "//" + vertex(i, j);
    const std::string b = vertex(i + 1, j) + "//" + vertex(i + 1, j);
    const std::string c = vertex(i + 1, j + 1) + "//" + vertex(i + 1, j + 1);
    const std::string d = vertex(i, j + 1) + "//" + vertex(i, j + 1);
    return "f " + a + " " + b + " " + c + "\nf " + a + " " + c + " " + d + "\n";
  };
  if (square.one_material != nullptr) text += std::string("usemtl ") + square.one_material + "\n";
  for (int half = 0; half < (square.two_materials ? 2 : 1); ++half) {
    if (square.two_materials) text += half == 0 ? "usemtl red\n" : "usemtl blue\n";
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        if (!square.two_materials || (i < n / 2) == (half == 0)) text += cell(i, j);
      }
    }
  }
  return text;
}

const char* kPartsMtl = "newmtl red\nKd 0.9 0.2 0.1\nKs 0.5 0.5 0.5\nNs 20\nnewmtl blue\nKd 0.1 0.3 0.9\n";

/// A scene text: camera at (0, 0, 3) looking at the origin, one directional light, the objects.
std::string scene_text(const std::string& objects) {
  return R"({"camera": {"position": [0, 0.3, 3], "target": [0, 0, 0], "fov_y_deg": 50},
             "background": [0.1, 0.1, 0.2],
             "lights": [{"position": [0.3, 0.5, 1, 0], "diffuse": [1, 1, 1, 1], "specular": [1, 1, 1, 1]}],
             "objects": [)" +
         objects + "]}";
}

/// Writes the usual files: full.obj (16 cells), lod1.obj (8), lod2.obj (4) and parts.mtl.
void write_squares(const TempDir& dir, Square square) {
  dir.write("parts.mtl", kPartsMtl);
  const std::pair<const char*, int> files[] = {{"full.obj", 16}, {"lod1.obj", 8}, {"lod2.obj", 4}};
  for (const auto& [name, cells] : files) {
    square.cells = cells;
    dir.write(name, square_obj(square));
  }
}

Scene load(const TempDir& dir, const std::string& text) {
  Result<Scene> scene = load_scene(dir.write("scene.json", text));
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene.ok() ? std::move(scene).value() : Scene{};
}

struct Frame {
  raster::ColorBuffer color{kWidth, kHeight, raster::PixelFormat::kRgba8888};
  raster::DepthBuffer depth{kWidth, kHeight};

  raster::RenderTarget target() { return {color.view(), depth.view()}; }
};

/// Object `object` of `scene` drawn alone at `level` through a fresh ObjectDrawer; `vertices` and
/// `index_count`, when given, receive what the drawer handed the rasterizer.
Frame draw_at_level(const Scene& scene, uint32_t object, int level,
                    std::vector<raster::ClipVertex>* vertices = nullptr, size_t* index_count = nullptr) {
  Frame frame;
  frame.color.clear({0, 0, 0, 255});
  frame.depth.clear(1.0);
  const hmd::Camera camera = scene.camera.camera(static_cast<float>(kWidth) / kHeight);
  const glm::mat4 view = camera.view_matrix();
  std::vector<lighting::Light> eye_lights;
  for (const lighting::Light& light : scene.lighting.lights)
    eye_lights.push_back(lighting::light_to_eye(light, view));
  ObjectDrawer drawer(scene);
  ObjectDrawOptions options;
  options.level = level;
  const raster::PixelRect viewport{0, 0, kWidth, kHeight};
  const ObjectDraw draw = drawer.prepare(object, scene.objects[object].transform.matrix(), view,
                                         camera.projection_matrix(), viewport, eye_lights, options);
  const raster::RenderTarget target = frame.target();
  size_t indices = 0;
  for (const DrawCall& call : draw.calls) {
    raster::draw_triangles(call.state, draw.vertices, call.indices, target);
    indices += call.indices.size();
  }
  if (vertices != nullptr) vertices->assign(draw.vertices.begin(), draw.vertices.end());
  if (index_count != nullptr) *index_count = indices;
  return frame;
}

/// Pixels of `frame` that are not the clear colour of draw_at_level().
int covered_pixels(const Frame& frame) {
  int covered = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x)
      covered += frame.color.pixel(x, y) == raster::Rgba8{0, 0, 0, 255} ? 0 : 1;
  }
  return covered;
}

bool same_vertex(const raster::ClipVertex& a, const raster::ClipVertex& b) {
  return a.clip == b.clip && a.color == b.color && a.secondary == b.secondary && a.uv == b.uv;
}

const std::string kLitWithLevels =
    R"({"mesh": "full.obj", "lod": ["lod1.obj", "lod2.obj"],
        "material": {"diffuse": [0.8, 0.6, 0.3, 1], "specular": [0.6, 0.6, 0.6, 1], "shininess": 30},
        "transform": {"rotate_deg": [-20, 15, 0]}})";

TEST(AuthoredLevels, LoadWithExactlyTheFilesTriangles) {
  const TempDir dir;
  write_squares(dir, {});
  const Scene scene = load(dir, scene_text(kLitWithLevels));
  ASSERT_EQ(scene.meshes.size(), 1u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_TRUE(is_consistent(mesh));
  EXPECT_EQ(mesh.triangle_count(), 2u * 16 * 16);
  EXPECT_EQ(mesh.own_vertex_count(), 17u * 17);
  EXPECT_EQ(mesh.level_only_vertex_count, 9u * 9 + 5u * 5);
  ASSERT_EQ(mesh.levels.size(), 2u);
  EXPECT_EQ(mesh.levels[0].triangle_count(), 2u * 8 * 8);
  EXPECT_EQ(mesh.levels[1].triangle_count(), 2u * 4 * 4);
  // Each level lights the block of its own vertices, right after the previous one.
  ASSERT_EQ(mesh.levels[0].parts.size(), 1u);
  EXPECT_EQ(mesh.levels[0].parts[0].first_vertex, 17u * 17);
  EXPECT_EQ(mesh.levels[0].parts[0].vertex_count, 9u * 9);
  EXPECT_EQ(mesh.levels[1].parts[0].first_vertex, 17u * 17 + 9 * 9);
  EXPECT_EQ(mesh.levels[1].parts[0].vertex_count, 5u * 5);
  // A coarser square's grid points are the finer one's: no vertex strays from the full mesh.
  EXPECT_EQ(mesh.levels[0].relative_error, 0.0f);
  EXPECT_EQ(mesh.levels[1].relative_error, 0.0f);
  // Listed levels are chosen per frame without a top-level "lod" (its settings' defaults).
  EXPECT_TRUE(scene.lod.enabled);
  EXPECT_EQ(scene.lod.radius_px, LodSettings{}.radius_px);
}

TEST(AuthoredLevels, TheTopLevelLodGeneratesNoLevelsForAMeshWithItsOwn) {
  const TempDir dir;
  write_squares(dir, {});
  const Scene scene = load(dir, R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
      "lod": {"min_triangles": 16, "bias": 1},
      "objects": [{"mesh": "full.obj", "lod": ["lod1.obj"]},
                  {"primitive": {"type": "sphere", "segments": 32, "rings": 16}}]})");
  ASSERT_EQ(scene.meshes.size(), 2u);
  ASSERT_EQ(scene.meshes[0].levels.size(), 1u);
  EXPECT_EQ(scene.meshes[0].levels[0].triangle_count(), 2u * 8 * 8);
  EXPECT_FALSE(scene.meshes[1].levels.empty()) << "a mesh without listed levels still gets generated ones";
  EXPECT_EQ(scene.meshes[1].level_only_vertex_count, 0u);
  EXPECT_EQ(scene.lod.bias, 1);
}

TEST(AuthoredLevels, RelativeErrorIsTheFarthestVertexOverTheDiagonal) {
  const TempDir dir;
  dir.write("full.obj", square_obj({.cells = 8, .amplitude = 0.0f}));
  dir.write("lifted.obj", square_obj({.cells = 4, .amplitude = 0.0f, .lift = 0.1f}));
  const Scene scene = load(dir, scene_text(R"({"mesh": "full.obj", "lod": ["lifted.obj"]})"));
  ASSERT_EQ(scene.meshes[0].levels.size(), 1u);
  EXPECT_NEAR(scene.meshes[0].levels[0].relative_error, 0.1f / std::sqrt(8.0f), 1e-6f);
}

TEST(AuthoredLevels, DrawingALevelDrawsItsFileExactly) {
  for (const bool two_materials : {false, true}) {
    SCOPED_TRACE(two_materials ? "two material parts" : "one material");
    const TempDir dir;
    write_squares(dir, {.two_materials = two_materials});
    const Scene scene = load(dir, scene_text(kLitWithLevels));
    const Mesh& mesh = scene.meshes[0];
    ASSERT_EQ(mesh.levels.size(), 2u);
    for (int k = 1; k <= 2; ++k) {
      SCOPED_TRACE("level " + std::to_string(k));
      std::string alone = kLitWithLevels;
      alone.replace(alone.find(R"("full.obj", "lod": ["lod1.obj", "lod2.obj"])"),
                    std::string(R"("full.obj", "lod": ["lod1.obj", "lod2.obj"])").size(),
                    k == 1 ? R"("lod1.obj")" : R"("lod2.obj")");
      const Scene reference = load(dir, scene_text(alone));
      ASSERT_TRUE(reference.meshes[0].levels.empty());
      std::vector<raster::ClipVertex> drawn;
      std::vector<raster::ClipVertex> expected;
      size_t drawn_indices = 0;
      size_t expected_indices = 0;
      const Frame level = draw_at_level(scene, 0, k, &drawn, &drawn_indices);
      const Frame file = draw_at_level(reference, 0, 0, &expected, &expected_indices);
      EXPECT_GT(covered_pixels(level), kWidth * kHeight / 4) << "the square fills much of the frame";
      EXPECT_TRUE(std::equal(level.color.bytes().begin(), level.color.bytes().end(),
                             file.color.bytes().begin(), file.color.bytes().end()))
          << "level " << k << " differs from its file drawn as a mesh";
      EXPECT_EQ(drawn_indices, expected_indices);
      EXPECT_EQ(drawn_indices, mesh.levels[static_cast<size_t>(k - 1)].indices.size());
      // Only the level's own vertices were transformed and lit: the same as its file's, in order;
      // every other vertex is as the drawer's fresh buffer has it.
      const MeshLevel& chosen = mesh.levels[static_cast<size_t>(k - 1)];
      const uint32_t first = chosen.parts.front().first_vertex;
      const uint32_t end = chosen.parts.back().first_vertex + chosen.parts.back().vertex_count;
      ASSERT_EQ(end - first, expected.size());
      for (size_t i = 0; i < drawn.size(); ++i) {
        if (i >= first && i < end) {
          ASSERT_NE(drawn[i].color, raster::ClipVertex{}.color) << "vertex " << i << " was not lit";
          ASSERT_TRUE(same_vertex(drawn[i], expected[i - first])) << "vertex " << i;
        } else {
          ASSERT_TRUE(same_vertex(drawn[i], raster::ClipVertex{})) << "vertex " << i << " was touched";
        }
      }
    }
  }
}

TEST(AuthoredLevels, LevelZeroIsTheSceneWithoutLevels) {
  for (const bool two_materials : {false, true}) {
    SCOPED_TRACE(two_materials ? "two material parts" : "one material");
    const TempDir dir;
    write_squares(dir, {.colors = true, .two_materials = two_materials});
    const std::string unlit_gradient =
        R"({"mesh": "full.obj", "lod": ["lod1.obj", "lod2.obj"], "transform": {"translate": [0.5, 0, -1]},
            "vertex_colors": {"axis": "x", "from": [1, 0, 0], "to": [0, 1, 1]}})";
    const std::string with = scene_text(kLitWithLevels + "," + unlit_gradient);
    std::string without = with;
    for (size_t at; (at = without.find(R"(, "lod": ["lod1.obj", "lod2.obj"])")) != std::string::npos;) {
      without.erase(at, std::string(R"(, "lod": ["lod1.obj", "lod2.obj"])").size());
    }
    const Scene levels = load(dir, with);
    const Scene plain = load(dir, without);
    ASSERT_EQ(levels.meshes[0].levels.size(), 2u);
    ASSERT_TRUE(plain.meshes[0].levels.empty());
    // Through the scene renderer (level 0, every object, the draw order from the bounds).
    Frame a;
    Frame b;
    SceneRenderer with_levels(levels);
    SceneRenderer without_levels(plain);
    const hmd::Camera camera = levels.camera.camera(static_cast<float>(kWidth) / kHeight);
    with_levels.render(camera, a.target());
    without_levels.render(camera, b.target());
    int covered = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) covered += a.color.pixel(x, y) == a.color.pixel(0, 0) ? 0 : 1;
    }
    EXPECT_GT(covered, kWidth * kHeight / 4) << "the squares fill much of the frame";
    EXPECT_TRUE(std::equal(a.color.bytes().begin(), a.color.bytes().end(), b.color.bytes().begin(),
                           b.color.bytes().end()));
    // Level 0 touches none of the appended vertices.
    std::vector<raster::ClipVertex> drawn;
    draw_at_level(levels, 1, 0, &drawn);
    const size_t own = levels.meshes[0].own_vertex_count();
    EXPECT_EQ(own, plain.meshes[0].vertex_count());
    for (size_t i = own; i < drawn.size(); ++i) ASSERT_TRUE(same_vertex(drawn[i], raster::ClipVertex{})) << i;
    // The objects' own vertex colours are the plain scene's.
    const std::vector<glm::vec4>& colors = levels.objects[1].vertex_colors;
    ASSERT_EQ(colors.size(), levels.meshes[0].vertex_count());
    EXPECT_TRUE(std::equal(plain.objects[1].vertex_colors.begin(), plain.objects[1].vertex_colors.end(),
                           colors.begin()));
  }
}

TEST(AuthoredLevels, VertexColoursReachTheLevelsVertices) {
  const TempDir dir;
  dir.write("full.obj", square_obj({.cells = 6, .colors = true}));
  // 5 cells: grid points between the full mesh's, so each has a nearest vertex to find.
  dir.write("odd.obj", square_obj({.cells = 5, .lift = 0.01f}));
  dir.write("colored.obj", square_obj({.cells = 3, .colors = true}));
  std::string array = "[";
  for (int i = 0; i < 7 * 7; ++i)
    array += std::string(i == 0 ? "" : ", ") + "[" + std::to_string(i / 49.0) + ", 0, 0]";
  array += "]";
  const Scene scene = load(dir, scene_text(R"({"mesh": "full.obj", "lod": ["odd.obj", "colored.obj"]},
      {"mesh": "full.obj", "lod": ["odd.obj", "colored.obj"], "vertex_colors": )" +
                                           array + R"(},
      {"mesh": "full.obj", "lod": ["odd.obj", "colored.obj"], "color": [0.5, 0.5, 0.5],
       "vertex_colors": {"axis": "y", "from": [0, 0, 0], "to": [1, 1, 1]}})"));
  ASSERT_EQ(scene.objects.size(), 3u);
  const Mesh& mesh = scene.meshes[0];
  ASSERT_TRUE(is_consistent(mesh));
  const size_t own = mesh.own_vertex_count();
  ASSERT_EQ(own, 49u);
  ASSERT_EQ(mesh.vertex_count(), 49u + 36 + 16);
  // The nearest own vertex by brute force, the lowest index among equally near ones.
  auto nearest = [&](size_t v) {
    auto squared = [&](size_t i) {
      const glm::vec3 offset = mesh.positions[i] - mesh.positions[v];
      return glm::dot(offset, offset);
    };
    size_t best = 0;
    for (size_t i = 1; i < own; ++i) {
      if (squared(i) < squared(best)) best = i;
    }
    return best;
  };
  for (const SceneObject& object : scene.objects) ASSERT_EQ(object.vertex_colors.size(), mesh.vertex_count());
  const SceneObject& file_colored = scene.objects[0];
  const SceneObject& listed = scene.objects[1];
  const SceneObject& gradient = scene.objects[2];
  for (size_t v = own; v < own + 36; ++v) {
    // odd.obj has no colours: the file's and the listed colours of the nearest own vertex.
    EXPECT_EQ(mesh.colors[v], mesh.colors[nearest(v)]) << v;
    EXPECT_EQ(file_colored.vertex_colors[v], file_colored.vertex_colors[nearest(v)]) << v;
    EXPECT_EQ(listed.vertex_colors[v], listed.vertex_colors[nearest(v)]) << v;
  }
  for (size_t v = own + 36; v < mesh.vertex_count(); ++v) {
    // colored.obj has its own: x → red, y → green.
    EXPECT_NEAR(file_colored.vertex_colors[v].r, (mesh.positions[v].x + 1.0f) / 2.0f, 1e-5f) << v;
    EXPECT_NEAR(file_colored.vertex_colors[v].g, (mesh.positions[v].y + 1.0f) / 2.0f, 1e-5f) << v;
  }
  // The gradient covers every vertex, within the mesh's own bounds, times the object colour.
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(gradient.vertex_colors[v].g, 0.5f * (mesh.positions[v].y + 1.0f) / 2.0f, 1e-5f) << v;
  }
}

TEST(AuthoredLevels, ObjectsSharingAMeshListTheSameLevels) {
  const TempDir dir;
  write_squares(dir, {});
  const Scene scene = load(dir, scene_text(R"({"mesh": "full.obj", "lod": ["lod1.obj", "lod2.obj"]},
                                             {"mesh": "./full.obj", "lod": ["lod1.obj", "./lod2.obj"]})"));
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.objects[1].mesh, 0u);
  EXPECT_EQ(scene.meshes[0].levels.size(), 2u);
}

/// Loads `objects` in a scene file in `dir` and expects an error naming the scene file first.
std::string load_error(const TempDir& dir, const std::string& objects) {
  const std::string path = dir.write("scene.json", scene_text(objects));
  Result<Scene> scene = load_scene(path);
  EXPECT_FALSE(scene.ok()) << "expected an error for:\n" << objects;
  if (scene.ok()) return {};
  EXPECT_EQ(scene.error().message.rfind(path + ": ", 0), 0u) << scene.error().message;
  return scene.error().message;
}

TEST(AuthoredLevels, BadListsNameTheirPath) {
  const TempDir dir;
  write_squares(dir, {});
  EXPECT_THAT(
      load_error(dir, R"({"mesh": "full.obj", "lod": "lod1.obj"})"),
      HasSubstr(": /objects/0/lod: expected an array of 1 to 3 OBJ files (coarser levels, finest first), "
                "got \"lod1.obj\" (a string)"));
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": []})"),
              HasSubstr(": /objects/0/lod: expected an array of 1 to 3 OBJ files"));
  EXPECT_THAT(
      load_error(dir, R"({"mesh": "full.obj", "lod": ["lod1.obj", "lod2.obj", "lod2.obj", "lod2.obj"]})"),
      HasSubstr(": /objects/0/lod: expected an array of 1 to 3 OBJ files"));
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": ["lod1.obj", 2]})"),
              HasSubstr(": /objects/0/lod/1: expected a string, got 2"));
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": [""]})"),
              HasSubstr(": /objects/0/lod/0: expected a file name, got an empty string"));
  EXPECT_THAT(load_error(dir, R"({"primitive": {"type": "box"}, "lod": ["lod1.obj"]})"),
              HasSubstr(": /objects/0/lod: lists coarser forms of a \"mesh\" (OBJ file)"));
}

TEST(AuthoredLevels, BadLevelFilesNameTheirPathAndFile) {
  const TempDir dir;
  write_squares(dir, {});
  dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n");
  dir.write("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": ["lod1.obj", "missing.obj"]})"),
              HasSubstr(": /objects/0/lod/1: " + dir.file("missing.obj") + ": cannot open OBJ file"));
  EXPECT_THAT(
      load_error(dir, R"({"mesh": "full.obj", "lod": ["bad.obj"]})"),
      HasSubstr(": /objects/0/lod/0: " + dir.file("bad.obj") + ":3: \"zero\" is not a finite number"));
  EXPECT_THAT(
      load_error(
          dir, R"({"name": "x", "primitive": {"type": "box"}}, {"mesh": "full.obj", "lod": ["empty.obj"]})"),
      HasSubstr(": /objects/1/lod/0: " + dir.file("empty.obj") + ": contains no faces"));
  EXPECT_THAT(
      load_error(dir, R"({"mesh": "lod1.obj", "lod": ["full.obj"]})"),
      HasSubstr(": /objects/0/lod/0: " + dir.file("full.obj") +
                ": has 512 triangles, more than the 128 of the mesh itself; levels go from fine to coarse"));
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": ["lod2.obj", "lod1.obj"]})"),
              HasSubstr(": /objects/0/lod/1: " + dir.file("lod1.obj") +
                        ": has 128 triangles, more than the 32 of /objects/0/lod/0"));
}

TEST(AuthoredLevels, LevelsWithOtherMaterialPartsAreIncompatible) {
  const TempDir dir;
  write_squares(dir, {.two_materials = true});
  dir.write("red.obj", square_obj({.cells = 4, .one_material = "red"}));
  dir.write("swapped.obj", [] {
    // The same halves, the materials' order reversed.
    std::string text = square_obj({.cells = 4, .two_materials = true});
    const std::string red = "usemtl red";
    const std::string blue = "usemtl blue";
    const size_t second = text.find(blue);
    text.replace(second, blue.size(), red);
    text.replace(text.find(red), red.size(), blue);
    return text;
  }());
  dir.write("plain.obj", square_obj({.cells = 4}));
  EXPECT_THAT(
      load_error(dir, R"({"mesh": "full.obj", "lod": ["lod1.obj", "red.obj"]})"),
      HasSubstr(": /objects/0/lod/1: " + dir.file("red.obj") + ": is incompatible with " +
                dir.file("full.obj") + ": its material parts are \"red\", the mesh's \"red\", \"blue\""));
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": ["swapped.obj"]})"),
              HasSubstr(": /objects/0/lod/0: " + dir.file("swapped.obj") + ": is incompatible with " +
                        dir.file("full.obj") +
                        ": its material parts are \"blue\", \"red\", the mesh's \"red\", \"blue\""));
  EXPECT_THAT(load_error(dir, R"({"mesh": "red.obj", "lod": ["plain.obj"]})"),
              HasSubstr(": /objects/0/lod/0: " + dir.file("plain.obj") + ": is incompatible with " +
                        dir.file("red.obj") + ": its material parts are no material, the mesh's \"red\""));
}

TEST(AuthoredLevels, ObjectsSharingAMeshMustAgree) {
  const TempDir dir;
  write_squares(dir, {});
  const std::string full = dir.file("full.obj");
  const std::string rule = "; objects sharing a mesh file list the same \"lod\"";
  EXPECT_THAT(
      load_error(dir,
                 R"({"mesh": "full.obj", "lod": ["lod1.obj"]}, {"mesh": "full.obj", "lod": ["lod2.obj"]})"),
      HasSubstr(": /objects/1/lod: differs from the levels of detail /objects/0/lod lists for " + full +
                rule));
  EXPECT_THAT(load_error(dir, R"({"mesh": "full.obj", "lod": ["lod1.obj"]}, {"mesh": "full.obj"})"),
              HasSubstr(": /objects/1: has no \"lod\", but /objects/0/lod lists levels of detail for " +
                        full + rule));
  EXPECT_THAT(
      load_error(dir, R"({"mesh": "full.obj"}, {"mesh": "full.obj", "lod": ["lod1.obj"]})"),
      HasSubstr(": /objects/1/lod: " + full + " is drawn without levels of detail by /objects/0" + rule));
}

}  // namespace
}  // namespace gazelight::scene
