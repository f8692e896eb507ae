// Unit tests of the lighting engine: each GL feature against values computed by hand from the
// equations (docs/lighting.md), on both paths; validation errors; the batch API's contract; and the
// fixed path against the float path across the fixed path's whole documented input range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/lighting/batch.hpp"
#include "gazelight/lighting/fixed_format.hpp"
#include "gazelight/lighting/validation.hpp"
#include "lighting_spec_test_support.hpp"

namespace gazelight::lighting {
namespace {

constexpr float kFloatTolerance = 2e-6f;
// The contract is 2/255; on these simple cases the fixed path is far closer, so a regression shows.
constexpr float kFixedTolerance = 1e-4f;

struct Lit {
  glm::vec4 primary;
  glm::vec3 secondary;
};

struct VertexInput {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  bool back_facing = false;
  glm::vec4 color{1.0f};
};

Lit light_one(const SurfaceState& surface, const std::vector<Light>& lights, Path path, const VertexInput& v,
              const NormalTransform& normals = {}) {
  PreparedLighting prepared;
  const Status status = prepared.prepare(surface, lights);
  EXPECT_TRUE(status.ok()) << status.error().message;
  float x = v.position.x, y = v.position.y, z = v.position.z, nx = v.normal.x, ny = v.normal.y,
        nz = v.normal.z;
  float r = v.color.r, g = v.color.g, b = v.color.b, a = v.color.a;
  const uint8_t back = v.back_facing ? 1 : 0;
  float out[7] = {-1, -1, -1, -1, -1, -1, -1};
  const VertexBatch in{{&x, 1}, {&y, 1}, {&z, 1}, {&nx, 1}, {&ny, 1},  {&nz, 1},
                       {&r, 1}, {&g, 1}, {&b, 1}, {&a, 1},  {&back, 1}};
  const LitBatch lit{{&out[0], 1}, {&out[1], 1}, {&out[2], 1}, {&out[3], 1},
                     {&out[4], 1}, {&out[5], 1}, {&out[6], 1}};
  EXPECT_TRUE(light_vertices(prepared, path, normals, in, lit));
  return {{out[0], out[1], out[2], out[3]}, {out[4], out[5], out[6]}};
}

// Checks every path against the expected primary (and secondary) colour.
void expect_lit(const SurfaceState& surface, const std::vector<Light>& lights, const VertexInput& v,
                const glm::vec4& primary, const glm::vec3& secondary = glm::vec3(0.0f),
                const NormalTransform& normals = {}) {
  for (const Path path : {Path::kFloat, Path::kFloatScalar, Path::kFixed}) {
    const float tolerance = path == Path::kFixed ? kFixedTolerance : kFloatTolerance;
    const Lit lit = light_one(surface, lights, path, v, normals);
    const char* name = path == Path::kFloat ? "float" : path == Path::kFloatScalar ? "float scalar" : "fixed";
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(lit.primary[c], primary[c], tolerance) << name << " primary channel " << c;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(lit.secondary[c], secondary[c], tolerance) << name << " secondary channel " << c;
    }
  }
}

Light directional(glm::vec3 towards, glm::vec4 diffuse, glm::vec4 specular = glm::vec4(0, 0, 0, 1)) {
  Light l;
  l.position = glm::vec4(towards, 0.0f);
  l.diffuse = diffuse;
  l.specular = specular;
  return l;
}

SurfaceState no_ambient() {
  SurfaceState s;
  s.model.ambient = glm::vec4(0, 0, 0, 1);
  return s;
}

TEST(LightingDefaults, AreGLs) {
  const Light light0 = Light::gl_default(true), light1 = Light::gl_default(false);
  EXPECT_EQ(light0.diffuse, glm::vec4(1.0f));
  EXPECT_EQ(light0.specular, glm::vec4(1.0f));
  EXPECT_EQ(light1.diffuse, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(light1.specular, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(light0.ambient, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(light0.position, glm::vec4(0, 0, 1, 0));
  EXPECT_EQ(light0.spot_direction, glm::vec3(0, 0, -1));
  EXPECT_EQ(light0.spot_exponent, 0.0f);
  EXPECT_EQ(light0.spot_cutoff, 180.0f);
  EXPECT_EQ(light0.constant_attenuation, 1.0f);
  EXPECT_EQ(light0.linear_attenuation, 0.0f);
  EXPECT_EQ(light0.quadratic_attenuation, 0.0f);
  const MaterialFace m;
  EXPECT_EQ(m.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_EQ(m.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
  EXPECT_EQ(m.specular, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(m.emission, glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(m.shininess, 0.0f);
  const LightModel model;
  EXPECT_EQ(model.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_FALSE(model.local_viewer);
  EXPECT_FALSE(model.two_side);
  EXPECT_EQ(model.color_control, ColorControl::kSingleColor);
}

TEST(Lighting, EmissionPlusGlobalAmbientWithoutLights) {
  SurfaceState s;
  s.material.front.emission = {0.1f, 0.2f, 0.3f, 1};
  s.material.front.ambient = {0.5f, 1.0f, 0.25f, 1};
  s.model.ambient = {0.4f, 0.2f, 0.8f, 1};
  // e + a_cm·a_cs; alpha is the diffuse alpha (0.8 material default has alpha 1).
  expect_lit(s, {}, {}, {0.1f + 0.5f * 0.4f, 0.2f + 1.0f * 0.2f, 0.3f + 0.25f * 0.8f, 1.0f});
}

TEST(Lighting, DiffuseFollowsCosineOfTheAngle) {
  const SurfaceState s = no_ambient();
  // Light from 60° off the normal: n·L = cos 60° = 0.5, times the default diffuse 0.8.
  const float angle = 60.0f * std::numbers::pi_v<float> / 180.0f;
  const Light l = directional({std::sin(angle), 0.0f, std::cos(angle)}, glm::vec4(1.0f));
  expect_lit(s, {l}, {}, {0.4f, 0.4f, 0.4f, 1.0f});
  // From behind: nothing (and no specular on the unlit side even with a specular light).
  const Light behind = directional({0, 0, -1}, glm::vec4(1.0f), glm::vec4(1.0f));
  SurfaceState shiny = s;
  shiny.material.front.specular = glm::vec4(1.0f);
  expect_lit(shiny, {behind}, {}, {0, 0, 0, 1});
}

TEST(Lighting, SpecularHalfVectorInfiniteAndLocalViewer) {
  SurfaceState s = no_ambient();
  s.material.front.diffuse = {0, 0, 0, 1};
  s.material.front.specular = {1, 0.5f, 0.25f, 1};
  s.material.front.shininess = 10.0f;
  const Light l = directional({1, 0, 1}, glm::vec4(0, 0, 0, 1), glm::vec4(1.0f));  // 45° from the normal
  // Infinite viewer: h = unit(L + (0,0,1)) is 22.5° from the normal.
  const float infinite = std::pow(std::cos(std::numbers::pi_v<float> / 8.0f), 10.0f);
  expect_lit(s, {l}, {{2, 0, -2}, {0, 0, 1}}, {infinite, 0.5f * infinite, 0.25f * infinite, 1});
  // Local viewer at (2,0,−2): the eye direction mirrors L about the normal, so h = n.
  s.model.local_viewer = true;
  expect_lit(s, {l}, {{2, 0, -2}, {0, 0, 1}}, {1, 0.5f, 0.25f, 1});
  // Shininess 0: the specular factor is 1 wherever n·L > 0 (0^0 = 1), Mesa's bug notwithstanding.
  s.material.front.shininess = 0.0f;
  Light positional = l;
  positional.position = {3, 0, 1, 1};
  positional.linear_attenuation = 1.0f;  // the combination Mesa gets wrong; d = √10
  const float att = 1.0f / (1.0f + std::sqrt(10.0f));
  expect_lit(s, {positional}, {{0, 0, 0}, {0, 0, 1}}, {att, 0.5f * att, 0.25f * att, 1});
}

TEST(Lighting, AttenuationOfPositionalLights) {
  const SurfaceState s = no_ambient();
  Light l = Light::gl_default(true);
  l.position = {0, 0, 4, 2};  // w ≠ 1: the light is at xyz/w = (0, 0, 2)
  l.constant_attenuation = 1.0f;
  l.linear_attenuation = 0.5f;
  l.quadratic_attenuation = 0.25f;
  // d = 2: att = 1/(1 + 1 + 1); diffuse 0.8·1·att (specular material is black).
  expect_lit(s, {l}, {}, {0.8f / 3, 0.8f / 3, 0.8f / 3, 1});
  // Directional lights ignore attenuation.
  l.position = {0, 0, 1, 0};
  expect_lit(s, {l}, {}, {0.8f, 0.8f, 0.8f, 1});
}

TEST(Lighting, SpotConeExponentAndCutoff) {
  const SurfaceState s = no_ambient();
  Light spot = Light::gl_default(true);
  spot.position = {0, 0, 2, 1};
  spot.spot_direction = {0, 0, -3};  // not unit: GL uses its direction only
  spot.spot_cutoff = 30.0f;
  spot.spot_exponent = 2.0f;
  // On the axis: spot = 1, n·L = 1.
  expect_lit(s, {spot}, {}, {0.8f, 0.8f, 0.8f, 1});
  // At (1, 0, 0): 26.6° off the axis, inside; spot = cos² = 0.8, n·L = 2/√5.
  const float cos_angle = 2.0f / std::sqrt(5.0f);
  const float inside = 0.8f * cos_angle * cos_angle * cos_angle;
  expect_lit(s, {spot}, {{1, 0, 0}, {0, 0, 1}}, {inside, inside, inside, 1});
  // At (2, 0, 0): 45°, outside the cone, nothing, not even ambient.
  Light with_ambient = spot;
  with_ambient.ambient = {1, 1, 1, 1};
  expect_lit(s, {with_ambient}, {{2, 0, 0}, {0, 0, 1}}, {0, 0, 0, 1});
  // Exponent 0: a hard-edged cone, 1 everywhere inside.
  spot.spot_exponent = 0.0f;
  expect_lit(s, {spot}, {{1, 0, 0}, {0, 0, 1}}, {0.8f * cos_angle, 0.8f * cos_angle, 0.8f * cos_angle, 1});
  // Cutoff 180: no spot term at all, even pointing away with a large exponent.
  spot.spot_cutoff = 180.0f;
  spot.spot_exponent = 128.0f;
  spot.spot_direction = {0, 0, 1};
  expect_lit(s, {spot}, {{1, 0, 0}, {0, 0, 1}}, {0.8f * cos_angle, 0.8f * cos_angle, 0.8f * cos_angle, 1});
}

TEST(Lighting, VertexExactlyOnTheConeIsOutsideAsInMesa) {
  const SurfaceState s = no_ambient();
  Light spot = Light::gl_default(true);
  spot.position = {0, 0, 0, 1};
  spot.spot_cutoff = 90.0f;  // the cone is the plane z = 0
  Light cutoff0 = spot;
  cutoff0.position = {0, 0, 4, 1};
  cutoff0.spot_cutoff = 0.0f;  // the cone is the axis itself
  for (const float exponent : {0.0f, 5.0f}) {
    spot.spot_exponent = exponent;
    cutoff0.spot_exponent = exponent;
    expect_lit(s, {spot}, {{1, 0, 0}, {-1, 0, 0}}, {0, 0, 0, 1});
    expect_lit(s, {cutoff0}, {{0, 0, 0}, {0, 0, 1}}, {0, 0, 0, 1});
  }
  // Just inside the 90° cone the light is on (n faces the light).
  spot.spot_exponent = 0.0f;
  const float n_dot_l = 1.0f / std::sqrt(1.0f + 0.01f * 0.01f);
  expect_lit(s, {spot}, {{-1, 0, -0.01f}, {1, 0, 0}}, {0.8f * n_dot_l, 0.8f * n_dot_l, 0.8f * n_dot_l, 1});
}

TEST(Lighting, SpotConeAppliesToDirectionalLightsToo) {
  const SurfaceState s = no_ambient();
  Light l = Light::gl_default(true);  // from +z: light → vertex is (0, 0, −1)
  l.spot_cutoff = 10.0f;
  l.spot_direction = {0, 0, -1};
  expect_lit(s, {l}, {}, {0.8f, 0.8f, 0.8f, 1});
  l.spot_direction = {1, 0, 0};
  expect_lit(s, {l}, {}, {0, 0, 0, 1});
}

TEST(Lighting, NegativeLightsSubtractAndClampingHappensOnceAtTheEnd) {
  const SurfaceState s = no_ambient();
  const Light bright = directional({0, 0, 1}, {2, 2, 2, 1});
  const Light dark = directional({0, 0, 1}, {-1.5f, -1.0f, -3.0f, 1});
  // 0.8·2 − 0.8·1.5 = 0.4: clamping the first light to 1 before the sum would give 0.
  expect_lit(s, {bright, dark}, {}, {0.4f, 0.8f, 0.0f, 1});
  // A negative ambient light subtracts from the global ambient term.
  SurfaceState with_ambient;
  Light negative_ambient = Light::gl_default(false);
  negative_ambient.ambient = {-0.1f, -0.2f, 0.0f, 1};
  // a_cm·(a_cs + a_cl) = 0.2·(0.2 − 0.1), 0.2·(0.2 − 0.2), 0.2·0.2
  expect_lit(with_ambient, {negative_ambient}, {}, {0.02f, 0.0f, 0.04f, 1});
}

TEST(Lighting, TwoSidedUsesTheBackMaterialAndTheNegatedNormal) {
  SurfaceState s = no_ambient();
  s.material.back.diffuse = {0.1f, 0.5f, 0.9f, 0.25f};
  const Light l = directional({0, 0, 1}, glm::vec4(1.0f));
  const VertexInput away{{0, 0, 0}, {0, 0, -1}, true};
  // One-sided: back faces are lit as front faces (front material, normal as given): unlit here.
  expect_lit(s, {l}, away, {0, 0, 0, 1});
  s.model.two_side = true;
  expect_lit(s, {l}, away, {0.1f, 0.5f, 0.9f, 0.25f});
  VertexInput front = away;
  front.back_facing = false;
  expect_lit(s, {l}, front, {0, 0, 0, 1});
}

TEST(Lighting, SeparateSpecularGoesToTheSecondaryColour) {
  SurfaceState s = no_ambient();
  s.material.front.specular = {0.5f, 0.25f, 1.0f, 1};
  const Light l = directional({0, 0, 1}, glm::vec4(1.0f), glm::vec4(1.0f));
  // n = h: specular = s_cm.
  expect_lit(s, {l}, {}, {1.0f, 1.0f, 1.0f, 1}, {0, 0, 0});  // 0.8 + specular, clamped
  s.model.color_control = ColorControl::kSeparateSpecular;
  expect_lit(s, {l}, {}, {0.8f, 0.8f, 0.8f, 1}, {0.5f, 0.25f, 1.0f});
}

TEST(Lighting, ColourMaterialReplacesTheTrackedTerms) {
  SurfaceState s;
  s.model.ambient = {0.5f, 0.5f, 0.5f, 1};
  s.material.front.specular = {0.5f, 0.5f, 0.5f, 1};
  s.color_material.enabled = true;
  const Light l = directional({0, 0, 1}, {0.5f, 0.5f, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1});
  const VertexInput v{{0, 0, 0}, {0, 0, 1}, false, {0.2f, 0.4f, 0.6f, 0.3f}};
  const glm::vec3 c(v.color);
  // Without tracking: 0.2·0.5 + 0.8·0.5 + 0.5·0.5.
  const glm::vec3 ambient(0.1f), diffuse(0.4f), specular(0.25f);
  struct Case {
    ColorMaterialMode mode;
    glm::vec4 expected;
  } cases[] = {
      {ColorMaterialMode::kAmbient, glm::vec4(c * 0.5f + diffuse + specular, 1.0f)},
      {ColorMaterialMode::kDiffuse, glm::vec4(ambient + c * 0.5f + specular, 0.3f)},
      {ColorMaterialMode::kSpecular, glm::vec4(ambient + diffuse + c * 0.5f, 1.0f)},
      {ColorMaterialMode::kEmission, glm::vec4(glm::min(c + ambient + diffuse + specular, 1.0f), 1.0f)},
      {ColorMaterialMode::kAmbientAndDiffuse, glm::vec4(c * 0.5f + c * 0.5f + specular, 0.3f)},
  };
  for (const Case& test_case : cases) {
    SCOPED_TRACE(static_cast<int>(test_case.mode));
    s.color_material.mode = test_case.mode;
    expect_lit(s, {l}, v, test_case.expected);
  }
  // Tracking the front only leaves the back material alone (two-sided, back-facing vertex).
  s.color_material.mode = ColorMaterialMode::kDiffuse;
  s.color_material.faces = Faces::kFront;
  s.model.two_side = true;
  s.material.back.specular = {0, 0, 0, 1};
  const VertexInput back{{0, 0, 0}, {0, 0, -1}, true, v.color};
  expect_lit(s, {l}, back, glm::vec4(ambient + diffuse, 1.0f));
  s.color_material.faces = Faces::kBack;
  expect_lit(s, {l}, back, glm::vec4(ambient + c * 0.5f, 0.3f));
}

TEST(Lighting, NormalTransformAsIsRescaleAndNormalize) {
  const SurfaceState s = no_ambient();
  const Light l = directional({0, 0, 1}, glm::vec4(1.0f));
  const glm::mat4 scale2 = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  // The inverse transpose of 2·I halves the normal: GL uses it as is, so the diffuse term halves.
  expect_lit(s, {l}, {}, {0.4f, 0.4f, 0.4f, 1}, {},
             NormalTransform::from_modelview(scale2, NormalMode::kAsIs));
  expect_lit(s, {l}, {}, {0.8f, 0.8f, 0.8f, 1}, {},
             NormalTransform::from_modelview(scale2, NormalMode::kRescale));
  expect_lit(s, {l}, {}, {0.8f, 0.8f, 0.8f, 1}, {},
             NormalTransform::from_modelview(scale2, NormalMode::kNormalize));
  // Non-uniform scale (2, 1, 1): normal (1, 0, 1)/√2 becomes ∝ (0.5, 0, 1), so n·L = 1/√1.25.
  const glm::mat4 stretch = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 1.0f));
  const float n_dot_l = 1.0f / std::sqrt(1.25f);
  expect_lit(s, {l}, {{0, 0, 0}, glm::normalize(glm::vec3(1, 0, 1))},
             {0.8f * n_dot_l, 0.8f * n_dot_l, 0.8f * n_dot_l, 1}, {},
             NormalTransform::from_modelview(stretch, NormalMode::kNormalize));
  // Rotation: the normal turns with the model.
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), std::numbers::pi_v<float> / 2, glm::vec3(0, 1, 0));
  expect_lit(s, {l}, {{0, 0, 0}, {-1, 0, 0}}, {0.8f, 0.8f, 0.8f, 1}, {},
             NormalTransform::from_modelview(turn, NormalMode::kAsIs));
}

TEST(Lighting, LightToEyeTransformsPositionAndSpotDirection) {
  Light l;
  l.position = {0, 0, 0, 1};
  l.spot_direction = {0, 0, -1};
  const glm::mat4 translate = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  const Light moved = light_to_eye(l, translate);
  EXPECT_EQ(moved.position, glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(moved.spot_direction, glm::vec3(0, 0, -1));  // directions ignore translation
  Light sun;
  sun.position = {0, 0, 1, 0};
  const glm::mat4 turn = glm::rotate(translate, std::numbers::pi_v<float> / 2, glm::vec3(0, 1, 0));
  const Light turned = light_to_eye(sun, turn);
  EXPECT_NEAR(turned.position.x, 1.0f, 1e-6f);
  EXPECT_NEAR(turned.position.z, 0.0f, 1e-6f);
  EXPECT_EQ(turned.position.w, 0.0f);  // still directional
  const Light turned_spot = light_to_eye(l, turn);
  EXPECT_NEAR(turned_spot.spot_direction.x, -1.0f, 1e-6f);
  EXPECT_NEAR(turned_spot.spot_direction.z, 0.0f, 1e-6f);
}

TEST(Lighting, DegenerateInputsGiveFiniteColours) {
  SurfaceState s;
  s.model.local_viewer = true;
  s.material.front.specular = glm::vec4(1.0f);
  Light at_vertex = Light::gl_default(true);
  at_vertex.position = {1, 2, 3, 1};
  at_vertex.ambient = {0.5f, 0.5f, 0.5f, 1};
  // The vertex is at the light: no direction (only the ambient term remains).
  expect_lit(s, {at_vertex}, {{1, 2, 3}, {0, 0, 1}}, {0.14f, 0.14f, 0.14f, 1});
  // A vertex at the eye with a local viewer, and a zero normal under NORMALIZE.
  NormalTransform normalize;
  normalize.normalize = true;
  expect_lit(s, {Light::gl_default(true)}, {{0, 0, 0}, {0, 0, 0}}, {0.04f, 0.04f, 0.04f, 1}, {}, normalize);
}

TEST(Lighting, NoCapOnTheNumberOfLights) {
  const SurfaceState s = no_ambient();
  const std::vector<Light> lights(100, directional({0, 0, 1}, {0.005f, 0.0025f, 0.01f, 1}));
  expect_lit(s, lights, {}, {0.4f, 0.2f, 0.8f, 1});
}

TEST(Lighting, BatchLightsEveryVertexAndChecksArrayLengths) {
  SurfaceState s;
  s.model.color_control = ColorControl::kSeparateSpecular;
  s.material.front.specular = glm::vec4(1.0f);
  PreparedLighting prepared;
  ASSERT_TRUE(prepared.prepare(s, std::vector<Light>{Light::gl_default(true)}).ok());
  const std::vector<float> x{0, 1, 2}, y{0, 0, 0}, z{-1, -1, -1}, nx{0, 1, 0}, ny{0, 0, 0}, nz{1, 0, -1};
  std::vector<float> r(3), g(3), b(3), a(3), sr(3), sg(3), sb(3);
  for (const Path path : {Path::kFloat, Path::kFloatScalar, Path::kFixed}) {
    ASSERT_TRUE(light_vertices(prepared, path, {}, {x, y, z, nx, ny, nz}, {r, g, b, a, sr, sg, sb}));
    // Vertex 0 faces the light, 1 is edge-on (n·L = 0), 2 faces away.
    EXPECT_NEAR(r[0], 0.84f, 1e-4f);
    EXPECT_NEAR(sr[0], 1.0f, 1e-4f);
    EXPECT_NEAR(r[1], 0.04f, 1e-4f);
    EXPECT_NEAR(sr[1], 0.0f, 1e-4f);
    EXPECT_NEAR(r[2], 0.04f, 1e-4f);
    // Secondary arrays are optional.
    EXPECT_TRUE(light_vertices(prepared, path, {}, {x, y, z, nx, ny, nz}, {r, g, b, a}));
  }
  // Mismatched lengths: refused, nothing written.
  std::vector<float> short_r(2, -1.0f);
  EXPECT_FALSE(light_vertices(prepared, Path::kFloat, {}, {x, y, z, nx, ny, nz}, {short_r, g, b, a}));
  EXPECT_EQ(short_r[0], -1.0f);
  const std::vector<float> short_z{-1, -1};
  EXPECT_FALSE(light_vertices(prepared, Path::kFixed, {}, {x, y, short_z, nx, ny, nz}, {r, g, b, a}));
  // Colour material needs the colour arrays.
  s.color_material.enabled = true;
  ASSERT_TRUE(prepared.prepare(s, {}).ok());
  EXPECT_FALSE(light_vertices(prepared, Path::kFloat, {}, {x, y, z, nx, ny, nz}, {r, g, b, a}));
}

TEST(LightingValidation, RejectsOutOfRangeParametersNamingThem) {
  const auto light_error = [](auto change) {
    Light l = Light::gl_default(true);
    l.position = {0, 0, 1, 1};
    change(l);
    const Status s = validate_light(l, "light 3 \"lamp\"");
    return s.ok() ? std::string("ok") : s.error().message;
  };
  EXPECT_EQ(light_error([](Light&) {}), "ok");
  EXPECT_EQ(light_error([](Light& l) { l.spot_cutoff = 90.0f; }), "ok");
  EXPECT_EQ(light_error([](Light& l) { l.spot_cutoff = 0.0f; }), "ok");
  EXPECT_EQ(light_error([](Light& l) { l.spot_exponent = 128.0f; }), "ok");
  EXPECT_EQ(light_error([](Light& l) { l.diffuse = {-2, -1, 0, 1}; }), "ok");  // negative lights are legal
  for (const float cutoff : {-1.0f, 90.5f, 179.0f, 181.0f}) {
    const std::string e = light_error([cutoff](Light& l) { l.spot_cutoff = cutoff; });
    EXPECT_NE(e.find("light 3 \"lamp\": spot_cutoff"), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 90] or exactly 180"), std::string::npos) << e;
  }
  for (const float exponent : {-0.5f, 128.5f}) {
    const std::string e = light_error([exponent](Light& l) { l.spot_exponent = exponent; });
    EXPECT_NE(e.find("light 3 \"lamp\": spot_exponent"), std::string::npos) << e;
    EXPECT_NE(e.find("[0, 128]"), std::string::npos) << e;
  }
  EXPECT_NE(light_error([](Light& l) { l.diffuse.g = NAN; }).find("diffuse has a non-finite"),
            std::string::npos);
  EXPECT_NE(light_error([](Light& l) { l.position.x = INFINITY; }).find("position has a non-finite"),
            std::string::npos);
  EXPECT_NE(light_error([](Light& l) { l.spot_cutoff = NAN; }).find("spot_cutoff is not finite"),
            std::string::npos);
  EXPECT_NE(light_error([](Light& l) { l.linear_attenuation = -1.0f; }).find("linear_attenuation is -1"),
            std::string::npos);
  EXPECT_NE(light_error([](Light& l) { l.constant_attenuation = 0.0f; }).find("all 0"), std::string::npos);
  EXPECT_NE(light_error([](Light& l) {
              l.position = {0, 0, 0, 0};
            }).find("needs a direction"),
            std::string::npos);

  MaterialFace m;
  EXPECT_TRUE(validate_material_face(m, "material brass").ok());
  for (const float shininess : {-1.0f, 129.0f, NAN}) {
    m.shininess = shininess;
    const Status s = validate_material_face(m, "material brass");
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().message.find("material brass: shininess"), std::string::npos) << s.error().message;
  }
  m = MaterialFace{};
  m.emission.b = INFINITY;
  EXPECT_NE(validate_material_face(m, "material brass").error().message.find("emission"), std::string::npos);
  LightModel model;
  model.ambient.r = NAN;
  EXPECT_FALSE(validate_light_model(model, "light model").ok());
}

TEST(LightingValidation, PrepareRejectsAndKeepsThePreviousState) {
  PreparedLighting prepared;
  ASSERT_TRUE(prepared.prepare({}, std::vector<Light>{Light::gl_default(true)}).ok());
  Light bad = Light::gl_default(false);
  bad.spot_cutoff = 100.0f;
  const Status s = prepared.prepare({}, std::vector<Light>{Light::gl_default(true), bad});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("light 1: spot_cutoff is 100"), std::string::npos) << s.error().message;
  EXPECT_EQ(prepared.light_count(), 1u);
  SurfaceState surface;
  surface.material.back.shininess = -3.0f;
  const Status m = prepared.prepare(surface, {});
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("material back: shininess is -3"), std::string::npos) << m.error().message;
}

// The fixed path against the float path (and both against the double model) over the fixed path's
// documented input range, at its extremes: positions to ±512, colours to ±16, attenuation up to 64,
// shininess and exponents to 128, normals of length 0.5 to 1.02 without NORMALIZE (any with it), up
// to 64 lights, negative lights.
TEST(LightingFixedPoint, StaysWithinTwoOver255OfFloatAcrossTheDocumentedRange) {
  std::mt19937 rng(7u);
  const auto uniform = [&rng](float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(rng);
  };
  const auto unit = [&] {
    glm::vec3 v;
    do v = {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    while (glm::length(v) < 0.1f || glm::length(v) > 1.0f);
    return glm::normalize(v);
  };
  const float range = fixed::kMaxPosition;
  double worst_fixed = 0.0, worst_float = 0.0;
  int vertices = 0;
  for (int config = 0; config < 400; ++config) {
    SurfaceState s;
    const float colour_scale = config % 4 == 0 ? fixed::kMaxColor : 1.0f;
    const auto colour = [&](float lo, float hi) {
      return glm::vec4(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(0, 1)) * colour_scale;
    };
    s.model.ambient = colour(0, 0.2f);
    s.model.local_viewer = config % 2 == 0;
    s.model.two_side = config % 3 == 0;
    s.model.color_control = config % 5 == 0 ? ColorControl::kSeparateSpecular : ColorControl::kSingleColor;
    for (MaterialFace* m : {&s.material.front, &s.material.back}) {
      m->ambient = colour(0, 1);
      m->diffuse = colour(0, 1);
      m->specular = colour(0, 1);
      m->emission = colour(0, 0.2f);
      m->shininess = config % 7 == 0 ? 128.0f : uniform(0, 128);
    }
    s.color_material.enabled = config % 6 == 1;
    // Positions near the range's edge, with lights near the vertices (so they matter).
    const float spread = config % 3 == 0 ? range * 0.45f : 20.0f;
    const glm::vec3 centre =
        glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * (range - spread * 2.2f);
    const int light_count = config % 8 == 0 ? 64 : 1 + config % 8;
    std::vector<Light> lights;
    for (int i = 0; i < light_count; ++i) {
      Light l = Light::gl_default(i == 0);
      const float sign = uniform(0, 1) < 0.25f ? -1.0f : 1.0f;
      const float share = 4.0f / static_cast<float>(light_count);  // keep the sum from saturating everywhere
      l.ambient = colour(0, 0.3f) * sign * share;
      l.diffuse = colour(0, 1) * sign * share;
      l.specular = colour(0, 1) * sign * share;
      if (i % 3 == 0) {
        l.position = glm::vec4(unit(), 0.0f);
      } else {
        l.position =
            glm::vec4(centre + glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * spread, 1.0f);
        // att ≤ 64 requires k0 ≥ 1/64 at d → 0.
        l.constant_attenuation = uniform(1.0f / 64.0f, 2.0f);
        l.linear_attenuation = uniform(0, 1) < 0.5f ? uniform(0, 2.0f / spread) : 0.0f;
        l.quadratic_attenuation = uniform(0, 1) < 0.5f ? uniform(0, 2.0f / (spread * spread)) : 0.0f;
      }
      if (i % 2 == 1) {
        l.spot_cutoff = uniform(5, 90);
        l.spot_exponent = i % 4 == 1 ? 128.0f : uniform(0, 128);
        l.spot_direction = glm::normalize(centre - glm::vec3(l.position) + unit() * spread);
      }
      lights.push_back(l);
    }
    PreparedLighting prepared;
    ASSERT_TRUE(prepared.prepare(s, lights).ok());
    const bool normalize = config % 2 == 1;
    constexpr int kVertices = 16;
    std::vector<float> x, y, z, nx, ny, nz, r, g, b, a;
    std::vector<uint8_t> back;
    for (int v = 0; v < kVertices; ++v) {
      const glm::vec3 p = centre + glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * spread;
      const glm::vec3 n =
          unit() * (normalize ? uniform(0.1f, 7.0f) : uniform(0.5f, fixed::kMaxEyeNormalLength));
      x.push_back(p.x), y.push_back(p.y), z.push_back(p.z);
      nx.push_back(n.x), ny.push_back(n.y), nz.push_back(n.z);
      r.push_back(uniform(0, 1)), g.push_back(uniform(0, 1)), b.push_back(uniform(0, 1)),
          a.push_back(uniform(0, 1));
      back.push_back(v % 2 ? 1 : 0);
    }
    NormalTransform normals;
    normals.normalize = normalize;
    std::vector<float> out[2][7];
    for (int path = 0; path < 2; ++path) {
      for (auto& channel : out[path]) channel.resize(kVertices);
      auto& o = out[path];
      ASSERT_TRUE(light_vertices(prepared, path == 0 ? Path::kFloat : Path::kFixed, normals,
                                 {x, y, z, nx, ny, nz, r, g, b, a, back},
                                 {o[0], o[1], o[2], o[3], o[4], o[5], o[6]}));
    }
    for (int v = 0; v < kVertices; ++v, ++vertices) {
      glm::dvec3 n(nx[v], ny[v], nz[v]);
      if (normalize) n = glm::normalize(n);
      const test::ReferenceResult ref =
          test::reference_light(s, lights, {x[v], y[v], z[v]}, n, {r[v], g[v], b[v], a[v]}, back[v] != 0);
      const double expected[7] = {ref.primary.r,   ref.primary.g,   ref.primary.b,  ref.primary.a,
                                  ref.secondary.r, ref.secondary.g, ref.secondary.b};
      for (int c = 0; c < 7; ++c) {
        const double fixed_error = std::abs(out[1][c][v] - out[0][c][v]);
        const double float_error = std::abs(out[0][c][v] - expected[c]);
        worst_fixed = std::max(worst_fixed, fixed_error);
        worst_float = std::max(worst_float, float_error);
        ASSERT_LE(fixed_error, 2.0 / 255)
            << "config " << config << " vertex " << v << " channel " << c << ": fixed " << out[1][c][v]
            << ", float " << out[0][c][v] << ", double model " << expected[c] << ", |n| "
            << glm::length(glm::vec3(nx[v], ny[v], nz[v]));
      }
    }
  }
  std::printf(
      "fixed-point range test: %d vertices; max |fixed − float| = %.3g (%.4f/255), "
      "max |float − double model| = %.3g\n",
      vertices, worst_fixed, worst_fixed * 255, worst_float);
  EXPECT_LE(worst_float, 1.0 / 255);
}

}  // namespace
}  // namespace gazelight::lighting
