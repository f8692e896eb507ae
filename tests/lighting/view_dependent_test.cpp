// The view-dependent controllers against hand-computed cases (docs/view-dependent-lighting.md).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/lighting/view_dependent.hpp"

namespace gazelight::lighting {
namespace {

ViewerCamera camera_at(const glm::vec3& position, const glm::vec3& direction, float fov_y_deg = 45.0f,
                       float aspect = 4.0f / 3.0f) {
  ViewerCamera c;
  c.position = position;
  c.direction = glm::normalize(direction);
  c.view = glm::lookAt(position, position + c.direction, glm::vec3(0.0f, 1.0f, 0.0f));
  c.projection = glm::perspective(glm::radians(fov_y_deg), aspect, 0.1f, 1000.0f);
  return c;
}

struct GazeCase {
  GazeLightKind kind;
  glm::vec3 position;
  glm::vec3 direction;
  float gain = 1.0f;
  float dsc_min = kDefaultDscMin;
};

std::pair<float, float> gaze(const ViewerCamera& camera, const GazeCase& light) {
  const GazeLightKind kinds[] = {light.kind};
  const float px[] = {light.position.x}, py[] = {light.position.y}, pz[] = {light.position.z};
  const float dx[] = {light.direction.x}, dy[] = {light.direction.y}, dz[] = {light.direction.z};
  const float gain[] = {light.gain}, dsc_min[] = {light.dsc_min};
  float factor[1] = {-1.0f}, intensity[1] = {-1.0f};
  evaluate_gaze_lights(camera, {kinds, px, py, pz, dx, dy, dz, gain, dsc_min}, {factor, intensity});
  return {factor[0], intensity[0]};
}

TEST(GazeFactor, DirectionalLightFacingTheViewerDoubles) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  // The light shines towards +z, i.e. into the viewer's eyes: -L.dir = view direction.
  const auto [factor, intensity] = gaze(camera, {GazeLightKind::kDirectional, {}, {0, 0, 1}});
  EXPECT_FLOAT_EQ(factor, 1.0f);
  EXPECT_FLOAT_EQ(intensity, 2.0f);
}

TEST(GazeFactor, DirectionalLightAt60DegreesIsCosine) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  const float angle = glm::radians(60.0f);
  const auto [factor, intensity] =
      gaze(camera, {GazeLightKind::kDirectional, {}, {std::sin(angle), 0, std::cos(angle)}, 3.0f});
  EXPECT_NEAR(factor, 0.5f, 1e-6f);
  EXPECT_NEAR(intensity, 2.5f, 1e-6f);
}

TEST(GazeFactor, DirectionalLightFromBehindGivesZero) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  EXPECT_FLOAT_EQ(gaze(camera, {GazeLightKind::kDirectional, {}, {0, 0, -1}}).first, 0.0f);
}

TEST(GazeFactor, PointLightExactlyOnTheAxisIsOne) {
  const ViewerCamera camera = camera_at({1, 2, 3}, {0, 0, -1});
  const auto [factor, intensity] = gaze(camera, {GazeLightKind::kPoint, {1, 2, -7}, {}});
  EXPECT_FLOAT_EQ(factor, 1.0f);
  EXPECT_FLOAT_EQ(intensity, 2.0f);
}

TEST(GazeFactor, PointLightFallsOffAsOneOverDscOutsideTheFovea) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  // 30° off axis: dsc = tan 30°, factor = tan 7.5° / tan 30°.
  const float off = std::tan(glm::radians(30.0f));
  const auto [factor, intensity] = gaze(camera, {GazeLightKind::kPoint, {off * 10.0f, 0, -10}, {}});
  EXPECT_NEAR(factor, std::tan(glm::radians(7.5f)) / off, 1e-5f);
  // Inside the fovea (5° off axis) the factor saturates at 1.
  const float inside = std::tan(glm::radians(5.0f));
  EXPECT_FLOAT_EQ(gaze(camera, {GazeLightKind::kPoint, {0, inside * 4.0f, -4}, {}}).first, 1.0f);
}

TEST(GazeFactor, PointLightBesideOrBehindTheViewerIsZero) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  EXPECT_FLOAT_EQ(gaze(camera, {GazeLightKind::kPoint, {0, 0, 5}, {}}).first, 0.0f);
  EXPECT_FLOAT_EQ(gaze(camera, {GazeLightKind::kPoint, {3, 0, 0}, {}}).first, 0.0f);
  EXPECT_FLOAT_EQ(gaze(camera, {GazeLightKind::kPoint, {0, 0, 0}, {}}).first, 0.0f);
}

