// The vector fill path must reproduce the scalar specification bit for bit: random scenes with random
// render states, compared byte by byte in colour and depth.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

// Odd sizes so rows end in partial vector steps.
constexpr int kWidth = 97;
constexpr int kHeight = 61;

Texture random_texture(std::mt19937& rng) {
  std::uniform_int_distribution<int> size(1, 9);
  std::uniform_int_distribution<int> byte(0, 255);
  const int w = size(rng);
  const int h = size(rng);
  std::vector<Rgba8> texels;
  for (int i = 0; i < w * h; ++i) {
    texels.push_back({static_cast<uint8_t>(byte(rng)), static_cast<uint8_t>(byte(rng)),
                      static_cast<uint8_t>(byte(rng)), static_cast<uint8_t>(byte(rng))});
  }
  return Texture(w, h, texels);
}

RenderState random_state(std::mt19937& rng, const Texture* texture) {
  std::uniform_int_distribution<int> pick(0, 1 << 20);
  RenderState state = plain_state(kWidth, kHeight);
  if (pick(rng) % 3 == 0) {
    state.viewport =
        PixelRect{pick(rng) % 40 - 20, pick(rng) % 30 - 15, 40 + pick(rng) % 80, 30 + pick(rng) % 60};
  }
  state.scissor_enabled = pick(rng) % 3 == 0;
  state.scissor = PixelRect{pick(rng) % 50, pick(rng) % 30, pick(rng) % 70, pick(rng) % 50};
  state.cull = static_cast<CullMode>(pick(rng) % 3);
  state.depth_test = pick(rng) % 4 != 0;
  state.depth_func = static_cast<DepthFunc>(pick(rng) % 8);
  state.depth_write = pick(rng) % 4 != 0;
  state.depth_near = static_cast<float>(pick(rng) % 5) / 8.0f;
  state.depth_far = 1.0f - static_cast<float>(pick(rng) % 5) / 8.0f;
  state.blend = static_cast<BlendMode>(pick(rng) % 3);
  state.texture = pick(rng) % 2 == 0 ? texture : nullptr;
  state.sampler.filter = static_cast<TextureFilter>(pick(rng) % 2);
  state.sampler.wrap_s = static_cast<TextureWrap>(pick(rng) % 2);
  state.sampler.wrap_t = static_cast<TextureWrap>(pick(rng) % 2);
  state.tex_env = static_cast<TexEnv>(pick(rng) % 3);
  state.secondary_color = pick(rng) % 2 == 0;
  state.two_sided = pick(rng) % 2 == 0;
  return state;
}

std::vector<ClipVertex> random_triangles(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_real_distribution<float> colour(-0.2f, 1.2f);
  std::vector<ClipVertex> vertices;
  for (int t = 0; t < count; ++t) {
    // A mix of small, medium and huge triangles (the last reach past the guard band).
    const float scale = t % 10 == 0 ? 12.0f : (t % 3 == 0 ? 0.05f : 0.5f);
    const float cx = unit(rng) * 2.4f - 1.2f;
    const float cy = unit(rng) * 2.4f - 1.2f;
    for (int k = 0; k < 3; ++k) {
      ClipVertex v;
      const float w = 0.25f + unit(rng) * 4.0f;
      v.clip = {(cx + (unit(rng) - 0.5f) * scale) * w, (cy + (unit(rng) - 0.5f) * scale) * w,
                (unit(rng) * 2.4f - 1.2f) * w, w};
      v.color = {colour(rng), colour(rng), colour(rng), colour(rng)};
      v.back_color = {colour(rng), colour(rng), colour(rng), colour(rng)};
      v.secondary = {colour(rng), colour(rng), colour(rng)};
      v.back_secondary = {colour(rng), colour(rng), colour(rng)};
      v.uv = {unit(rng) * 5.0f - 2.0f, unit(rng) * 5.0f - 2.0f};
      vertices.push_back(v);
    }
  }
  return vertices;
}

// Fills both canvases with the same random bytes so blending and depth tests see real data.
void same_random_contents(std::mt19937& rng, Canvas& a, Canvas& b) {
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<uint32_t> depth(0, 0xFFFFFFFFu);
  const ColorView ca = a.color_view();
  const ColorView cb = b.color_view();
  const DepthView da = a.depth_view();
  const DepthView db = b.depth_view();
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width() * bytes_per_pixel(a.format()); ++x) {
      ca.row(y)[x] = cb.row(y)[x] = static_cast<uint8_t>(byte(rng));
    }
    for (int x = 0; x < a.width(); ++x) {
      // Depths clustered around the middle so every comparison goes both ways.
      da.row(y)[x] = db.row(y)[x] = (depth(rng) >> 2) + 0x60000000u;
    }
  }
}

TEST(FillPath, VectorMatchesScalarBitForBit) {
  int compared_fragments = 0;
  for (int scene = 0; scene < 120; ++scene) {
    std::mt19937 rng(static_cast<uint32_t>(scene) * 2654435761u + 1u);
    const Texture texture = random_texture(rng);
    const auto format = static_cast<PixelFormat>(scene % 3);
    Canvas scalar(kWidth, kHeight, format, true, scene % 2 == 0 ? 0 : 20);
    Canvas vector(kWidth, kHeight, format, true, scene % 2 == 0 ? 0 : 20);
    same_random_contents(rng, scalar, vector);
    for (int draw = 0; draw < 3; ++draw) {
      RenderState state = random_state(rng, &texture);
      const std::vector<ClipVertex> vertices = random_triangles(rng, 40);
      DrawStats scalar_stats;
      DrawStats vector_stats;
      state.fill_path = FillPath::kScalar;
      draw_triangles(state, vertices, scalar.target(), &scalar_stats);
      state.fill_path = FillPath::kVector;
      draw_triangles(state, vertices, vector.target(), &vector_stats);
      ASSERT_EQ(scalar_stats.fragments_written, vector_stats.fragments_written)
          << "scene " << scene << " draw " << draw;
      compared_fragments += static_cast<int>(scalar_stats.fragments_written);
    }
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        ASSERT_EQ(0, std::memcmp(scalar.pixel_bytes(x, y), vector.pixel_bytes(x, y), bytes_per_pixel(format)))
            << "scene " << scene << " format " << pixel_format_name(format) << " pixel " << x << "," << y;
        ASSERT_EQ(scalar.depth(x, y), vector.depth(x, y))
            << "scene " << scene << " depth at " << x << "," << y;
      }
    }
    ASSERT_TRUE(vector.guards_intact()) << "scene " << scene;
  }
  EXPECT_GT(compared_fragments, 100000) << "the scenes must actually draw";
}

}  // namespace
}  // namespace gazelight::raster::testing
