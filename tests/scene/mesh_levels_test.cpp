// Levels of detail built at scene load (scene/mesh_levels.hpp): each level has fewer triangles
// within the error bound, uses a prefix of every part's vertices, and the mesh's own triangles
// keep their shape through the vertex reordering; the "lod" settings of a scene file.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "gazelight/scene/mesh_levels.hpp"
#include "gazelight/scene/primitives.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace gazelight::scene {
namespace {

using Triangle = std::array<float, 9>;

// The mesh's triangles as position triplets, sorted: unchanged by any renumbering of vertices.
std::vector<Triangle> triangle_positions(const Mesh& mesh) {
  std::vector<Triangle> triangles;
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    Triangle t{};
    for (int c = 0; c < 3; ++c) {
      const glm::vec3& p = mesh.positions[mesh.indices[i + static_cast<size_t>(c)]];
      t[3 * c] = p.x, t[3 * c + 1] = p.y, t[3 * c + 2] = p.z;
    }
    triangles.push_back(t);
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

TEST(MeshLevels, EachLevelHalvesTheTrianglesOverAShorterVertexPrefix) {
  Mesh mesh = make_sphere({1.0f, 64, 32});
  const size_t triangles = mesh.triangle_count();
  const std::vector<Triangle> before = triangle_positions(mesh);
  const std::vector<glm::vec3> positions = mesh.positions;
  const std::vector<uint32_t> order = build_mesh_levels(mesh);
  ASSERT_EQ(mesh.levels.size(), 3u);
  ASSERT_TRUE(is_consistent(mesh));
  ASSERT_EQ(order.size(), mesh.vertex_count());
  // The full-detail triangles are the same triangles, renumbered.
  EXPECT_EQ(triangle_positions(mesh), before);
  for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(mesh.positions[i], positions[order[i]]);
  size_t previous_triangles = triangles;
  uint32_t previous_vertices = static_cast<uint32_t>(mesh.vertex_count());
  float previous_error = 0.0f;
  for (const MeshLevel& level : mesh.levels) {
    ASSERT_EQ(level.parts.size(), 1u);
    EXPECT_LE(level.triangle_count() * 5, previous_triangles * 4) << "a level saves at least a fifth";
    EXPECT_GE(level.triangle_count() * 3, previous_triangles) << "about half, not a collapse";
    EXPECT_LT(level.parts[0].vertex_count, previous_vertices);
    EXPECT_LE(level.relative_error, 0.05f);
    EXPECT_GE(level.relative_error, previous_error);
    previous_triangles = level.triangle_count();
    previous_vertices = level.parts[0].vertex_count;
    previous_error = level.relative_error;
  }
  // Every vertex of a coarse level lies on the sphere: edge collapses keep original vertices.
  for (const uint32_t index : mesh.levels.back().indices) {
    EXPECT_NEAR(glm::length(mesh.positions[index]), 1.0f, 1e-5f);
  }
}

TEST(MeshLevels, SameMeshSameLevels) {
  Mesh a = make_sphere({1.0f, 48, 24});
  Mesh b = make_sphere({1.0f, 48, 24});
  EXPECT_EQ(build_mesh_levels(a), build_mesh_levels(b));
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (size_t k = 0; k < a.levels.size(); ++k) EXPECT_EQ(a.levels[k].indices, b.levels[k].indices);
}

TEST(MeshLevels, SmallMeshesGetNone) {
  Mesh box = make_box({glm::vec3(1.0f)});
  const std::vector<uint32_t> unchanged = box.indices;
  EXPECT_TRUE(build_mesh_levels(box).empty());
  EXPECT_TRUE(box.levels.empty());
  EXPECT_EQ(box.indices, unchanged);
}

TEST(MeshLevels, PartsAreSimplifiedEachWithinItsOwnVertices) {
  // Two spheres as two parts of one mesh, as an OBJ file with two materials gives them.
  Mesh mesh = make_sphere({1.0f, 40, 20});
  const Mesh second = make_sphere({0.5f, 40, 20});
  const auto first_vertices = static_cast<uint32_t>(mesh.vertex_count());
  const auto first_indices = static_cast<uint32_t>(mesh.indices.size());
  for (size_t i = 0; i < second.vertex_count(); ++i) {
    mesh.positions.push_back(second.positions[i] + glm::vec3(3.0f, 0.0f, 0.0f));
    mesh.normals.push_back(second.normals[i]);
    mesh.uvs.push_back(second.uvs[i]);
  }
  for (const uint32_t index : second.indices) mesh.indices.push_back(index + first_vertices);
  mesh.parts = {MeshPart{0, first_vertices, 0, first_indices, 0},
                MeshPart{first_vertices, static_cast<uint32_t>(second.vertex_count()), first_indices,
                         static_cast<uint32_t>(second.indices.size()), 1}};
  ASSERT_TRUE(is_consistent(mesh));
  build_mesh_levels(mesh);
  ASSERT_FALSE(mesh.levels.empty());
  ASSERT_TRUE(is_consistent(mesh));  // each level's triangles stay inside their part's prefix
  for (const MeshLevel& level : mesh.levels) {
    ASSERT_EQ(level.parts.size(), 2u);
    EXPECT_EQ(level.parts[1].first_vertex, first_vertices);
    EXPECT_EQ(level.parts[1].material, 1);
    EXPECT_GT(level.parts[0].index_count, 0u);
    EXPECT_GT(level.parts[1].index_count, 0u);
  }
}

TEST(MeshLevels, ObjectColoursFollowTheVertexOrder) {
  std::vector<int> values{10, 11, 12, 13};
  reorder_vertex_values(values, {2, 0, 3, 1});
  EXPECT_EQ(values, (std::vector<int>{12, 10, 13, 11}));
  std::vector<int> none{1, 2};
  reorder_vertex_values(none, {});
  EXPECT_EQ(none, (std::vector<int>{1, 2}));
}

const char* kSceneWithLod = R"({
  "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
  "lod": %s,
  "objects": [{"primitive": {"type": "sphere", "segments": 64, "rings": 32},
               "vertex_colors": {"axis": "y", "from": [0, 0, 0, 1], "to": [1, 1, 1, 1]}},
              {"primitive": {"type": "box"}}]
})";

