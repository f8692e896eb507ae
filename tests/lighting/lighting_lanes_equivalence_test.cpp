// The float lighting kernel in lanes (Path::kFloat) gives the scalar reference's (Path::kFloatScalar)
// bits for every output: random lighting states over every branch of the reference (directional,
// positional, attenuated and spot lights, spot exponent 0, shininess 0 and not, local viewer,
// two-sided with back-facing vertices, colour material in every mode and face set, separate
// specular, normalized and as-is normals) and random vertices, special values included (±0,
// denormals, infinities, NaN, vertices on a light), for batch lengths that leave every possible
// tail of a lane group. A NaN output must be NaN on both (same_bits()). A failure names the state, the vertex
// and the output array.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/lighting/batch.hpp"

namespace gazelight::lighting {
namespace {

struct Batch {
  std::vector<float> x, y, z, nx, ny, nz, r, g, b, a;
  std::vector<uint8_t> back_facing;
};

struct Output {
  std::vector<float> r, g, b, a, sr, sg, sb;
  explicit Output(size_t n)
      : r(n, -7.0f), g(n, -7.0f), b(n, -7.0f), a(n, -7.0f), sr(n, -7.0f), sg(n, -7.0f), sb(n, -7.0f) {}
};

// A value for a vertex coordinate or normal component: mostly ordinary, sometimes special.
float random_component(std::mt19937& rng, float spread) {
  std::uniform_int_distribution<int> kind(0, 39);
  std::uniform_real_distribution<float> value(-spread, spread);
  switch (kind(rng)) {
    case 0:
      return 0.0f;
    case 1:
      return -0.0f;
    case 2:
      return std::numeric_limits<float>::denorm_min() * 3.0f;
    case 3:
      return std::numeric_limits<float>::infinity();
    case 4:
      return -std::numeric_limits<float>::infinity();
    case 5:
      return std::numeric_limits<float>::quiet_NaN();
    case 6:
      return 1e30f;
    default:
      return value(rng);
  }
}

glm::vec4 random_colour(std::mt19937& rng) {
  std::uniform_real_distribution<float> channel(-0.5f, 1.5f);
  return {channel(rng), channel(rng), channel(rng), channel(rng)};
}

Light random_light(std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::uniform_int_distribution<int> kind(0, 5);
  Light light;
  light.ambient = random_colour(rng) * 0.3f;
  light.diffuse = random_colour(rng);
  light.specular = random_colour(rng);
  const int k = kind(rng);
  const bool positional = k >= 2;
  light.position = positional ? glm::vec4(unit(rng) * 4.0f, unit(rng) * 4.0f, unit(rng) * 4.0f - 2.0f, 1.0f)
                              : glm::vec4(unit(rng), unit(rng), 1.0f, 0.0f);
  if (k == 1 || k >= 4) {  // spot, also on a directional light
    light.spot_cutoff = 5.0f + 80.0f * (unit(rng) * 0.5f + 0.5f);
    light.spot_exponent = k == 5 ? 0.0f : 64.0f * (unit(rng) * 0.5f + 0.5f);
    light.spot_direction = {unit(rng), unit(rng), -1.0f};
  }
  if (k == 3 || k == 5) {
    light.linear_attenuation = 0.3f * (unit(rng) * 0.5f + 0.5f);
    light.quadratic_attenuation = 0.1f * (unit(rng) * 0.5f + 0.5f);
  }
  return light;
}

SurfaceState random_surface(std::mt19937& rng) {
  std::uniform_int_distribution<int> coin(0, 1);
  std::uniform_int_distribution<int> faces(0, 2);
  std::uniform_int_distribution<int> mode(0, 4);
  std::uniform_real_distribution<float> shininess(0.0f, 128.0f);
  SurfaceState surface;
  surface.model.ambient = random_colour(rng) * 0.3f;
  surface.model.local_viewer = coin(rng) != 0;
  surface.model.two_side = coin(rng) != 0;
  surface.model.color_control = coin(rng) != 0 ? ColorControl::kSeparateSpecular : ColorControl::kSingleColor;
  for (MaterialFace* face : {&surface.material.front, &surface.material.back}) {
    face->ambient = random_colour(rng);
    face->diffuse = random_colour(rng);
    face->specular = random_colour(rng);
    face->emission = random_colour(rng) * 0.2f;
    face->shininess = coin(rng) != 0 ? 0.0f : shininess(rng);
  }
  surface.color_material.enabled = coin(rng) != 0;
  surface.color_material.faces = static_cast<Faces>(faces(rng));
  surface.color_material.mode = static_cast<ColorMaterialMode>(mode(rng));
  return surface;
}

Batch random_batch(std::mt19937& rng, size_t n, const std::vector<Light>& lights) {
  Batch batch;
  std::uniform_int_distribution<int> coin(0, 1);
  std::uniform_int_distribution<int> pick(0, 15);
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 position{random_component(rng, 5.0f), random_component(rng, 5.0f), random_component(rng, 5.0f)};
    // Now and then exactly on a positional light (distance 0).
    if (!lights.empty() && pick(rng) == 0 && lights[0].position.w == 1.0f)
      position = glm::vec3(lights[0].position);
    batch.x.push_back(position.x);
    batch.y.push_back(position.y);
    batch.z.push_back(position.z);
    batch.nx.push_back(random_component(rng, 1.0f));
    batch.ny.push_back(random_component(rng, 1.0f));
    batch.nz.push_back(random_component(rng, 1.0f));
    const glm::vec4 colour = random_colour(rng);
    batch.r.push_back(colour.r);
    batch.g.push_back(colour.g);
    batch.b.push_back(colour.b);
    batch.a.push_back(colour.a);
    batch.back_facing.push_back(static_cast<uint8_t>(coin(rng)));
  }
  return batch;
}

Output light(const PreparedLighting& prepared, Path path, const NormalTransform& normals, const Batch& batch,
             bool with_secondary) {
  Output out(batch.x.size());
  const VertexBatch in{batch.x, batch.y, batch.z, batch.nx, batch.ny,         batch.nz,
                       batch.r, batch.g, batch.b, batch.a,  batch.back_facing};
  LitBatch lit{out.r, out.g, out.b, out.a};
  if (with_secondary) {
    lit.sr = out.sr;
    lit.sg = out.sg;
    lit.sb = out.sb;
  }
  EXPECT_TRUE(light_vertices(prepared, path, normals, in, lit));
  return out;
}

// The same bits, or both NaN: which NaN an operation on two NaN operands returns depends on their
// order, which IEEE 754 leaves open and the compiler may swap in a commutative operation, so only
// NaN-ness is part of the result (and every consumer treats all NaNs alike: the rasterizer's
// triangle setup reads a NaN colour channel as 0).
bool same_bits(float got, float want) {
  if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want);
  return std::bit_cast<uint32_t>(got) == std::bit_cast<uint32_t>(want);
}

