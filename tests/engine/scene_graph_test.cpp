// Scene-graph maths (animation from t, parents, light attachment) and bad scene-graph input.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/scene_graph.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace gazelight::engine {
namespace {

constexpr float kEps = 1e-4f;

// Two named boxes and one spot light, plus the caller's "scene_graph" section.
std::string scene_text(const std::string& graph) {
  return R"({"camera": {"position": [0, 0, 10], "target": [0, 0, 0]},
  "lights": [{"position": [0, 0, 0, 1], "spot_direction": [0, 0, -1], "spot_cutoff": 30, "diffuse": [1, 1, 1, 1]}],
  "objects": [{"name": "a", "primitive": {"type": "box"}, "transform": {"translate": [1, 0, 0]}},
              {"name": "b", "primitive": {"type": "box"}, "transform": {"translate": [0, 2, 0]}}],
  "scene_graph": )" +
         graph + "}";
}

Result<std::unique_ptr<FrameLoop>> make(const std::string& graph) {
  const std::string text = scene_text(graph);
  Result<scene::Scene> scene = scene::parse_scene(text, "test.json");
  if (!scene.ok()) return scene.error();
  Result<scene::SceneGraphDesc> desc = scene::parse_scene_graph(text, "test.json");
  if (!desc.ok()) return desc.error();
  return FrameLoop::create(std::move(scene.value()), desc.value());
}

glm::vec3 origin_of(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

TEST(Animation, OrbitPositionIsAFunctionOfTimeOnly) {
  scene::OrbitAnimation orbit{glm::vec3(1, 0, 2), 3.0f, 8.0f, 5.0f, 90.0f};
  const glm::mat4 quarter = animated_local_matrix(glm::mat4(1.0f), orbit, std::nullopt, 2.0);
  // angle = 90 + 360·2/8 = 180°: centre + (−r, h, 0).
  EXPECT_NEAR(origin_of(quarter).x, -2.0f, kEps);
  EXPECT_NEAR(origin_of(quarter).y, 5.0f, kEps);
  EXPECT_NEAR(origin_of(quarter).z, 2.0f, kEps);
  // Many periods later the same place: nothing accumulates.
  const glm::mat4 later = animated_local_matrix(glm::mat4(1.0f), orbit, std::nullopt, 2.0 + 8.0 * 1000);
  EXPECT_NEAR(glm::distance(origin_of(later), origin_of(quarter)), 0.0f, 1e-3f);
}

TEST(Animation, NegativeOrbitPeriodFliesClockwise) {
  scene::OrbitAnimation orbit{glm::vec3(0.0f), 2.0f, -8.0f, 0.0f, 0.0f};
  // angle = 0 − 360·2/8 = −90°: (r·cos, 0, −r·sin) = (0, 0, +2), a quarter turn clockwise from +x.
  const glm::mat4 m = animated_local_matrix(glm::mat4(1.0f), orbit, std::nullopt, 2.0);
  EXPECT_NEAR(glm::distance(origin_of(m), glm::vec3(0, 0, 2)), 0.0f, kEps);
}

TEST(Animation, SpinRotatesInPlaceAboutTheNodesOwnAxis) {
  scene::SpinAnimation spin{glm::vec3(0, 2, 0), 4.0f, 0.0f};
  const glm::mat4 base = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
  const glm::mat4 m = animated_local_matrix(base, std::nullopt, spin, 1.0);  // 90° about +y
  EXPECT_NEAR(glm::distance(origin_of(m), glm::vec3(1, 0, 0)), 0.0f, kEps);
  const glm::vec3 x_axis(m * glm::vec4(1, 0, 0, 0));
  EXPECT_NEAR(glm::distance(x_axis, glm::vec3(0, 0, -1)), 0.0f, kEps);
}

TEST(Animation, SwingOscillatesAboutTheNodesAxisAndComesBack) {
  scene::SwingAnimation swing{glm::vec3(0, 1, 0), 30.0f, 4.0f, 0.0f};
  const glm::vec3 forward(0, 0, -1);
  auto yaw_deg = [&](double t) {
    const glm::vec3 d(animated_local_matrix(glm::mat4(1.0f), std::nullopt, std::nullopt, t, swing) *
                      glm::vec4(forward, 0.0f));
    return glm::degrees(std::atan2(-d.x, -d.z));  // rotation about +y, counter-clockwise from above
  };
  EXPECT_NEAR(yaw_deg(0.0), 0.0f, 1e-3f);
  EXPECT_NEAR(yaw_deg(1.0), 30.0f, 1e-3f);   // a quarter period: +amplitude
  EXPECT_NEAR(yaw_deg(3.0), -30.0f, 1e-3f);  // three quarters: −amplitude
  EXPECT_NEAR(yaw_deg(4.0 * 1000 + 1.0), 30.0f, 1e-2f);
}

TEST(SceneGraph, ChildFollowsParentAnimation) {
  auto loop = make(R"({"nodes": [{"name": "pivot", "transform": {"translate": [0, 0, -5]},
                                   "spin": {"axis": [0, 1, 0], "period": 4}},
                                  {"name": "a", "parent": "pivot"}, {"name": "b", "parent": "a"}]})");
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  FrameLoop& l = *loop.value();
  l.update(1.0);  // pivot turned 90° about y: a's (1,0,0) → (0,0,−1), then b's (0,2,0) on top.
  const SceneGraph& g = l.graph();
  EXPECT_NEAR(glm::distance(origin_of(g.world(0)), glm::vec3(0, 0, -6)), 0.0f, kEps);
  EXPECT_NEAR(glm::distance(origin_of(g.world(1)), glm::vec3(0, 2, -6)), 0.0f, kEps);
  l.update(0.0);
  EXPECT_NEAR(glm::distance(origin_of(g.world(1)), glm::vec3(1, 2, -5)), 0.0f, kEps);
}

