#include "frame_compare.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <utility>

#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::test {

raster::RenderState combination_state(int func, int variant, int width, int height) {
  using namespace raster;
  RenderState state;
  state.viewport = {-3, 2, width + 5, height - 4};
  state.scissor_enabled = variant % 3 == 2;
  state.scissor = {5, 3, 50, 30};
  state.depth_test = variant != 5;
  state.depth_func = static_cast<DepthFunc>(func);
  state.depth_write = variant % 2 == 0;
  state.blend = static_cast<BlendMode>(variant % 3);
  state.sampler.filter = variant == 4 ? TextureFilter::kBilinear : TextureFilter::kNearest;
  state.tex_env = static_cast<TexEnv>(func % 3);
  state.secondary_color = func % 2 == 1;
  state.cull = static_cast<CullMode>(variant % 3);
  state.two_sided = variant == 1;
  return state;
}

using raster::ClipVertex;
using raster::Rgba8;

std::vector<ClipVertex> random_clip_triangles(std::mt19937& rng, int count, float reach) {
  std::uniform_real_distribution<float> position(-reach, reach);
  std::uniform_real_distribution<float> depth(-1.2f, 1.2f);
  std::uniform_real_distribution<float> w(0.3f, 3.0f);
  std::uniform_real_distribution<float> unit(-0.2f, 1.2f);
  std::vector<ClipVertex> vertices;
  for (int i = 0; i < count * 3; ++i) {
    ClipVertex v;
    const float vw = w(rng);
    v.clip = {position(rng) * vw, position(rng) * vw, depth(rng) * vw, vw};
    v.color = {unit(rng), unit(rng), unit(rng), unit(rng)};
    v.secondary = {unit(rng), unit(rng), unit(rng)};
    v.back_color = {unit(rng), unit(rng), unit(rng), unit(rng)};
    v.uv = {position(rng) * 2.0f, position(rng) * 2.0f};
    vertices.push_back(v);
  }
  return vertices;
}

raster::Texture checker_texture() {
  std::vector<Rgba8> texels;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const auto v = static_cast<uint8_t>(((x ^ y) & 1) ? 230 : 40);
      texels.push_back(
          {v, static_cast<uint8_t>(x * 16), static_cast<uint8_t>(y * 16), static_cast<uint8_t>(x * 15)});
    }
  }
  return raster::Texture(16, 16, std::move(texels));
}

uint64_t frame_hash(const raster::ColorBuffer& color, const raster::DepthBuffer& depth) {
  uint64_t hash = 14695981039346656037ull;
  auto add = [&](uint8_t byte) { hash = (hash ^ byte) * 1099511628211ull; };
  for (uint8_t byte : color.bytes()) add(byte);
  for (int y = 0; y < color.height(); ++y) {
    for (int x = 0; x < color.width(); ++x) {
      const uint32_t value = depth.value(x, y);
      for (int shift = 0; shift < 32; shift += 8) add(static_cast<uint8_t>(value >> shift));
    }
  }
  return hash;
}

void expect_identical_frames(const raster::ColorBuffer& reference_color,
                             const raster::DepthBuffer& reference_depth,
                             const raster::ColorBuffer& candidate_color,
                             const raster::DepthBuffer& candidate_depth, const std::string& what,
                             const std::string& reference_name, const std::string& candidate_name) {
  const auto a = reference_color.bytes();
  const auto b = candidate_color.bytes();
  ASSERT_EQ(a.size(), b.size()) << what;
  std::ostringstream hashes;
  hashes << what << ": frame hash " << std::hex << frame_hash(reference_color, reference_depth) << " ("
         << reference_name << ") vs " << frame_hash(candidate_color, candidate_depth) << std::dec << " ("
         << candidate_name << "); ";
  const int bpp = raster::bytes_per_pixel(reference_color.format());
  const int width = reference_color.width();
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) {
      const size_t pixel = i / bpp;
      FAIL() << hashes.str() << "colour differs first at pixel (" << pixel % width << ", " << pixel / width
             << ") byte " << i % bpp << ": " << int{a[i]} << " vs " << int{b[i]};
    }
  }
  for (int y = 0; y < reference_color.height(); ++y) {
    for (int x = 0; x < width; ++x) {
      if (reference_depth.value(x, y) != candidate_depth.value(x, y)) {
        FAIL() << hashes.str() << "depth differs first at (" << x << ", " << y
               << "): " << reference_depth.value(x, y) << " vs " << candidate_depth.value(x, y);
      }
    }
  }
}

}  // namespace gazelight::test