TEST(GazeFactor, SpotLightMultipliesBothTerms) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  const float angle = glm::radians(60.0f);
  const float off = std::tan(glm::radians(20.0f));
  const auto [factor, intensity] = gaze(
      camera, {GazeLightKind::kSpot, {0, off * 8.0f, -8}, {std::sin(angle), 0, std::cos(angle)}, 2.0f, 0.2f});
  const float expected = 0.5f * 0.2f / off;
  EXPECT_NEAR(factor, expected, 1e-5f);
  EXPECT_NEAR(intensity, 1.0f + 2.0f * expected, 1e-5f);
}

TEST(GazeFactor, NothingCompoundsAcrossFrames) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  const GazeCase light{GazeLightKind::kPoint, {0.5f, 0, -3}, {}};
  const auto first = gaze(camera, light);
  for (int frame = 0; frame < 10; ++frame) {
    EXPECT_EQ(gaze(camera, light), first);
  }
}

struct BeamOut {
  float d, a, intensity;
};

BeamOut beam(const ViewerCamera& camera, const glm::vec3& position, const glm::vec3& direction,
             float dist_min = kDefaultBeamDistMin, float dist_max = kDefaultBeamDistMax) {
  const glm::vec3 dir = glm::normalize(direction);
  const float px[] = {position.x}, py[] = {position.y}, pz[] = {position.z};
  const float dx[] = {dir.x}, dy[] = {dir.y}, dz[] = {dir.z};
  const float dmin[] = {dist_min}, dmax[] = {dist_max};
  const float c0[] = {kDefaultBeamC0}, c1[] = {kDefaultBeamC1}, c2[] = {kDefaultBeamC2};
  float d[1], a[1], intensity[1];
  evaluate_beam_lamps(camera, {px, py, pz, dx, dy, dz, dmin, dmax, c0, c1, c2}, {d, a, intensity});
  return {d[0], a[0], intensity[0]};
}

TEST(BeamLamp, ViewerInsideTheBeamLookingAtTheLampIsBlinded) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  const BeamOut out = beam(camera, {0, 0, -20}, {0, 0, 1});
  EXPECT_FLOAT_EQ(out.d, 1.0f);
  EXPECT_FLOAT_EQ(out.a, 1.0f);
  EXPECT_FLOAT_EQ(out.intensity, 5.0f + 5.0f + 6.0f);
}

TEST(BeamLamp, DistanceTermIsLinearBetweenTheLimitsAndExactAtThem) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  // The beam runs along +x at z = -d: the viewer is d from the beam line.
  EXPECT_FLOAT_EQ(beam(camera, {-5, 0, -1.0f}, {1, 0, 0}).d, 1.0f);   // at dist_min: linear formula gives 1
  EXPECT_FLOAT_EQ(beam(camera, {-5, 0, -10.0f}, {1, 0, 0}).d, 0.0f);  // at dist_max
  EXPECT_NEAR(beam(camera, {-5, 0, -5.5f}, {1, 0, 0}).d, 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(beam(camera, {-5, 0, -0.5f}, {1, 0, 0}).d, 1.0f);   // inside dist_min
  EXPECT_FLOAT_EQ(beam(camera, {-5, 0, -12.0f}, {1, 0, 0}).d, 0.0f);  // beyond dist_max
}

TEST(BeamLamp, BehindTheLampUsesTheDistanceToTheLamp) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  // Lamp 4 m in front of the viewer shining away (-z): the viewer is behind it, 4 m from it.
  const BeamOut out = beam(camera, {0, 0, -4}, {0, 0, -1});
  EXPECT_NEAR(out.d, (10.0f - 4.0f) / 9.0f, 1e-6f);
  EXPECT_FLOAT_EQ(out.a, 0.0f);  // pointing away from the viewer
  EXPECT_NEAR(out.intensity, 5.0f + 5.0f * 6.0f / 9.0f, 1e-5f);
}

struct LuminousCase {
  glm::vec3 center, normal;
  float half_width = 0.5f, half_height = 0.4f, c1 = kDefaultLuminousC1;
};

