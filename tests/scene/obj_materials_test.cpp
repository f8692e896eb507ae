// OBJ vertex colours and MTL materials: what the files give (GL material values, textures, parts
// per material) and what is refused, with the file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "gazelight/platform/image_io.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/scene/obj_loader.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"
#include "scene_test_support.hpp"

namespace gazelight::scene {
namespace {

using test::scene_with_objects;
using test::TempDir;
using ::testing::HasSubstr;

// Two triangles of a square, the first red, the second blue, with a material each.
constexpr const char* kTwoMaterialObj = R"(mtllib looks.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl red
f 1/1 2/2 3/3
usemtl blue
f 1/1 3/3 4/4
)";

constexpr const char* kLooksMtl = R"(# two materials
newmtl red
Ka 0.1 0.0 0.0
Kd 0.9 0.1 0.1
Ks 0.5 0.5 0.5
Ns 500
d 0.75
newmtl blue
Kd 0.1 0.2 0.9
Ke 0.0 0.0 0.2
map_Kd blue.png
)";

TEST(ObjColors, VertexColoursGoToTheMesh) {
  Result<Mesh> mesh = parse_obj("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 0.5\nf 1 2 3\n", "c.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->colors.size(), 3u);
  EXPECT_EQ(mesh->colors[0], glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(mesh->colors[1], glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(mesh->colors[2], glm::vec4(0, 0, 0.5f, 1));
  EXPECT_TRUE(is_consistent(*mesh));
  Result<Mesh> plain = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "p.obj");
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(plain->colors.empty());
}

TEST(ObjColors, ColoursForSomeVerticesOrOutOfRangeAreRefused) {
  Result<Mesh> mixed = parse_obj("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nf 1 2 3\n", "c.obj");
  ASSERT_FALSE(mixed.ok());
  EXPECT_EQ(
      mixed.error().message,
      "c.obj:2: vertex colours must be given for every vertex or none: line 1 has one, line 2 has none");
  Result<Mesh> bright = parse_obj("v 0 0 0 255 0 0\nv 1 0 0 0 0 0\nv 0 1 0 0 0 0\nf 1 2 3\n", "c.obj");
  ASSERT_FALSE(bright.ok());
  EXPECT_EQ(bright.error().message, "c.obj:1: vertex colour \"255\" is outside [0, 1]");
  Result<Mesh> five = parse_obj("v 0 0 0 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "c.obj");
  ASSERT_FALSE(five.ok());
  EXPECT_THAT(five.error().message, HasSubstr("c.obj:1: a vertex (v) needs 3 (x y z), 4 (x y z w) or 6"));
}

TEST(ObjMaterials, EachMaterialIsAPartWithItsGlValues) {
  const TempDir dir;
  dir.write("looks.mtl", kLooksMtl);
  const std::string path = dir.write("square.obj", kTwoMaterialObj);
  Result<ObjModel> model = load_obj_model(path);
  ASSERT_TRUE(model.ok()) << model.error().message;
  ASSERT_EQ(model->materials.size(), 2u);
  const ObjMaterial& red = model->materials[0];
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(red.face.ambient, glm::vec4(0.1f, 0, 0, 1));
  EXPECT_EQ(red.face.diffuse, glm::vec4(0.9f, 0.1f, 0.1f, 0.75f)) << "d is the diffuse alpha";
  EXPECT_EQ(red.face.specular, glm::vec4(0.5f, 0.5f, 0.5f, 1));
  EXPECT_EQ(red.face.shininess, 128.0f) << "Ns 500 is clamped to GL's 128";
  EXPECT_TRUE(red.diffuse_map.empty());
  const ObjMaterial& blue = model->materials[1];
  EXPECT_EQ(blue.face.ambient, lighting::MaterialFace{}.ambient) << "a left-out key keeps GL's default";
  EXPECT_EQ(blue.face.emission, glm::vec4(0, 0, 0.2f, 1));
  EXPECT_EQ(blue.diffuse_map, dir.file("blue.png"));
  EXPECT_EQ(blue.diffuse_map_origin, dir.file("looks.mtl") + ":11");

  const Mesh& mesh = model->mesh;
  EXPECT_EQ(model->single_material, -1);
  ASSERT_EQ(mesh.parts.size(), 2u);
  EXPECT_EQ(mesh.parts[0].material, 0);
  EXPECT_EQ(mesh.parts[1].material, 1);
  EXPECT_EQ(mesh.parts[0].index_count, 3u);
  EXPECT_EQ(mesh.parts[1].index_count, 3u);
  EXPECT_EQ(mesh.vertex_count(), 6u) << "parts share no vertices";
  EXPECT_TRUE(is_consistent(mesh));
}

TEST(ObjMaterials, OneMaterialNeedsNoParts) {
  const TempDir dir;
  dir.write("looks.mtl", kLooksMtl);
  const std::string path =
      dir.write("tri.obj", "mtllib looks.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl blue\nf 1 2 3\n");
  Result<ObjModel> model = load_obj_model(path);
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_TRUE(model->mesh.parts.empty());
  EXPECT_EQ(model->single_material, 1);
}

std::string model_error(const std::string& obj, const std::string& mtl) {
  const TempDir dir;
  if (!mtl.empty()) dir.write("looks.mtl", mtl);
  const std::string path = dir.write("m.obj", obj);
  Result<ObjModel> model = load_obj_model(path);
  EXPECT_FALSE(model.ok()) << "expected an error for:\n" << obj << "\n" << mtl;
  if (model.ok()) return {};
  // Paths are the temporary folder's: keep the file names only.
  std::string message = model.error().message;
  for (size_t at; (at = message.find(dir.path().string() + "/")) != std::string::npos;)
    message.erase(at, dir.path().string().size() + 1);
  return message;
}

TEST(ObjMaterials, BadLibrariesNameTheFileAndLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", ""),
            "m.obj:1: mtllib looks.mtl: looks.mtl: cannot open MTL file: No such file or directory");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "usemtl green\nf 1 2 3\n", kLooksMtl),
            "m.obj:5: usemtl green: no such material in its MTL files");
  EXPECT_EQ(model_error(tri + "usemtl red\nf 1 2 3\n", ""),
            "m.obj:4: usemtl red: no such material in the file (it names no mtllib)");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "newmtl a\nKd 1 x 0\n"),
            "m.obj:1: mtllib looks.mtl: looks.mtl:2: Kd: \"x\" is not a finite number");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "newmtl a\nKd 1 0\n"),
            "m.obj:1: mtllib looks.mtl: looks.mtl:2: Kd needs 3 numbers (r g b), got 2");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "Kd 1 0 0\nnewmtl a\n"),
            "m.obj:1: mtllib looks.mtl: looks.mtl:1: Kd before the first newmtl");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "newmtl a\nd 1.5\n"),
            "m.obj:1: mtllib looks.mtl: looks.mtl:2: d: 1.5 is outside [0, 1]");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "newmtl a\nKs -1 0 0\n"),
            "m.obj:1: mtllib looks.mtl: looks.mtl:2: Ks: -1 is negative");
  EXPECT_EQ(
      model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "newmtl a\nmap_Kd -s 2 2 2 a.png\n"),
      "m.obj:1: mtllib looks.mtl: looks.mtl:2: map_Kd options (-s ...) are not supported: give only the "
      "file name");
  EXPECT_EQ(model_error("mtllib looks.mtl\n" + tri + "f 1 2 3\n", "newmtl a\nnewmtl a\n"),
            "m.obj:1: mtllib looks.mtl: looks.mtl:2: material \"a\" is already defined on line 1");
}