// The first vertex and array where the two outputs' bits differ, or an empty string.
std::string first_difference(const Output& lanes, const Output& scalar) {
  const std::pair<const char*, const std::vector<float>*> arrays[] = {
      {"r", &lanes.r},   {"g", &lanes.g},   {"b", &lanes.b},  {"a", &lanes.a},
      {"sr", &lanes.sr}, {"sg", &lanes.sg}, {"sb", &lanes.sb}};
  const std::vector<float>* reference[] = {&scalar.r,  &scalar.g,  &scalar.b, &scalar.a,
                                           &scalar.sr, &scalar.sg, &scalar.sb};
  for (size_t i = 0; i < lanes.r.size(); ++i) {
    for (size_t array = 0; array < 7; ++array) {
      const float got = (*arrays[array].second)[i];
      const float want = (*reference[array])[i];
      if (!same_bits(got, want)) {
        return "vertex " + std::to_string(i) + ", " + arrays[array].first + ": lanes " + std::to_string(got) +
               " (bits " + std::to_string(std::bit_cast<uint32_t>(got)) + "), scalar " +
               std::to_string(want) + " (bits " + std::to_string(std::bit_cast<uint32_t>(want)) + ")";
      }
    }
  }
  return {};
}

TEST(LightingLanes, MatchTheScalarReferenceBitForBit) {
  std::mt19937 rng(20261221u);
  std::uniform_int_distribution<int> light_count(0, 5);
  std::uniform_int_distribution<int> coin(0, 1);
  std::uniform_real_distribution<float> angle(-3.0f, 3.0f);
  constexpr int kStates = 600;
  size_t vertices = 0;
  for (int state = 0; state < kStates; ++state) {
    const SurfaceState surface = random_surface(rng);
    std::vector<Light> lights;
    const int count = light_count(rng);
    for (int i = 0; i < count; ++i) lights.push_back(random_light(rng));
    PreparedLighting prepared;
    const Status status = prepared.prepare(surface, lights);
    ASSERT_TRUE(status.ok()) << "state " << state << ": " << status.error().message;
    const glm::mat4 modelview =
        glm::scale(glm::rotate(glm::mat4(1.0f), angle(rng), glm::vec3(0.3f, 1.0f, 0.2f)),
                   glm::vec3(1.0f + 0.5f * static_cast<float>(coin(rng))));
    const NormalTransform normals = NormalTransform::from_modelview(
        modelview, coin(rng) != 0 ? NormalMode::kNormalize : NormalMode::kAsIs);
    // Every tail length of an 8-lane group, and longer batches.
    const size_t n = state < 24 ? static_cast<size_t>(state) : 24 + static_cast<size_t>(state % 41);
    const Batch batch = random_batch(rng, n, lights);
    const bool with_secondary = coin(rng) != 0;
    const Output lanes = light(prepared, Path::kFloat, normals, batch, with_secondary);
    const Output scalar = light(prepared, Path::kFloatScalar, normals, batch, with_secondary);
    const std::string difference = first_difference(lanes, scalar);
    ASSERT_TRUE(difference.empty()) << "state " << state << " (" << count << " lights, local viewer "
                                    << surface.model.local_viewer << ", two-sided " << surface.model.two_side
                                    << ", colour material " << surface.color_material.enabled
                                    << "): " << difference;
    vertices += n;
  }
  EXPECT_GT(vertices, size_t{10000});
}

// Without the back-facing array two-sided lighting lights every vertex as front-facing, on both.
TEST(LightingLanes, TwoSidedWithoutBackFacingArrayMatches) {
  std::mt19937 rng(7u);
  SurfaceState surface = random_surface(rng);
  surface.model.two_side = true;
  const std::vector<Light> lights = {random_light(rng), random_light(rng)};
  PreparedLighting prepared;
  ASSERT_TRUE(prepared.prepare(surface, lights).ok());
  Batch batch = random_batch(rng, 29, lights);
  batch.back_facing.clear();
  const NormalTransform normals;
  const std::string difference = first_difference(light(prepared, Path::kFloat, normals, batch, true),
                                                  light(prepared, Path::kFloatScalar, normals, batch, true));
  EXPECT_TRUE(difference.empty()) << difference;
}

}  // namespace
}  // namespace gazelight::lighting
