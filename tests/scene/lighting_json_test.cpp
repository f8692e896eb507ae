// JSON → lighting state: GL's names and defaults, and errors that name the JSON path and the object.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "gazelight/scene/lighting_json.hpp"

namespace gazelight::scene {
namespace {

using nlohmann::json;

TEST(LightingJson, EmptyObjectsGiveGLDefaults) {
  const Result<lighting::Light> light0 = parse_light(json::object(), "/lights/0", true);
  ASSERT_TRUE(light0.ok()) << light0.error().message;
  EXPECT_EQ(light0->diffuse, glm::vec4(1.0f));
  EXPECT_EQ(light0->specular, glm::vec4(1.0f));
  EXPECT_EQ(light0->position, glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(light0->spot_cutoff, 180.0f);
  const Result<lighting::Light> light1 = parse_light(json::object(), "/lights/1", false);
  ASSERT_TRUE(light1.ok());
  EXPECT_EQ(light1->diffuse, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(light1->specular, glm::vec4(0, 0, 0, 1));
  const Result<lighting::MaterialFace> material = parse_material_face(json::object(), "/material");
  ASSERT_TRUE(material.ok());
  EXPECT_EQ(material->diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(material->shininess, 0.0f);
  const Result<lighting::LightModel> model = parse_light_model(json::object(), "/light_model");
  ASSERT_TRUE(model.ok());
  EXPECT_EQ(model->ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_EQ(model->color_control, lighting::ColorControl::kSingleColor);
  const Result<lighting::ColorMaterial> cm = parse_color_material(json::object(), "/color_material");
  ASSERT_TRUE(cm.ok());
  EXPECT_FALSE(cm->enabled);
  EXPECT_EQ(cm->faces, lighting::Faces::kFrontAndBack);
  EXPECT_EQ(cm->mode, lighting::ColorMaterialMode::kAmbientAndDiffuse);
}

TEST(LightingJson, ReadsEveryGLParameter) {
  const json light =
      json::parse(R"({"name": "lamp", "ambient": [0.1, 0.2, 0.3, 0.4], "diffuse": [-1, 0, 1, 1],
      "specular": [0.5, 0.5, 0.5, 1], "position": [1, 2, 3, 1], "spot_direction": [0, -1, 0],
      "spot_exponent": 12, "spot_cutoff": 45, "constant_attenuation": 0.5, "linear_attenuation": 0.25,
      "quadratic_attenuation": 0.125})");
  const Result<lighting::Light> l = parse_light(light, "/lights/0", true);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_EQ(l->ambient, glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
  EXPECT_EQ(l->diffuse, glm::vec4(-1, 0, 1, 1));
  EXPECT_EQ(l->position, glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(l->spot_direction, glm::vec3(0, -1, 0));
  EXPECT_EQ(l->spot_exponent, 12.0f);
  EXPECT_EQ(l->spot_cutoff, 45.0f);
  EXPECT_EQ(l->constant_attenuation, 0.5f);
  EXPECT_EQ(l->linear_attenuation, 0.25f);
  EXPECT_EQ(l->quadratic_attenuation, 0.125f);
  const Result<lighting::LightModel> model = parse_light_model(
      json::parse(
          R"({"ambient": [0, 0, 0, 1], "local_viewer": true, "two_side": true, "separate_specular": true})"),
      "/light_model");
  ASSERT_TRUE(model.ok());
  EXPECT_TRUE(model->local_viewer);
  EXPECT_TRUE(model->two_side);
  EXPECT_EQ(model->color_control, lighting::ColorControl::kSeparateSpecular);
  const Result<lighting::ColorMaterial> cm =
      parse_color_material(json::parse(R"({"enabled": true, "face": "back", "mode": "specular"})"), "/cm");
  ASSERT_TRUE(cm.ok());
  EXPECT_EQ(cm->faces, lighting::Faces::kBack);
  EXPECT_EQ(cm->mode, lighting::ColorMaterialMode::kSpecular);
}

std::string light_error(const char* text, ExtraKeys extra = {}) {
  const Result<lighting::Light> l = parse_light(json::parse(text), "/lights/2", false, extra);
  return l.ok() ? "ok" : l.error().message;
}

TEST(LightingJson, ErrorsNameThePathTheObjectAndTheProblem) {
  EXPECT_EQ(light_error(R"({"name": "head lamp", "spot_cutoff": 95})"),
            "/lights/2 (\"head lamp\"): spot_cutoff is 95, must be in [0, 90] or exactly 180");
  EXPECT_EQ(light_error(R"({"spot_exponent": 200})"), "/lights/2: spot_exponent is 200, must be in [0, 128]");
  EXPECT_EQ(light_error(R"({"diffuse": [1, 1, 1]})"),
            "/lights/2/diffuse: expected an array of 4 numbers, got an array of 3");
  EXPECT_EQ(light_error(R"({"diffuse": [1, "x", 1, 1]})"),
            "/lights/2/diffuse/1: expected a number, got string");
  EXPECT_EQ(light_error(R"({"spot_cutoff": "wide"})"),
            "/lights/2/spot_cutoff: expected a number, got string");
  EXPECT_EQ(light_error(R"({"linear_attenuation": 1e39})"),
            "/lights/2: linear_attenuation is not finite (inf)");
  EXPECT_NE(light_error(R"({"difuse": [1, 1, 1, 1]})").find("/lights/2: unknown key \"difuse\""),
            std::string::npos);
  EXPECT_EQ(light_error(R"([1, 2])"), "/lights/2: expected an object, got array");
  EXPECT_EQ(light_error(R"({"name": 3})"), "/lights/2/name: expected a string, got number");
  // Keys the scene format adds are accepted when listed.
  EXPECT_EQ(light_error(R"({"attach": "head"})", {"attach"}), "ok");

  const Result<lighting::MaterialFace> m =
      parse_material_face(json::parse(R"({"name": "brass", "shininess": -2})"), "/materials/3/front");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, "/materials/3/front (\"brass\"): shininess is -2, must be in [0, 128]");
  const Result<lighting::LightModel> model =
      parse_light_model(json::parse(R"({"two_side": 1})"), "/light_model");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().message, "/light_model/two_side: expected true or false, got number");
  const Result<lighting::ColorMaterial> cm = parse_color_material(json::parse(R"({"mode": "shiny"})"), "/cm");
  ASSERT_FALSE(cm.ok());
  EXPECT_NE(cm.error().message.find("/cm/mode: expected"), std::string::npos);
}

}  // namespace
}  // namespace gazelight::scene