TEST(ObjMaterials, SceneObjectsTakeTheFilesLooksUnlessTheSceneGivesThem) {
  const TempDir dir;
  dir.write("looks.mtl", kLooksMtl);
  dir.write("square.obj", kTwoMaterialObj);
  dir.write("colored.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n");
  // blue.png: a 2 × 2 image (written by the image module's PNG writer).
  const std::vector<uint8_t> texels(16, 200);
  ASSERT_TRUE(platform::write_png(dir.file("blue.png"), 2, 2, texels).ok());
  const std::string path = dir.write("s.json", scene_with_objects(R"({"mesh": "square.obj"},
          {"mesh": "square.obj", "material": {"diffuse": [0, 1, 0, 1]}},
          {"mesh": "colored.obj", "color": [1, 1, 1, 0.5]})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const SceneObject& from_file = scene->objects[0];
  ASSERT_EQ(from_file.parts.size(), 2u);
  EXPECT_FALSE(from_file.material.has_value());
  ASSERT_TRUE(from_file.parts[0].material.has_value());
  EXPECT_EQ(from_file.parts[0].material->front.diffuse, glm::vec4(0.9f, 0.1f, 0.1f, 0.75f));
  EXPECT_EQ(from_file.parts[0].material->back.diffuse, glm::vec4(0.9f, 0.1f, 0.1f, 0.75f));
  EXPECT_EQ(from_file.parts[0].texture.texture, -1);
  EXPECT_GE(from_file.parts[1].texture.texture, 0) << "map_Kd textures the blue part";
  EXPECT_EQ(from_file.parts[1].texture.env, raster::TexEnv::kModulate);

  const SceneObject& overridden = scene->objects[1];
  ASSERT_EQ(overridden.parts.size(), 2u);
  for (const ObjectPart& part : overridden.parts) {
    ASSERT_TRUE(part.material.has_value());
    EXPECT_EQ(part.material->front.diffuse, glm::vec4(0, 1, 0, 1)) << "the scene's material wins";
  }
  const SceneObject& colored = scene->objects[2];
  ASSERT_EQ(colored.vertex_colors.size(), 3u);
  EXPECT_EQ(colored.vertex_colors[1], glm::vec4(0, 1, 0, 0.5f)) << "file colour × object colour";
}

// A scene whose only lit surfaces are the parts of an OBJ file, without lights: GL still lights
// them (ambient and emission), so the scene uses lighting and renders its parts lit.
TEST(ObjMaterials, PartsWithMaterialsAreLitInASceneWithoutLights) {
  const TempDir dir;
  dir.write("looks.mtl", "newmtl red\nKa 1 0 0\nKd 1 0 0\nnewmtl green\nKa 0 1 0\nKe 0 0.5 0\n");
  dir.write("square.obj",
            "mtllib looks.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl red\nf 1 2 3\nusemtl green\nf "
            "1 3 4\n");
  const std::string path =
      dir.write("s.json", R"({"version": 1, "camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
                    "background": [0, 0, 0], "objects": [{"mesh": "square.obj"}]})");
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->uses_lighting());
  raster::ColorBuffer color(64, 64, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(64, 64);
  SceneRenderer renderer(*scene);
  renderer.render(scene->camera.camera(1.0f), raster::RenderTarget{color.view(), depth.view()});
  // The lower right triangle is red (ambient 0.2 · 1), the upper left green (0.2 + emission 0.5).
  const raster::Rgba8 red = color.pixel(44, 44);
  const raster::Rgba8 green = color.pixel(20, 20);
  EXPECT_GT(red.r, 40);
  EXPECT_EQ(red.g, 0);
  EXPECT_EQ(green.r, 0);
  EXPECT_GT(green.g, 150);
}

TEST(ObjMaterials, AMissingTextureNamesTheMtlLine) {
  const TempDir dir;
  dir.write("looks.mtl", kLooksMtl);
  dir.write("square.obj", kTwoMaterialObj);
  const std::string path = dir.write("s.json", scene_with_objects(R"({"mesh": "square.obj"})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.error().message,
              HasSubstr(": /objects/0/mesh: " + dir.file("looks.mtl") + ":11: map_Kd: "));
  EXPECT_THAT(scene.error().message, HasSubstr("blue.png"));
}

}  // namespace
}  // namespace gazelight::scene
