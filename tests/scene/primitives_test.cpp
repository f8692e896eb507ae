// Built-in primitives: vertex and triangle counts, outward counter-clockwise winding, normals and
// texture coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "gazelight/scene/primitives.hpp"
#include "mesh_test_support.hpp"

namespace gazelight::scene {
namespace {

using test::face_normal;

glm::vec3 centroid(const Mesh& mesh, size_t t) {
  return (mesh.positions[mesh.indices[t * 3]] + mesh.positions[mesh.indices[t * 3 + 1]] +
          mesh.positions[mesh.indices[t * 3 + 2]]) /
         3.0f;
}

/// Checks what every primitive promises: consistent arrays, no degenerate triangle, unit normals that
/// agree with the winding, texture coordinates in [0, 1], and (for closed solids) triangles facing
/// away from the centre.
void expect_well_formed(const Mesh& mesh, bool closed_solid, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(is_consistent(mesh));
  ASSERT_GT(mesh.triangle_count(), 0u);
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    EXPECT_NEAR(glm::length(mesh.normals[i]), 1.0f, 1e-5f) << "vertex " << i;
    EXPECT_GE(mesh.uvs[i].x, 0.0f);
    EXPECT_LE(mesh.uvs[i].x, 1.0f);
    EXPECT_GE(mesh.uvs[i].y, 0.0f);
    EXPECT_LE(mesh.uvs[i].y, 1.0f);
  }
  int inward = 0;
  int disagreeing_normals = 0;
  int degenerate = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 n = face_normal(mesh, t);
    if (glm::length(n) < 1e-9f) {
      ++degenerate;
      continue;
    }
    if (closed_solid && glm::dot(n, centroid(mesh, t)) <= 0.0f) {
      ++inward;
    }
    for (int k = 0; k < 3; ++k) {
      if (glm::dot(n, mesh.normals[mesh.indices[t * 3 + k]]) <= 0.0f) {
        ++disagreeing_normals;
      }
    }
  }
  EXPECT_EQ(degenerate, 0);
  EXPECT_EQ(inward, 0) << "triangles must wind counter-clockwise seen from outside";
  EXPECT_EQ(disagreeing_normals, 0) << "vertex normals must point to the front side";
}

void expect_bounds(const Mesh& mesh, const glm::vec3& half_extent) {
  const Bounds bounds = compute_bounds(mesh);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(bounds.min[axis], -half_extent[axis], 1e-5f) << "axis " << axis;
    EXPECT_NEAR(bounds.max[axis], half_extent[axis], 1e-5f) << "axis " << axis;
  }
}

TEST(ScenePrimitives, Box) {
  const Mesh box = make_box({glm::vec3(2.0f, 4.0f, 6.0f)});
  expect_well_formed(box, true, "box");
  EXPECT_EQ(box.vertex_count(), 24u);
  EXPECT_EQ(box.triangle_count(), 12u);
  expect_bounds(box, {1.0f, 2.0f, 3.0f});
  // Flat faces: every normal is one of the six axis directions and lies at that face's extent.
  for (size_t i = 0; i < box.vertex_count(); ++i) {
    const glm::vec3 n = box.normals[i];
    EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
    EXPECT_FLOAT_EQ(glm::dot(box.positions[i], n), glm::dot(glm::vec3(1.0f, 2.0f, 3.0f), glm::abs(n)));
  }
}

TEST(ScenePrimitives, Sphere) {
  for (const auto& [segments, rings] :
       {std::pair{3, 2}, std::pair{4, 3}, std::pair{32, 16}, std::pair{7, 9}}) {
    const Mesh sphere = make_sphere({2.0f, segments, rings});
    const std::string name = "sphere " + std::to_string(segments) + "x" + std::to_string(rings);
    expect_well_formed(sphere, true, name);
    EXPECT_EQ(sphere.vertex_count(), static_cast<size_t>((segments + 1) * (rings + 1))) << name;
    EXPECT_EQ(sphere.triangle_count(), static_cast<size_t>(2 * segments * (rings - 1))) << name;
    for (size_t i = 0; i < sphere.vertex_count(); ++i) {
      EXPECT_NEAR(glm::length(sphere.positions[i]), 2.0f, 1e-5f);
      EXPECT_NEAR(glm::dot(sphere.normals[i], glm::normalize(sphere.positions[i])), 1.0f, 1e-5f);
    }
  }
  // t runs from the south pole (0) to the north pole (1).
  const Mesh sphere = make_sphere({1.0f, 8, 4});
  for (size_t i = 0; i < sphere.vertex_count(); ++i) {
    EXPECT_NEAR(sphere.uvs[i].y, std::acos(-sphere.positions[i].y) / std::acos(-1.0f), 1e-5f);
  }
}

