// OBJ meshes: good files (normals, texture coordinates, polygons, negative indices, sharing) and
// malformed ones (the message names the file and line).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "gazelight/scene/obj_loader.hpp"
#include "mesh_test_support.hpp"
#include "scene_test_support.hpp"

namespace gazelight::scene {
namespace {

using ::testing::HasSubstr;

std::string obj_error(const std::string& text) {
  Result<Mesh> mesh = parse_obj(text, "model.obj");
  EXPECT_FALSE(mesh.ok()) << "expected an error for:\n" << text;
  return mesh.ok() ? std::string() : mesh.error().message;
}

using test::face_normal;

TEST(SceneObj, TriangleWithNormalsAndTextureCoordinates) {
  Result<Mesh> mesh = parse_obj(
      "# a triangle\n"
      "v 0 0 0\nv 2 0 0\nv 0 2 0\n"
      "vt 0 0\nvt 1 0\nvt 0 1\n"
      "vn 0 0 5\n"  // not unit length: normalised on load
      "f 1/1/1 2/2/1 3/3/1\n",
      "tri.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_TRUE(is_consistent(*mesh));
  ASSERT_EQ(mesh->vertex_count(), 3u);
  ASSERT_EQ(mesh->triangle_count(), 1u);
  EXPECT_EQ(mesh->positions[1], glm::vec3(2, 0, 0));
  EXPECT_EQ(mesh->uvs[2], glm::vec2(0, 1));
  for (const glm::vec3& n : mesh->normals) {
    EXPECT_EQ(n, glm::vec3(0, 0, 1));
  }
}

TEST(SceneObj, QuadIsTriangulatedKeepingItsWinding) {
  Result<Mesh> mesh = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", "quad.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->triangle_count(), 2u);
  EXPECT_EQ(mesh->vertex_count(), 4u);
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_GT(face_normal(*mesh, t).z, 0.0f) << "counter-clockwise in xy faces +z";
  }
  // No vn lines: normals are computed from the faces.
  for (const glm::vec3& n : mesh->normals) {
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  }
  // No vt lines: (0, 0).
  EXPECT_EQ(mesh->uvs[3], glm::vec2(0.0f));
}

TEST(SceneObj, SharesVerticesAndAcceptsNegativeIndices) {
  // A cube: 8 positions, 6 quads written with relative indices, plus groups and materials to skip.
  const std::string cube =
      "mtllib cube.mtl\no cube\n"
      "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\nv -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
      "g sides\nusemtl red\ns 1\n"
      "f -8 -7 -6 -5\n"   // front  (1 2 3 4)
      "f -3 -4 -1 -2\n"   // back   (6 5 8 7)
      "f -4 -8 -5 -1\n"   // left   (5 1 4 8)
      "f -7 -3 -2 -6\n"   // right  (2 6 7 3)
      "f -5 -6 -2 -1\n"   // top    (4 3 7 8)
      "f -4 -3 -7 -8\n";  // bottom (5 6 2 1)
  Result<Mesh> mesh = parse_obj(cube, "cube.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->vertex_count(), 8u);
  EXPECT_EQ(mesh->triangle_count(), 12u);
  for (size_t t = 0; t < mesh->triangle_count(); ++t) {
    const glm::vec3 centroid =
        (mesh->positions[mesh->indices[t * 3]] + mesh->positions[mesh->indices[t * 3 + 1]] +
         mesh->positions[mesh->indices[t * 3 + 2]]) /
        3.0f;
    EXPECT_GT(glm::dot(face_normal(*mesh, t), centroid), 0.0f) << "triangle " << t;
  }
  // Smooth normals at a cube corner point outwards, into the corner's octant (not exactly along the
  // diagonal: the area weighting counts a face twice at a corner its split diagonal touches).
  for (size_t i = 0; i < mesh->vertex_count(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GT(mesh->normals[i][axis] * mesh->positions[i][axis], 0.1f) << "vertex " << i;
    }
  }
}

TEST(SceneObj, SplitsVerticesWithDifferentAttributes) {
  Result<Mesh> mesh = parse_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 1\n"
      "f 1/1 2/1 3/1\nf 2/2 4/2 3/2\n",
      "split.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->vertex_count(), 6u);  // vertices 2 and 3 appear with two texture coordinates
  EXPECT_EQ(mesh->triangle_count(), 2u);
}

TEST(SceneObj, PolygonsAreFansFromTheirFirstVertex) {
  Result<Mesh> mesh = parse_obj(
      "v 1 0 0\nv 0.5 1 0\nv -0.5 1 0\nv -1 0 0\nv -0.5 -1 0\nv 0.5 -1 0\nf 1 2 3 4 5 6\n", "hex.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5}));
}

TEST(SceneObj, AFaceHasAtMost255Vertices) {
  std::string text;
  for (int i = 0; i < 256; ++i) text += "v " + std::to_string(i) + " " + std::to_string(i % 2) + " 0\n";
  std::string face = "f";
  for (int i = 1; i <= 255; ++i) face += " " + std::to_string(i);
  Result<Mesh> largest = parse_obj(text + face + "\n", "big.obj");
  ASSERT_TRUE(largest.ok()) << largest.error().message;
  EXPECT_EQ(largest->triangle_count(), 253u);
  EXPECT_EQ(obj_error(text + face + " 256\n"),
            "model.obj:257: a face (f) has 256 vertices; at most 255 are supported (split the polygon)");
}

TEST(SceneObj, LoadsFromAFile) {
  const test::TempDir dir;
  const std::string path =
      dir.write("m.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1//1 2//1 3//1\r\nvn 0 0 1\r\n");
  Result<Mesh> mesh = load_obj(path);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->triangle_count(), 1u);
  EXPECT_EQ(mesh->normals[0], glm::vec3(0, 0, 1));

  Result<Mesh> missing = load_obj(dir.file("none.obj"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            dir.file("none.obj") + ": cannot open OBJ file: No such file or directory");
}

TEST(SceneObj, MalformedLinesNameTheLine) {
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n"), "model.obj:2: \"x\" is not a finite number");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n"),
            "model.obj:2: a vertex (v) needs 3 (x y z), 4 (x y z w) or 6 (x y z r g b) numbers, got 2");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 1\nf 1 2 3\n"),
            "model.obj:4: a normal (vn) needs 3 numbers, got 2");
  EXPECT_EQ(obj_error("v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            "model.obj:1: \"nan\" is not a finite number");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# comment\nf 1 2 9\n"),
            "model.obj:6: vertex position index 9 is out of range (the file has 3)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n"),
            "model.obj:4: vertex position index -4 reaches before the first one (3 so far)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n"),
            "model.obj:4: texture coordinate index 1 is out of range (the file has 0)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n"),
            "model.obj:4: a face (f) needs at least 3 vertices, got 2");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"),
            "model.obj:4: face vertex \"0\" has an index that is not a non-zero integer");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n"),
            "model.obj:4: face vertex \"1/1/1/1\" is not of the form v, v/vt, v//vn or v/vt/vn");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n"),
            "model.obj:4: face vertex \"1/\" is not of the form v, v/vt, v//vn or v/vt/vn");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf a b c\n"),
            "model.obj:4: face vertex \"a\" has an index that is not a non-zero integer");
}

TEST(SceneObj, FilesWithoutFacesOrTextAreRefused) {
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\n"), "model.obj: contains no faces (f lines)");
  EXPECT_EQ(obj_error(""), "model.obj: contains no faces (f lines)");
  EXPECT_EQ(obj_error(std::string("v 0 0 0\0\x01\x02", 10)),
            "model.obj: contains NUL bytes: not an OBJ text file");
}

}  // namespace
}  // namespace gazelight::scene