Result<Scene> scene_with_lod(const std::string& lod) {
  std::string text(kSceneWithLod);
  text.replace(text.find("%s"), 2, lod);
  return parse_scene(text, "lod.json");
}

TEST(SceneLod, TheFileSettingsBuildTheLevelsAndKeepVertexColoursWithTheirVertices) {
  Result<Scene> scene = scene_with_lod(R"({"eccentricity_deg": [5, 15, 30], "radius_px": [60, 30, 10],
                                           "bias": 1, "hysteresis": 0.2, "max_levels": 2})");
  ASSERT_TRUE(scene) << scene.error().message;
  EXPECT_TRUE(scene->lod.enabled);
  EXPECT_EQ(scene->lod.eccentricity_deg[1], 15.0f);
  EXPECT_EQ(scene->lod.radius_px[2], 10.0f);
  EXPECT_EQ(scene->lod.bias, 1);
  EXPECT_FLOAT_EQ(scene->lod.hysteresis, 0.2f);
  const Mesh& sphere = scene->meshes[scene->objects[0].mesh];
  EXPECT_EQ(sphere.levels.size(), 2u);
  EXPECT_TRUE(scene->meshes[scene->objects[1].mesh].levels.empty());
  // The gradient runs along y from black to white: after the reordering each vertex keeps its own.
  const SceneObject& object = scene->objects[0];
  ASSERT_EQ(object.vertex_colors.size(), sphere.vertex_count());
  for (size_t i = 0; i < sphere.vertex_count(); ++i) {
    EXPECT_NEAR(object.vertex_colors[i].r, sphere.positions[i].y + 0.5f, 1e-4f) << "vertex " << i;
  }
  Result<Scene> without = parse_scene(R"({"camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"primitive": {"type": "sphere", "segments": 64, "rings": 32}}]})",
                                      "plain.json");
  ASSERT_TRUE(without) << without.error().message;
  EXPECT_FALSE(without->lod.enabled);
  EXPECT_TRUE(without->meshes[0].levels.empty());
}

TEST(SceneLod, BadSettingsNameTheirPath) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"eccentricity_deg": [20, 10, 30]})", "/lod/eccentricity_deg: must be three increasing numbers"},
      {R"({"radius_px": [10, 20, 30]})", "/lod/radius_px: must be three decreasing numbers"},
      {R"({"eccentricity_deg": [10, 20, 190]})", "/lod/eccentricity_deg: angles must be below 180"},
      {R"({"hysteresis": 0.7})", "/lod/hysteresis"},
      {R"({"bias": 9})", "/lod/bias"},
      {R"({"levels": 2})", "/lod"},
      {R"([1, 2])", "/lod"},
  };
  for (const auto& [lod, expected] : cases) {
    Result<Scene> scene = scene_with_lod(lod);
    ASSERT_FALSE(scene) << lod;
    EXPECT_NE(scene.error().message.find(expected), std::string::npos)
        << lod << ": " << scene.error().message;
    EXPECT_NE(scene.error().message.find("lod.json"), std::string::npos) << scene.error().message;
  }
}

}  // namespace
}  // namespace gazelight::scene