float head_lamp(const ViewerCamera& camera, const std::vector<LuminousCase>& objects,
                std::vector<unsigned char>* visible_out = nullptr) {
  std::vector<float> cx, cy, cz, nx, ny, nz, hw, hh, c1;
  for (const LuminousCase& o : objects) {
    const glm::vec3 n = glm::normalize(o.normal);
    cx.push_back(o.center.x), cy.push_back(o.center.y), cz.push_back(o.center.z);
    nx.push_back(n.x), ny.push_back(n.y), nz.push_back(n.z);
    hw.push_back(o.half_width), hh.push_back(o.half_height), c1.push_back(o.c1);
  }
  std::vector<unsigned char> visible(objects.size(), 2);
  const float h = evaluate_luminous_objects(camera, {cx, cy, cz, nx, ny, nz, hw, hh, c1}, visible);
  if (visible_out != nullptr) *visible_out = visible;
  return h;
}

TEST(LuminousObjects, ScreenStraightAheadFacingTheViewerGivesC1) {
  const ViewerCamera camera = camera_at({0, 1, 0}, {0, 0, -1});
  EXPECT_FLOAT_EQ(head_lamp(camera, {{{0, 1, -3}, {0, 0, 1}}}), 5.0f);
}

TEST(LuminousObjects, TermsMultiplyAndSumOverObjects) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  // Object 1: on the axis, normal turned 60° (A = 0.5), D = 1. Object 2: 10° off axis, facing +z.
  const float angle = glm::radians(60.0f);
  const float off = glm::radians(10.0f);
  const glm::vec3 c2(std::sin(off) * 5.0f, 0.0f, -std::cos(off) * 5.0f);
  const float h = head_lamp(camera, {{{0, 0, -4}, {std::sin(angle), 0, std::cos(angle)}, 0.5f, 0.5f, 2.0f},
                                     {c2, {0, 0, 1}, 0.2f, 0.2f, 3.0f}});
  EXPECT_NEAR(h, 2.0f * 0.5f * 1.0f + 3.0f * 1.0f * std::cos(off), 1e-5f);
}

TEST(LuminousObjects, JustOutsideTheFrustumDoesNotCount) {
  // fov_y 45° → the top plane is at 22.5° above the axis. A 0.2 m tall screen 5 m away whose bottom
  // edge sits just above the plane is invisible; lowered so its bottom edge is just inside, it counts.
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1}, 45.0f, 1.0f);
  const float top = std::tan(glm::radians(22.5f)) * 5.0f;
  std::vector<unsigned char> visible;
  EXPECT_FLOAT_EQ(head_lamp(camera, {{{0, top + 0.1f + 0.01f, -5}, {0, 0, 1}, 0.1f, 0.1f}}, &visible), 0.0f);
  EXPECT_EQ(visible[0], 0);
  EXPECT_GT(head_lamp(camera, {{{0, top + 0.1f - 0.01f, -5}, {0, 0, 1}, 0.1f, 0.1f}}, &visible), 0.0f);
  EXPECT_EQ(visible[0], 1);
}

TEST(LuminousObjects, PartlyVisibleRectangleCountsWithItsCentreOutside) {
  // A wide screen whose centre is beside the frustum but whose edge reaches into it.
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1}, 45.0f, 1.0f);
  const float side = std::tan(glm::radians(22.5f)) * 5.0f;
  std::vector<unsigned char> visible;
  head_lamp(camera, {{{side + 0.5f, 0, -5}, {0, 0, 1}, 1.0f, 0.2f}}, &visible);
  EXPECT_EQ(visible[0], 1);
}

TEST(LuminousObjects, BehindTheViewerIsInvisible) {
  const ViewerCamera camera = camera_at({0, 0, 0}, {0, 0, -1});
  std::vector<unsigned char> visible;
  EXPECT_FLOAT_EQ(head_lamp(camera, {{{0, 0, 3}, {0, 0, -1}}}, &visible), 0.0f);
  EXPECT_EQ(visible[0], 0);
}

TEST(LuminousObjects, WidthAxisIsHorizontal) {
  const glm::vec3 axis = luminous_width_axis(glm::normalize(glm::vec3(1, 0.5f, 1)));
  EXPECT_NEAR(axis.y, 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(axis), 1.0f, 1e-6f);
  EXPECT_EQ(luminous_width_axis({0, 1, 0}), glm::vec3(1, 0, 0));
  EXPECT_EQ(luminous_width_axis({0, -1, 0}), glm::vec3(1, 0, 0));
}

}  // namespace
}  // namespace gazelight::lighting
