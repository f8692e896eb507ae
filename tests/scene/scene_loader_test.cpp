// Scene file loading: a good scene's values, and one clear message for every class of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gazelight/platform/image_io.hpp"
#include "gazelight/scene/scene_file.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "scene_test_support.hpp"

namespace gazelight::scene {
namespace {

using test::scene_with_objects;
using test::TempDir;
using ::testing::HasSubstr;
using ::testing::Not;

/// Loads `text` written to scene.json in a fresh directory and expects an error; returns its message.
std::string load_error(const TempDir& dir, const std::string& text) {
  const std::string path = dir.write("scene.json", text);
  Result<Scene> scene = load_scene(path);
  EXPECT_FALSE(scene.ok()) << "expected an error for:\n" << text;
  if (scene.ok()) {
    return {};
  }
  // Every message names the scene file first.
  EXPECT_EQ(scene.error().message.rfind(path, 0), 0u) << scene.error().message;
  return scene.error().message;
}

std::string object_error(const std::string& object_json) {
  const TempDir dir;
  return load_error(dir, scene_with_objects(object_json));
}

const char* kBox = R"({"primitive": {"type": "box"})";  // an object left open

TEST(SceneLoader, ReadsEveryFieldOfAGoodScene) {
  const TempDir dir;
  std::vector<uint8_t> rgba = {
      255, 0, 0,   255, 0,   255, 0,   255,   // top row: red, green
      0,   0, 255, 255, 255, 255, 255, 128};  // bottom row: blue, half-transparent white
  std::filesystem::create_directories(dir.file("tex"));
  ASSERT_TRUE(platform::write_png(dir.file("tex/four.png"), 2, 2, rgba).ok());
  dir.write("models/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path = dir.write("scene.json", R"({
    // comments are allowed
    "version": 1,
    "camera": {"position": [1, 2, 3], "target": [0, 1, 0], "up": [0, 1, 0], "fov_y_deg": 50,
               "near": 0.5, "far": 40},
    "background": [0.1, 0.2, 0.3],
    "objects": [
      {"name": "floor", "primitive": {"type": "grid", "size": [10, 20], "segments": [4, 2]},
       "texture": {"image": "tex/four.png", "filter": "nearest", "wrap": "clamp", "env": "decal",
                   "uv_scale": [4, 8]},
       "render": {"cull": "none", "blend": "alpha", "depth_test": false, "depth_func": "lequal",
                  "depth_write": false}},
      {"mesh": "models/tri.obj", "color": [1, 0.5, 0.25, 0.75],
       "transform": {"translate": [1, 2, 3], "rotate_deg": [10, 20, 30], "scale": 2}},
      {"mesh": "models/tri.obj"}
    ]
  })");
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;

  EXPECT_EQ(scene->source_path, path);
  EXPECT_EQ(scene->camera.position, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene->camera.target, glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(scene->camera.fov_y_deg, 50.0f);
  EXPECT_FLOAT_EQ(scene->camera.near_plane, 0.5f);
  EXPECT_FLOAT_EQ(scene->camera.far_plane, 40.0f);
  EXPECT_EQ(scene->background, glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
  ASSERT_EQ(scene->objects.size(), 3u);

  const SceneObject& floor = scene->objects[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.json_path, "/objects/0");
  EXPECT_EQ(scene->meshes[floor.mesh].vertex_count(), 5u * 3u);
  EXPECT_EQ(scene->meshes[floor.mesh].triangle_count(), 2u * 4u * 2u);
  ASSERT_EQ(floor.texture.texture, 0);
  EXPECT_EQ(floor.texture.sampler.filter, raster::TextureFilter::kNearest);
  EXPECT_EQ(floor.texture.sampler.wrap_s, raster::TextureWrap::kClampToEdge);
  EXPECT_EQ(floor.texture.sampler.wrap_t, raster::TextureWrap::kClampToEdge);
  EXPECT_EQ(floor.texture.env, raster::TexEnv::kDecal);
  EXPECT_EQ(floor.texture.uv_scale, glm::vec2(4, 8));
  EXPECT_EQ(floor.render.cull, raster::CullMode::kNone);
  EXPECT_EQ(floor.render.blend, raster::BlendMode::kAlpha);
  EXPECT_FALSE(floor.render.depth_test);
  EXPECT_EQ(floor.render.depth_func, raster::DepthFunc::kLequal);
  EXPECT_FALSE(floor.render.depth_write);

  // Texture rows are flipped so that t = 0 is the image's bottom row.
  ASSERT_EQ(scene->textures.size(), 1u);
  const raster::Texture& texture = scene->textures[0];
  ASSERT_EQ(texture.width(), 2);
  ASSERT_EQ(texture.height(), 2);
  EXPECT_EQ(texture.texel(0, 0), (raster::Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(texture.texel(1, 0), (raster::Rgba8{255, 255, 255, 128}));
  EXPECT_EQ(texture.texel(0, 1), (raster::Rgba8{255, 0, 0, 255}));

  const SceneObject& triangle = scene->objects[1];
  EXPECT_TRUE(triangle.name.empty());
  EXPECT_EQ(triangle.color, glm::vec4(1, 0.5f, 0.25f, 0.75f));
  EXPECT_EQ(triangle.transform.translate, glm::vec3(1, 2, 3));
  EXPECT_EQ(triangle.transform.rotate_deg, glm::vec3(10, 20, 30));
  EXPECT_EQ(triangle.transform.scale, glm::vec3(2));
  EXPECT_EQ(scene->meshes[triangle.mesh].triangle_count(), 1u);
  // Defaults.
  EXPECT_EQ(triangle.texture.texture, -1);
  EXPECT_EQ(triangle.render.cull, raster::CullMode::kBack);
  EXPECT_EQ(triangle.render.blend, raster::BlendMode::kOff);
  EXPECT_TRUE(triangle.render.depth_test);
  EXPECT_EQ(triangle.render.depth_func, raster::DepthFunc::kLess);
  EXPECT_TRUE(triangle.render.depth_write);
  // The same OBJ file is loaded once and shared.
  EXPECT_EQ(scene->objects[2].mesh, triangle.mesh);
  EXPECT_EQ(scene->meshes.size(), 2u);
  EXPECT_FALSE(scene->uses_lighting());
}

TEST(SceneLoader, PathsAreRelativeToTheSceneFile) {
  const TempDir dir;
  dir.write("deep/models/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string path =
      dir.write("deep/scenes/s.json", scene_with_objects(R"({"mesh": "../models/tri.obj"})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->meshes.at(0).triangle_count(), 1u);
}

TEST(SceneLoader, VertexColorGradientRunsAlongTheAxis) {
  const TempDir dir;
  const std::string path = dir.write(
      "s.json",
      scene_with_objects(R"({"primitive": {"type": "box", "size": [1, 2, 1]}, "color": [1, 1, 1, 0.5],
         "vertex_colors": {"axis": "y", "from": [0, 0, 0], "to": [1, 0.5, 0]}})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const SceneObject& box = scene->objects[0];
  const Mesh& mesh = scene->meshes[box.mesh];
  ASSERT_EQ(box.vertex_colors.size(), mesh.vertex_count());
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    const float t = (mesh.positions[i].y + 1.0f) / 2.0f;
    EXPECT_NEAR(box.vertex_colors[i].r, t, 1e-6f);
    EXPECT_NEAR(box.vertex_colors[i].g, 0.5f * t, 1e-6f);
    EXPECT_NEAR(box.vertex_colors[i].a, 0.5f, 1e-6f) << "object alpha multiplies the gradient";
  }
}

TEST(SceneLoader, InlineVertexColorsGiveOneColourPerVertex) {
  const TempDir dir;
  std::string colors;
  for (int i = 0; i < 24; ++i) colors += (i > 0 ? ", [" : "[") + std::to_string(i / 24.0) + ", 0.5, 1]";
  const std::string path =
      dir.write("s.json", scene_with_objects(R"({"primitive": {"type": "box"}, "color": [1, 1, 1, 0.5],
                                      "vertex_colors": [)" +
                                             colors + "]}"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const SceneObject& box = scene->objects[0];
  ASSERT_EQ(box.vertex_colors.size(), 24u);
  for (size_t i = 0; i < 24; ++i) {
    EXPECT_NEAR(box.vertex_colors[i].r, static_cast<float>(i) / 24.0f, 1e-6f);
    EXPECT_EQ(box.vertex_colors[i].g, 0.5f);
    EXPECT_EQ(box.vertex_colors[i].a, 0.5f) << "the object colour multiplies each vertex colour";
  }
}

TEST(SceneLoader, InlineVertexColorsMustMatchTheMesh) {
  EXPECT_THAT(
      object_error(R"({"primitive": {"type": "box"}, "vertex_colors": [[1, 0, 0], [0, 1, 0]]})"),
      HasSubstr(": /objects/0/vertex_colors: expected 24 colours (one per vertex of the mesh), got 2"));
  std::string colors;
  for (int i = 0; i < 24; ++i) colors += i == 5 ? ", [1, 2, 0]" : (i > 0 ? ", [0, 0, 0]" : "[0, 0, 0]");
  EXPECT_THAT(object_error(R"({"primitive": {"type": "box"}, "vertex_colors": [)" + colors + "]}"),
              HasSubstr(": /objects/0/vertex_colors/5"));
  EXPECT_THAT(
      object_error(R"({"primitive": {"type": "box"}, "vertex_colors": "red"})"),
      HasSubstr(": /objects/0/vertex_colors: expected an array of colours (one per vertex) or a gradient"));
}

TEST(SceneLoader, APartialBackMaterialTakesTheFrontsOtherValues) {
  const TempDir dir;
  const std::string path = dir.write("s.json", scene_with_objects(R"({"primitive": {"type": "box"},
          "material": {"diffuse": [0.8, 0.1, 0.1, 1], "specular": [1, 1, 1, 1], "shininess": 40,
                       "back": {"diffuse": [0.1, 0.1, 0.8, 1]}}})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const lighting::Material& m = *scene->objects[0].material;
  EXPECT_EQ(m.back.diffuse, glm::vec4(0.1f, 0.1f, 0.8f, 1.0f));
  EXPECT_EQ(m.back.specular, m.front.specular);
  EXPECT_EQ(m.back.shininess, 40.0f);
  EXPECT_EQ(m.back.ambient, m.front.ambient);
}

TEST(SceneLoader, ColorMaterialOfALitObject) {
  const TempDir dir;
  const std::string path =
      dir.write("s.json", scene_with_objects(R"({"primitive": {"type": "box"}, "material": {},
                                      "color_material": {"enabled": true, "face": "front", "mode": "diffuse"}})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const lighting::ColorMaterial& cm = scene->objects[0].color_material;
  EXPECT_TRUE(cm.enabled);
  EXPECT_EQ(cm.faces, lighting::Faces::kFront);
  EXPECT_EQ(cm.mode, lighting::ColorMaterialMode::kDiffuse);
  EXPECT_THAT(object_error(R"({"primitive": {"type": "box"}, "color_material": {"enabled": true}})"),
              HasSubstr(": /objects/0/color_material: needs a \"material\""));
  EXPECT_THAT(
      object_error(R"({"primitive": {"type": "box"}, "material": {}, "color_material": {"mode": "shiny"}})"),
      HasSubstr("/objects/0/color_material/mode"));
}

TEST(SceneLoader, ParsesLightingWithTheLightingModule) {
  const TempDir dir;
  const std::string path = dir.write("s.json", std::string(R"({ )") + test::kTestCamera + R"(,
      "lights": [{"position": [0, 1, 0, 0]}, {"diffuse": [0.5, 0.5, 0.5, 1], "position": [1, 2, 3, 1]}],
      "light_model": {"two_side": true},
      "objects": [{"primitive": {"type": "box"},
                   "material": {"diffuse": [1, 0, 0, 1], "shininess": 10, "back": {"diffuse": [0, 0, 1, 1]}}},
                  {"primitive": {"type": "box"}, "material": {"specular": [1, 1, 1, 1]}},
                  {"primitive": {"type": "box"}}]})");
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->uses_lighting());
  ASSERT_EQ(scene->lighting.lights.size(), 2u);
  EXPECT_EQ(scene->lighting.lights[0].diffuse, glm::vec4(1.0f)) << "light 0 defaults to white, as in GL";
  EXPECT_EQ(scene->lighting.lights[0].position, glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(scene->lighting.lights[1].diffuse, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(scene->lighting.lights[1].specular, glm::vec4(0, 0, 0, 1)) << "other lights default to black";
  ASSERT_TRUE(scene->lighting.light_model.has_value());
  EXPECT_TRUE(scene->lighting.light_model->two_side);
  ASSERT_TRUE(scene->objects[0].material.has_value());
  EXPECT_EQ(scene->objects[0].material->front.diffuse, glm::vec4(1, 0, 0, 1));
  EXPECT_FLOAT_EQ(scene->objects[0].material->front.shininess, 10.0f);
  EXPECT_EQ(scene->objects[0].material->back.diffuse, glm::vec4(0, 0, 1, 1));
  EXPECT_EQ(scene->objects[1].material->back.specular, glm::vec4(1.0f)) << "the back defaults to the front";
  EXPECT_FALSE(scene->objects[2].material.has_value());

  const TempDir bad;
  const std::string no_objects = std::string("{") + test::kTestCamera + R"(, "objects": [], )";
  EXPECT_THAT(load_error(bad, no_objects + R"("lights": {}})"),
              HasSubstr(": /lights: expected an array of lights, got an object"));
  EXPECT_THAT(load_error(bad, no_objects + R"("lights": [{}, {"spot_cutoff": 95}]})"),
              HasSubstr("scene.json: /lights/1: spot_cutoff is 95"));
  EXPECT_THAT(load_error(bad, no_objects + R"("light_model": {"two_sided": true}})"),
              HasSubstr(": /light_model: unknown key \"two_sided\""));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "box"}, "material": 3})"),
              HasSubstr(": /objects/0/material: "));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "box"}, "material": {"back": {"shininess": 200}}})"),
              HasSubstr(": /objects/0/material/back"));
}

TEST(SceneLoader, MissingFile) {
  const TempDir dir;
  Result<Scene> scene = load_scene(dir.file("nope.json"));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message,
            dir.file("nope.json") + ": cannot open scene file: No such file or directory");
  Result<Scene> directory = load_scene(dir.path().string());
  ASSERT_FALSE(directory.ok());
  EXPECT_THAT(directory.error().message, HasSubstr("not a regular file"));
}

TEST(SceneLoader, MalformedJsonNamesLineAndColumn) {
  const TempDir dir;
  // The second comma on line 3 (column 27) is where a key should start.
  const std::string text = "{\n  \"camera\": {\n    \"position\": [0, 0, 5],,\n  }\n}\n";
  const std::string message = load_error(dir, text);
  EXPECT_THAT(message, HasSubstr("scene.json:3:27: malformed JSON: "));
  EXPECT_THAT(message, Not(HasSubstr("json.exception"))) << "nlohmann's prefix is dropped";

  EXPECT_THAT(load_error(dir, "{\n\"camera\": tru\n}"), HasSubstr("scene.json:2:"));
  EXPECT_THAT(load_error(dir, "{\"objects\": [1, 2"), HasSubstr("scene.json:1:"));
  EXPECT_THAT(load_error(dir, ""), HasSubstr("scene.json:1:1: malformed JSON"));
}

TEST(SceneLoader, LineAndColumnCountBytesFromOne) {
  const TempDir dir;
  const std::string message = load_error(dir, "\n\n   @");
  EXPECT_THAT(message, HasSubstr("scene.json:3:4: malformed JSON"));
}

TEST(SceneLoader, DuplicateKeysAreNamed) {
  EXPECT_THAT(object_error(R"({"primitive": {"type": "box"}, "color": [1, 0, 0], "color": [0, 1, 0]})"),
              HasSubstr(": /objects/0/color: key given twice in the same object"));
  EXPECT_THAT(
      object_error(std::string(kBox) + R"(}, {"primitive": {"type": "sphere", "radius": 1, "radius": 2}})"),
      HasSubstr(": /objects/1/primitive/radius: key given twice"));
}

TEST(SceneLoader, TopLevelMustBeAnObject) {
  const TempDir dir;
  EXPECT_THAT(load_error(dir, "[1, 2]"),
              HasSubstr("scene.json: top level: expected an object, got an array of 2 elements"));
}

TEST(SceneLoader, MissingFields) {
  const TempDir dir;
  EXPECT_THAT(load_error(dir, R"({"objects": []})"),
              HasSubstr(": top level: missing required key \"camera\""));
  EXPECT_THAT(load_error(dir, std::string("{") + test::kTestCamera + "}"),
              HasSubstr(": top level: missing required key \"objects\""));
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 0, 1]}, "objects": []})"),
              HasSubstr(": /camera: missing required key \"target\""));
  EXPECT_THAT(object_error(R"({"color": [1, 0, 0]})"),
              HasSubstr(": /objects/0: needs either \"mesh\" (an OBJ file) or \"primitive\""));
  EXPECT_THAT(object_error(R"({"primitive": {"size": 1}})"),
              HasSubstr(": /objects/0/primitive: missing required key \"type\""));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": {"filter": "nearest"}})"),
              HasSubstr(": /objects/0/texture: missing required key \"image\""));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "vertex_colors": {"from": [0, 0, 0]}})"),
              HasSubstr(": /objects/0/vertex_colors: missing required key \"to\""));
}