TEST(Attachment, LightOnANodeMovesWithIt) {
  auto loop = make(R"({"nodes": [{"name": "b", "transform": {}}],
                      "lights": [{"light": 0, "parent": "b"}]})");
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  const glm::vec4 p = loop.value()->light_world_position(0, glm::mat4(1.0f));
  EXPECT_NEAR(glm::distance(glm::vec3(p), glm::vec3(0, 2, 0)), 0.0f, kEps);
  EXPECT_EQ(p.w, 1.0f);
}

TEST(Attachment, HeadLightFollowsTheCamera) {
  auto loop = make(R"({"lights": [{"light": 0, "parent": "head"}]})");
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  hmd::Camera camera;
  camera.position = glm::vec3(3, 4, 5);
  camera.orientation = hmd::look_at_orientation(camera.position, glm::vec3(3, 4, 0), glm::vec3(0, 1, 0));
  const glm::mat4 camera_world = glm::inverse(camera.view_matrix());
  EXPECT_NEAR(glm::distance(glm::vec3(loop.value()->light_world_position(0, camera_world)), camera.position),
              0.0f, kEps);
  EXPECT_NEAR(glm::distance(loop.value()->light_world_direction(0, camera_world), camera.direction()), 0.0f,
              kEps);
}

TEST(Controllers, BeamIntensityIsRecomputedNotCompounded) {
  auto loop =
      make(R"({"lights": [{"light": 0, "controller": {"type": "beam", "c0": 2, "c1": 0, "c2": 0}}]})");
  ASSERT_TRUE(loop.ok()) << loop.error().message;
  raster::ColorBuffer color(8, 8, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(8, 8);
  hmd::Camera camera;
  camera.position = glm::vec3(0, 0, 10);
  for (int i = 0; i < 3; ++i) {
    loop.value()->render_eye(camera, {color.view(), depth.view()}, {0, 0, 8, 8});
    EXPECT_FLOAT_EQ(loop.value()->light_intensity(0), 2.0f);
  }
  loop.value()->set_view_dependent(false);
  loop.value()->render_eye(camera, {color.view(), depth.view()}, {0, 0, 8, 8});
  EXPECT_FLOAT_EQ(loop.value()->light_intensity(0), 1.0f);
}

void expect_error(const std::string& graph, const std::string& fragment) {
  auto loop = make(graph);
  ASSERT_FALSE(loop.ok()) << graph;
  EXPECT_NE(loop.error().message.find("test.json"), std::string::npos) << loop.error().message;
  EXPECT_NE(loop.error().message.find(fragment), std::string::npos) << loop.error().message;
}

TEST(BadInput, UnknownParent) {
  expect_error(R"({"nodes": [{"name": "a", "parent": "nowhere"}]})",
               "/scene_graph/nodes/0/parent: unknown node \"nowhere\"");
}

TEST(BadInput, CycleOfParents) {
  expect_error(R"({"nodes": [{"name": "a", "parent": "b"}, {"name": "b", "parent": "a"}]})", "form a cycle");
  expect_error(R"({"nodes": [{"name": "a", "parent": "a"}]})", "form a cycle");
}

TEST(BadInput, NodeDefinedTwiceOrReserved) {
  expect_error(R"({"nodes": [{"name": "g"}, {"name": "g"}]})", "defined twice");
  expect_error(R"({"nodes": [{"name": "head"}]})", "reserved");
}

TEST(BadInput, LightAndObjectReferences) {
  expect_error(R"({"lights": [{"light": 3}]})", "/scene_graph/lights/0/light");
  expect_error(R"({"lights": [{"light": 0, "parent": "ghost"}]})", "unknown node \"ghost\"");
  expect_error(R"({"lights": [{"light": 0, "controller": {"type": "laser"}}]})",
               "expected \"gaze\" or \"beam\"");
  expect_error(R"({"luminous": [{"object": "a"}]})", "not a flat rectangle");
  expect_error(R"({"beams": [{"object": "zz", "light": 0}]})", "no object named \"zz\"");
  expect_error(R"({"nodes": [{"name": "a", "colour": 1}]})", "/scene_graph/nodes/0");
  expect_error(R"({"nodes": [{"name": "a", "swing": {"axis": [0, 0, 0]}}]})",
               "/scene_graph/nodes/0/swing/axis");
  expect_error(R"({"nodes": [{"name": "a", "orbit": {"period": 0}}]})", "/scene_graph/nodes/0/orbit/period");
}

TEST(BadInput, Flares) {
  expect_error(R"({"flares": [{"light": 2}]})", "/scene_graph/flares/0/light: no light 2");
  expect_error(R"({"flares": [{"light": 0, "core_deg": 40, "radius_deg": 30}]})",
               "/scene_graph/flares/0/core_deg: must be smaller than radius_deg");
  expect_error(R"({"flares": [{"light": 0, "radius_deg": 95}]})", "/scene_graph/flares/0/radius_deg");
  expect_error(R"({"flares": [{"light": 0, "size": 3}]})", "/scene_graph/flares/0");
  expect_error(R"({"flares": [{}]})", "/scene_graph/flares/0");
}

TEST(BadInput, FlareOnADirectionalLight) {
  const std::string text = R"({"camera": {"position": [0, 0, 10], "target": [0, 0, 0]},
    "lights": [{"position": [0, 1, 0, 0]}], "objects": [{"primitive": {"type": "box"}}],
    "scene_graph": {"flares": [{"light": 0}]}})";
  Result<scene::Scene> scene = scene::parse_scene(text, "test.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  Result<scene::SceneGraphDesc> desc = scene::parse_scene_graph(text, "test.json");
  ASSERT_TRUE(desc.ok()) << desc.error().message;
  auto loop = FrameLoop::create(std::move(scene.value()), desc.value());
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error().message.find("test.json: /scene_graph/flares/0/light: light 0 is directional"),
            std::string::npos)
      << loop.error().message;
}

}  // namespace
}  // namespace gazelight::engine
