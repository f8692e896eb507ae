// The vectorised controller loops (lighting/src/view_dependent.cpp, several lights per vector)
// against a scalar per-light reference written with branches, the way the controllers are defined
// (docs/view-dependent-lighting.md). Results must be identical: compared with ==, so +0 and −0 count
// as equal (a zero factor may come out with either sign; both give the same intensity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/lighting/view_dependent.hpp"

namespace gazelight::lighting {
namespace {

constexpr size_t kRandomLights = 10000;

ViewerCamera camera_at(const glm::vec3& position, const glm::vec3& direction) {
  ViewerCamera c;
  c.position = position;
  c.direction = glm::normalize(direction);
  c.view = glm::lookAt(position, position + c.direction, glm::vec3(0.0f, 1.0f, 0.0f));
  c.projection = glm::perspective(glm::radians(45.0f), 4.0f / 3.0f, 0.1f, 1000.0f);
  return c;
}

std::vector<ViewerCamera> test_cameras() {
  return {camera_at({0, 0, 0}, {0, 0, -1}), camera_at({3, 1.7f, 12}, {0.3f, 0.2f, -1}),
          camera_at({-20, 5, -4}, {1, -0.4f, 0.25f})};
}

struct GazeReference {
  float factor;
  float intensity;
};

// Controller 1 for one light, with branches.
GazeReference gaze_reference(const ViewerCamera& camera, GazeLightKind kind, const glm::vec3& position,
                             const glm::vec3& direction, float gain, float dsc_min) {
  const glm::mat4& m = camera.view;
  const float x = m[0][0] * position.x + m[1][0] * position.y + m[2][0] * position.z + m[3][0];
  const float y = m[0][1] * position.x + m[1][1] * position.y + m[2][1] * position.z + m[3][1];
  const float z = m[0][2] * position.x + m[1][2] * position.y + m[2][2] * position.z + m[3][2];
  float foveal = 0.0f;  // beside or behind the viewer
  if (z < 0.0f) {
    const float radius = std::sqrt(x * x + y * y);
    const float scaled_min = dsc_min * -z;
    foveal = scaled_min / std::max(std::max(radius, scaled_min), 1e-30f);
  }
  const float cosine = -(direction.x * camera.direction.x + direction.y * camera.direction.y +
                         direction.z * camera.direction.z);
  const float facing = std::clamp(cosine, 0.0f, 1.0f);
  float factor = 0.0f;
  switch (kind) {
    case GazeLightKind::kDirectional:
      factor = facing;
      break;
    case GazeLightKind::kPoint:
      factor = foveal;
      break;
    case GazeLightKind::kSpot:
      factor = facing * foveal;
      break;
  }
  return {factor, 1.0f + gain * factor};
}

GazeLightSet random_gaze_lights(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-60.0f, 60.0f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> gain(0.0f, 4.0f);
  std::uniform_real_distribution<float> dsc(0.01f, 0.5f);
  std::uniform_int_distribution<int> kind(0, 2);
  GazeLightSet lights;
  for (size_t i = 0; i < count; ++i) {
    lights.add(static_cast<GazeLightKind>(kind(rng)), {coordinate(rng), coordinate(rng), coordinate(rng)},
               glm::vec3(unit(rng), unit(rng), unit(rng)) + 0.01f, gain(rng), dsc(rng));
  }
  return lights;
}

void expect_gaze_matches_reference(size_t count, uint32_t seed) {
  GazeLightSet lights = random_gaze_lights(count, seed);
  for (const ViewerCamera& camera : test_cameras()) {
    std::fill(lights.factor.begin(), lights.factor.end(), -7.0f);
    std::fill(lights.intensity.begin(), lights.intensity.end(), -7.0f);
    evaluate_gaze_lights(camera, lights.inputs(), lights.results());
    size_t mismatches = 0;
    for (size_t i = 0; i < count; ++i) {
      const GazeReference expected = gaze_reference(
          camera, lights.kind[i], {lights.position_x[i], lights.position_y[i], lights.position_z[i]},
          {lights.direction_x[i], lights.direction_y[i], lights.direction_z[i]}, lights.gain[i],
          lights.dsc_min[i]);
      if (lights.factor[i] != expected.factor || lights.intensity[i] != expected.intensity) {
        if (++mismatches <= 5) {
          ADD_FAILURE() << "gaze light " << i << " of " << count << ": factor " << lights.factor[i]
                        << " (reference " << expected.factor << "), intensity " << lights.intensity[i]
                        << " (reference " << expected.intensity << ")";
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << count << " lights";
  }
}

TEST(GazeVectorLoop, TenThousandRandomLightsMatchTheScalarReferenceExactly) {
  expect_gaze_matches_reference(kRandomLights, 11);
}

TEST(GazeVectorLoop, EveryPartialLastGroupMatches) {
  for (size_t count = 1; count <= 17; ++count)
    expect_gaze_matches_reference(count, static_cast<uint32_t>(100 + count));
}

// A random set must cover every branch of the reference, or the comparison proves little.
TEST(GazeVectorLoop, RandomLightsCoverEveryCase) {
  const GazeLightSet lights = random_gaze_lights(kRandomLights, 11);
  GazeLightSet evaluated = lights;
  evaluate_gaze_lights(test_cameras()[0], evaluated.inputs(), evaluated.results());
  size_t zero = 0, saturated = 0, between = 0;
  for (const float f : evaluated.factor) (f == 0.0f ? zero : f == 1.0f ? saturated : between)++;
  EXPECT_GT(zero, 100u);
  EXPECT_GT(saturated, 10u);
  EXPECT_GT(between, 1000u);
}

struct BeamReference {
  float distance_term, angle_term, intensity;
};

// Controller 2 for one lamp, with branches (as glm expresses it).
BeamReference beam_reference(const ViewerCamera& camera, const glm::vec3& position,
                             const glm::vec3& direction, float dist_min, float dist_max, float c0, float c1,
                             float c2) {
  const glm::vec3 to_viewer = camera.position - position;
  const float along = glm::dot(to_viewer, direction);
  const float distance = along <= 0.0f ? glm::length(to_viewer) : glm::length(to_viewer - along * direction);
  float d_term = 0.0f;
  if (distance < dist_min) {
    d_term = 1.0f;
  } else if (distance <= dist_max) {
    d_term = (dist_max - distance) / (dist_max - dist_min);
  }
  const float a_term = positive_dot(-direction, camera.direction);
  return {d_term, a_term, c0 + c1 * d_term + c2 * a_term};
}

void expect_beams_match_reference(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-25.0f, 25.0f);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_real_distribution<float> range(0.5f, 20.0f);
  std::uniform_real_distribution<float> weight(0.0f, 8.0f);
  BeamLampSet lamps;
  for (size_t i = 0; i < count; ++i) {
    const float a = range(rng), b = range(rng);
    lamps.add({coordinate(rng), coordinate(rng), coordinate(rng)},
              glm::vec3(unit(rng), unit(rng), unit(rng)) + 0.01f, std::min(a, b), std::max(a, b) + 0.01f,
              weight(rng), weight(rng), weight(rng));
  }
  size_t inside = 0, ramp = 0, beyond = 0;
  for (const ViewerCamera& camera : test_cameras()) {
    evaluate_beam_lamps(camera, lamps.inputs(), lamps.results());
    size_t mismatches = 0;
    for (size_t i = 0; i < count; ++i) {
      const BeamReference expected =
          beam_reference(camera, {lamps.position_x[i], lamps.position_y[i], lamps.position_z[i]},
                         {lamps.direction_x[i], lamps.direction_y[i], lamps.direction_z[i]},
                         lamps.dist_min[i], lamps.dist_max[i], lamps.c0[i], lamps.c1[i], lamps.c2[i]);
      (expected.distance_term == 1.0f ? inside : expected.distance_term == 0.0f ? beyond : ramp)++;
      if (lamps.distance_term[i] != expected.distance_term || lamps.angle_term[i] != expected.angle_term ||
          lamps.intensity[i] != expected.intensity) {
        if (++mismatches <= 5) {
          ADD_FAILURE() << "beam lamp " << i << " of " << count << ": D " << lamps.distance_term[i] << " ("
                        << expected.distance_term << "), A " << lamps.angle_term[i] << " ("
                        << expected.angle_term << "), intensity " << lamps.intensity[i] << " ("
                        << expected.intensity << ")";
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << count << " lamps";
  }
  if (count == kRandomLights) {  // the random set reaches all three pieces of D
    EXPECT_GT(inside, 100u);
    EXPECT_GT(ramp, 1000u);
    EXPECT_GT(beyond, 1000u);
  }
}

TEST(BeamVectorLoop, TenThousandRandomLampsMatchTheScalarReferenceExactly) {
  expect_beams_match_reference(kRandomLights, 5);
}

TEST(BeamVectorLoop, EveryPartialLastGroupMatches) {
  for (size_t count = 1; count <= 17; ++count)
    expect_beams_match_reference(count, static_cast<uint32_t>(200 + count));
}

}  // namespace
}  // namespace gazelight::lighting