TEST(SceneLoader, MistypedFields) {
  const TempDir dir;
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 0, 1], "target": [0, 0, 0], "fov_y_deg": "wide"},
                                  "objects": []})"),
              HasSubstr(": /camera/fov_y_deg: expected a number > 0 and < 180, got \"wide\" (a string)"));
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 0], "target": [0, 0, 0]}, "objects": []})"),
              HasSubstr(": /camera/position: expected an array of 3 numbers, got an array of 2 elements"));
  EXPECT_THAT(
      load_error(dir, R"({"camera": {"position": [0, null, 1], "target": [0, 0, 0]}, "objects": []})"),
      HasSubstr(": /camera/position/1: expected a number"));
  EXPECT_THAT(load_error(dir, std::string("{") + test::kTestCamera + R"(, "objects": {}})"),
              HasSubstr(": /objects: expected an array of objects, got an object"));
  EXPECT_THAT(object_error("42"), HasSubstr(": /objects/0: expected an object, got 42"));
  EXPECT_THAT(object_error(R"({"mesh": 7})"), HasSubstr(": /objects/0/mesh: expected a string, got 7"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "cylinder", "caps": "yes"}})"),
              HasSubstr(": /objects/0/primitive/caps: expected true or false, got \"yes\" (a string)"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "sphere", "segments": 3.5}})"),
              HasSubstr(": /objects/0/primitive/segments: expected an integer >= 3 and <= 1024, got 3.5"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "name": ""})"),
              HasSubstr(": /objects/0/name: expected a non-empty string"));
  EXPECT_THAT(object_error(R"({"mesh": ""})"),
              HasSubstr(": /objects/0/mesh: expected a file name, got an empty string"));
}