TEST(ScenePrimitives, Cylinder) {
  for (const int segments : {3, 5, 32}) {
    const Mesh cylinder = make_cylinder({0.5f, 3.0f, segments, true});
    expect_well_formed(cylinder, true, "cylinder " + std::to_string(segments));
    const auto s = static_cast<size_t>(segments);
    EXPECT_EQ(cylinder.vertex_count(), 2 * (s + 1) + 2 * (s + 1));
    EXPECT_EQ(cylinder.triangle_count(), 2 * s + 2 * s);
    const Bounds bounds = compute_bounds(cylinder);
    EXPECT_NEAR(bounds.min.y, -1.5f, 1e-6f);
    EXPECT_NEAR(bounds.max.y, 1.5f, 1e-6f);
    EXPECT_NEAR(bounds.max.z, 0.5f, 1e-6f);  // angle 0 is +z
  }
  const Mesh open = make_cylinder({1.0f, 1.0f, 6, false});
  expect_well_formed(open, true, "open cylinder");
  EXPECT_EQ(open.triangle_count(), 12u);
}

TEST(ScenePrimitives, Cone) {
  for (const int segments : {3, 4, 32}) {
    const Mesh cone = make_cone({1.0f, 2.0f, segments, true});
    expect_well_formed(cone, true, "cone " + std::to_string(segments));
    const auto s = static_cast<size_t>(segments);
    EXPECT_EQ(cone.vertex_count(), (s + 1) + s + (s + 1));
    EXPECT_EQ(cone.triangle_count(), s + s);
    const Bounds bounds = compute_bounds(cone);
    EXPECT_NEAR(bounds.min.y, -1.0f, 1e-6f);
    EXPECT_NEAR(bounds.max.y, 1.0f, 1e-6f);
  }
  // Side normals are perpendicular to the slant: for radius 1 and height 2 they tilt up by atan(1/2).
  const Mesh cone = make_cone({1.0f, 2.0f, 16, false});
  for (size_t i = 0; i < cone.vertex_count(); ++i) {
    EXPECT_NEAR(cone.normals[i].y, 1.0f / std::sqrt(5.0f), 1e-5f);
  }
}

TEST(ScenePrimitives, GridFacesUp) {
  for (const auto& segments : {glm::ivec2(1, 1), glm::ivec2(3, 2), glm::ivec2(16, 16)}) {
    const Mesh grid = make_grid({glm::vec2(4.0f, 2.0f), segments});
    expect_well_formed(grid, false, "grid");
    EXPECT_EQ(grid.vertex_count(), static_cast<size_t>((segments.x + 1) * (segments.y + 1)));
    EXPECT_EQ(grid.triangle_count(), static_cast<size_t>(2 * segments.x * segments.y));
    expect_bounds(grid, {2.0f, 0.0f, 1.0f});
    for (size_t t = 0; t < grid.triangle_count(); ++t) {
      EXPECT_GT(face_normal(grid, t).y, 0.0f) << "triangle " << t << " must face +y";
    }
    for (size_t i = 0; i < grid.vertex_count(); ++i) {
      // s with +x, t with −z.
      EXPECT_NEAR(grid.uvs[i].x, grid.positions[i].x / 4.0f + 0.5f, 1e-6f);
      EXPECT_NEAR(grid.uvs[i].y, 0.5f - grid.positions[i].z / 2.0f, 1e-6f);
    }
  }
}

TEST(SceneMesh, SmoothNormalsAreSharedAcrossSeams) {
  // Two triangles of a square in the xy plane, with the diagonal's vertices duplicated (a seam).
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.uvs.assign(6, glm::vec2(0.0f));
  mesh.indices = {0, 1, 2, 3, 4, 5};
  compute_smooth_normals(mesh);
  ASSERT_TRUE(is_consistent(mesh));
  for (const glm::vec3& n : mesh.normals) {
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  }
  // A bent pair: the shared edge's normal is the area-weighted average of both faces.
  Mesh bent;
  bent.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bent.uvs.assign(4, glm::vec2(0.0f));
  bent.indices = {0, 1, 2, 0, 3, 1};  // one face towards +z, one towards +y
  compute_smooth_normals(bent);
  EXPECT_NEAR(bent.normals[0].y, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(bent.normals[0].z, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(bent.normals[2].z, 1.0f, 1e-6f);
  EXPECT_NEAR(bent.normals[3].y, 1.0f, 1e-6f);
}

TEST(SceneMesh, ConsistencyCheckFindsBadIndices) {
  Mesh mesh = make_box({});
  EXPECT_TRUE(is_consistent(mesh));
  mesh.indices.back() = 24;
  EXPECT_FALSE(is_consistent(mesh));
  mesh = make_box({});
  mesh.uvs.pop_back();
  EXPECT_FALSE(is_consistent(mesh));
}

}  // namespace
}  // namespace gazelight::scene