TEST(SceneLoader, IntegralFloatsCountAsIntegers) {
  const TempDir dir;
  const std::string path = dir.write(
      "s.json", scene_with_objects(R"({"primitive": {"type": "sphere", "segments": 4.0, "rings": 2}})"));
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->meshes[0].vertex_count(), 5u * 3u);
}

TEST(SceneLoader, OutOfRangeValues) {
  EXPECT_THAT(object_error(R"({"primitive": {"type": "sphere", "segments": -1}})"),
              HasSubstr(": /objects/0/primitive/segments: expected an integer >= 3, got -1"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "sphere", "rings": 100000}})"),
              HasSubstr(": /objects/0/primitive/rings: expected an integer <= 512, got 100000"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "grid", "segments": [4, 0]}})"),
              HasSubstr(": /objects/0/primitive/segments/1: expected an integer >= 1, got 0"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "cone", "radius": 0}})"),
              HasSubstr(": /objects/0/primitive/radius: expected a number > 0, got 0"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "color": [1.5, 0, 0]})"),
              HasSubstr(": /objects/0/color/0: expected a number <= 1, got 1.5"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "color": [1, 0]})"),
              HasSubstr(": /objects/0/color: expected a colour [r, g, b] or [r, g, b, a]"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "transform": {"scale": [1, -1, 1]}})"),
              HasSubstr(": /objects/0/transform/scale/1: expected a number > 0, got -1"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "transform": {"translate": [1e9, 0, 0]}})"),
              HasSubstr(": /objects/0/transform/translate/0: expected a number <= 1000000, got 1000000000"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": {"image": "x.png", "uv_scale": 0}})"),
              HasSubstr(": /objects/0/texture/uv_scale: expected a number > 0, got 0"));

  const TempDir dir;
  EXPECT_THAT(load_error(dir, R"({"version": 2, "camera": {}, "objects": []})"),
              HasSubstr(": /version: expected an integer <= 1, got 2"));
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 0, 1], "target": [0, 0, 0], "fov_y_deg": 180},
                                  "objects": []})"),
              HasSubstr(": /camera/fov_y_deg: expected a number < 180, got 180"));
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 0, 1], "target": [0, 0, 0], "near": 2, "far": 1},
                                  "objects": []})"),
              HasSubstr(": /camera/far: must be greater than near"));
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 0, 1], "target": [0, 0, 1]}, "objects": []})"),
              HasSubstr(": /camera/target: must differ from the camera position"));
  EXPECT_THAT(load_error(dir, R"({"camera": {"position": [0, 5, 0], "target": [0, 0, 0]}, "objects": []})"),
              HasSubstr(": /camera/up: must not be zero or parallel to the view direction"));
}

TEST(SceneLoader, UnknownKeysAreErrors) {
  const TempDir dir;
  EXPECT_THAT(load_error(dir, std::string("{") + test::kTestCamera + R"(, "objcts": []})"),
              HasSubstr(": /objcts: unknown key \"objcts\" (did you mean \"objects\"?)"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "colour": [1, 0, 0]})"),
              HasSubstr(": /objects/0/colour: unknown key \"colour\" (did you mean \"color\"?)"));
  EXPECT_THAT(
      object_error(std::string(kBox) + R"(, "render": {"depth_writes": false}})"),
      HasSubstr(
          ": /objects/0/render/depth_writes: unknown key \"depth_writes\" (did you mean \"depth_write\"?)"));
  // Keys of another primitive type are unknown for this one.
  EXPECT_THAT(
      object_error(R"({"primitive": {"type": "box", "radius": 1}})"),
      HasSubstr(": /objects/0/primitive/radius: unknown key \"radius\" (known keys here: type, size)"));
  // A misspelt key is reported as such, not as the missing key it was meant to be.
  EXPECT_THAT(object_error(R"({"primitve": {"type": "box"}})"),
              HasSubstr(": /objects/0/primitve: unknown key \"primitve\" (did you mean \"primitive\"?)"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "box"}, "a/b": 1})"),
              HasSubstr(": /objects/0/a~1b: unknown key"));
}

TEST(SceneLoader, UnknownChoices) {
  EXPECT_THAT(
      object_error(std::string(kBox) + R"(, "render": {"cull": "bak"}})"),
      HasSubstr(
          ": /objects/0/render/cull: expected one of \"none\", \"back\", \"front\", got \"bak\" (a string)"));
  EXPECT_THAT(object_error(R"({"primitive": {"type": "torus"}})"),
              HasSubstr(": /objects/0/primitive/type: expected one of \"box\", \"sphere\", \"cylinder\", "
                        "\"cone\", \"grid\""));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "render": {"depth_func": "LESS"}})"),
              HasSubstr(": /objects/0/render/depth_func: expected one of \"never\", \"less\""));
  EXPECT_THAT(
      object_error(std::string(kBox) + R"(, "render": {"blend": true}})"),
      HasSubstr(": /objects/0/render/blend: expected one of \"off\", \"alpha\", \"additive\", got true"));
}

TEST(SceneLoader, ObjectStructureErrors) {
  EXPECT_THAT(object_error(R"({"mesh": "a.obj", "primitive": {"type": "box"}})"),
              HasSubstr(": /objects/0: has both \"mesh\" and \"primitive\"; give one"));
  EXPECT_THAT(
      object_error(
          R"({"name": "crate", "primitive": {"type": "box"}}, {"name": "crate", "primitive": {"type": "box"}})"),
      HasSubstr(": /objects/1/name: \"crate\" is already the name of /objects/0"));
}

TEST(SceneLoader, BadAssetFiles) {
  const TempDir dir;
  std::string message =
      load_error(dir, scene_with_objects(std::string(kBox) + R"(, "texture": {"image": "missing.png"}})"));
  EXPECT_THAT(message,
              HasSubstr(": /objects/0/texture/image: " + dir.file("missing.png") + ": cannot open image"));

  dir.write("garbage.png", "this is not a PNG file at all");
  message =
      load_error(dir, scene_with_objects(std::string(kBox) + R"(, "texture": {"image": "garbage.png"}})"));
  EXPECT_THAT(message, HasSubstr(": /objects/0/texture/image: " + dir.file("garbage.png") + ": "));

  message = load_error(dir, scene_with_objects(R"({"mesh": "missing.obj"})"));
  EXPECT_THAT(message, HasSubstr(": /objects/0/mesh: " + dir.file("missing.obj") + ": cannot open OBJ file"));

  dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n");
  message = load_error(dir, scene_with_objects(R"({"mesh": "bad.obj"})"));
  EXPECT_THAT(message,
              HasSubstr(": /objects/0/mesh: " + dir.file("bad.obj") + ":3: \"zero\" is not a finite number"));
}

}  // namespace
}  // namespace gazelight::scene

namespace gazelight::scene {
namespace {

// Live video textures: the loader records the device and makes a mid-grey placeholder of the
// capture size; it never opens the device (these devices do not exist).
TEST(SceneLoaderVideo, AV4l2StringIsAVideoTextureWithAGreyPlaceholder) {
  const std::string text = scene_with_objects(std::string(kBox) + R"(, "texture": "v4l2:/dev/video-missing"},
    )" + std::string(kBox) + R"(, "texture": {"video": "/dev/video-missing", "env": "replace"}},
    )" + std::string(kBox) + R"(, "texture": {"video": "v4l2:/dev/video-other", "size": [320, 240],
                                             "filter": "nearest", "wrap": "clamp"}})");
  Result<Scene> scene = parse_scene(text, "video.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->video_textures.size(), 2u) << "one texture per device";
  const VideoTextureSource& first = scene->video_textures[0];
  EXPECT_EQ(first.device, "/dev/video-missing");
  EXPECT_EQ(first.width, 640);
  EXPECT_EQ(first.height, 480);
  EXPECT_EQ(first.json_path, "/objects/0/texture");
  const raster::Texture& placeholder = scene->textures.at(first.texture);
  EXPECT_EQ(placeholder.width(), 640);
  EXPECT_EQ(placeholder.height(), 480);
  EXPECT_EQ(placeholder.texel(0, 0), kVideoPlaceholderTexel);
  EXPECT_EQ(placeholder.texel(639, 479), kVideoPlaceholderTexel);
  EXPECT_EQ(scene->objects[0].texture.texture, static_cast<int>(first.texture));
  EXPECT_EQ(scene->objects[0].texture.sampler.filter, raster::TextureFilter::kBilinear);
  EXPECT_EQ(scene->objects[1].texture.texture, static_cast<int>(first.texture))
      << "same device, same texture";
  EXPECT_EQ(scene->objects[1].texture.env, raster::TexEnv::kReplace);
  const VideoTextureSource& second = scene->video_textures[1];
  EXPECT_EQ(second.device, "/dev/video-other");
  EXPECT_EQ(scene->textures.at(second.texture).width(), 320);
  EXPECT_EQ(scene->textures.at(second.texture).height(), 240);
  EXPECT_EQ(scene->objects[2].texture.sampler.filter, raster::TextureFilter::kNearest);
  EXPECT_EQ(scene->objects[2].texture.sampler.wrap_s, raster::TextureWrap::kClampToEdge);
}

TEST(SceneLoaderVideo, BadVideoTexturesNameThePlace) {
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": "/dev/video0"})"),
              HasSubstr(": /objects/0/texture: a texture string must be \"v4l2:\" and a device"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": "v4l2:"})"),
              HasSubstr(": /objects/0/texture: expected a V4L2 device path such as /dev/video0, got \"\""));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": 5})"),
              HasSubstr(": /objects/0/texture: expected a texture object or \"v4l2:/dev/videoN\", got"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": {"image": "a.png", "video": "/dev/video0"}})"),
              HasSubstr(": /objects/0/texture: has both \"image\" and \"video\"; give one"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": {"image": "a.png", "size": [64, 64]}})"),
              HasSubstr(": /objects/0/texture/size: is the capture size of a \"video\" texture"));
  EXPECT_THAT(object_error(std::string(kBox) + R"(, "texture": {"video": "/dev/video0", "size": [1, 64]}})"),
              HasSubstr(": /objects/0/texture/size/0: expected an integer >= 2, got 1"));
  EXPECT_THAT(
      object_error(std::string(kBox) + R"(, "texture": "v4l2:/dev/video0"}, )" + std::string(kBox) +
                   R"(, "texture": {"video": "/dev/video0", "size": [320, 240]}})"),
      HasSubstr(": /objects/1/texture: /dev/video0 is already used at 640x480 by /objects/0/texture"));
}

}  // namespace
}  // namespace gazelight::scene

namespace gazelight::scene {
namespace {

TEST(SceneFile, ReadsTheSceneAndItsGraphInOnePass) {
  const std::string path = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json";
  Result<SceneFile> file = load_scene_file(path);
  ASSERT_TRUE(file.ok()) << file.error().message;
  Result<Scene> scene = load_scene(path);
  Result<SceneGraphDesc> graph = load_scene_graph(path);
  ASSERT_TRUE(scene.ok() && graph.ok());
  EXPECT_EQ(file->scene.source_path, scene->source_path);
  EXPECT_EQ(file->scene.objects.size(), scene->objects.size());
  EXPECT_EQ(file->scene.meshes.size(), scene->meshes.size());
  EXPECT_EQ(file->scene.textures.size(), scene->textures.size());
  EXPECT_EQ(file->scene.lighting.lights.size(), scene->lighting.lights.size());
  EXPECT_FALSE(file->graph.head_path.empty());
  EXPECT_EQ(file->graph.head_path, graph->head_path);
  EXPECT_EQ(file->graph.nodes.size(), graph->nodes.size());
  EXPECT_EQ(file->graph.lights.size(), graph->lights.size());
  EXPECT_EQ(file->graph.beams.size(), graph->beams.size());
}

TEST(SceneFile, ErrorsNameTheFileAndThePartThatIsWrong) {
  const TempDir dir;
  Result<SceneFile> missing = load_scene_file(dir.file("nope.json"));
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message,
            dir.file("nope.json") + ": cannot open scene file: No such file or directory");
  std::string graph_text = scene_with_objects(R"({"primitive": {"type": "box"}})");
  graph_text.insert(graph_text.rfind('}'), R"(, "scene_graph": {"lights": 3})");
  const std::string bad_graph = dir.write("graph.json", graph_text);
  Result<SceneFile> graph = load_scene_file(bad_graph);
  ASSERT_FALSE(graph.ok());
  EXPECT_THAT(graph.error().message, HasSubstr(bad_graph + ": /scene_graph/lights"));
  const std::string bad_scene = dir.write("scene.json", scene_with_objects(R"({"primitive": 3})"));
  Result<SceneFile> scene = load_scene_file(bad_scene);
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.error().message, HasSubstr(bad_scene + ": /objects/0/primitive"));
}

}  // namespace
}  // namespace gazelight::scene
