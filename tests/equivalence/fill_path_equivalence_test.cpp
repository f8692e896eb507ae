// Every fill path produces the scalar reference's bits: random triangles under every render state
// combination and pixel format, compared byte for byte (colour and depth).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <sstream>
#include <vector>

#include "gazelight/raster/rasterizer.hpp"

namespace gazelight::raster {
namespace {

struct Frame {
  ColorBuffer color;
  DepthBuffer depth;
};

std::vector<ClipVertex> random_triangles(std::mt19937& rng, int count, float reach) {
  std::uniform_real_distribution<float> position(-reach, reach);
  std::uniform_real_distribution<float> depth(-1.2f, 1.2f);
  std::uniform_real_distribution<float> w(0.3f, 3.0f);
  std::uniform_real_distribution<float> unit(-0.2f, 1.2f);  // colours outside [0, 1] exercise clamping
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

Texture checker_texture() {
  std::vector<Rgba8> texels;
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const auto v = static_cast<uint8_t>(((x ^ y) & 1) ? 230 : 40);
      texels.push_back(
          {v, static_cast<uint8_t>(x * 16), static_cast<uint8_t>(y * 16), static_cast<uint8_t>(x * 15)});
    }
  }
  return Texture(16, 16, std::move(texels));
}

std::string describe(const RenderState& s, PixelFormat format) {
  std::ostringstream out;
  out << pixel_format_name(format) << " depth_test=" << s.depth_test
      << " func=" << static_cast<int>(s.depth_func) << " write=" << s.depth_write
      << " blend=" << static_cast<int>(s.blend) << " texture=" << (s.texture != nullptr)
      << " env=" << static_cast<int>(s.tex_env) << " secondary=" << s.secondary_color
      << " cull=" << static_cast<int>(s.cull) << " two_sided=" << s.two_sided;
  return out.str();
}

void expect_identical(const Frame& reference, const Frame& candidate, const std::string& what) {
  const auto a = reference.color.bytes();
  const auto b = candidate.color.bytes();
  ASSERT_EQ(a.size(), b.size());
  const int bpp = bytes_per_pixel(reference.color.format());
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) {
      const size_t pixel = i / bpp;
      FAIL() << what << ": colour differs first at pixel (" << pixel % reference.color.width() << ", "
             << pixel / reference.color.width() << ") byte " << i % bpp << ": " << int{a[i]} << " vs "
             << int{b[i]};
    }
  }
  for (int y = 0; y < reference.color.height(); ++y) {
    for (int x = 0; x < reference.color.width(); ++x) {
      if (reference.depth.value(x, y) != candidate.depth.value(x, y)) {
        FAIL() << what << ": depth differs first at (" << x << ", " << y
               << "): " << reference.depth.value(x, y) << " vs " << candidate.depth.value(x, y);
      }
    }
  }
}

Frame render(const RenderState& state, PixelFormat format, const std::vector<ClipVertex>& vertices, int width,
             int height) {
  Frame frame{ColorBuffer(width, height, format), DepthBuffer(width, height)};
  frame.color.clear({30, 60, 90, 200});
  frame.depth.clear(0.75);
  draw_triangles(state, vertices, RenderTarget{frame.color.view(), frame.depth.view()});
  return frame;
}

TEST(FillPathEquivalence, RandomTrianglesUnderEveryState) {
  std::mt19937 rng(20261213);
  const Texture texture = checker_texture();
  constexpr int kWidth = 67;  // not a multiple of any lane count
  constexpr int kHeight = 45;
  int combinations = 0;
  for (PixelFormat format : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    for (int func = 0; func < 8; ++func) {
      for (int variant = 0; variant < 6; ++variant) {
        RenderState state;
        state.viewport = {-3, 2, kWidth + 5, kHeight - 4};
        state.scissor_enabled = variant % 3 == 2;
        state.scissor = {5, 3, 50, 30};
        state.depth_test = variant != 5;
        state.depth_func = static_cast<DepthFunc>(func);
        state.depth_write = variant % 2 == 0;
        state.blend = static_cast<BlendMode>(variant % 3);
        state.texture = variant >= 3 ? &texture : nullptr;
        state.sampler.filter = variant == 4 ? TextureFilter::kBilinear : TextureFilter::kNearest;
        state.sampler.wrap_s = variant == 3 ? TextureWrap::kClampToEdge : TextureWrap::kRepeat;
        state.tex_env = static_cast<TexEnv>(func % 3);
        state.secondary_color = func % 2 == 1;
        state.cull = static_cast<CullMode>(variant % 3);
        state.two_sided = variant == 1;
        const std::vector<ClipVertex> vertices = random_triangles(rng, 40, variant == 2 ? 6.0f : 1.3f);
        RenderState scalar = state;
        scalar.fill_path = FillPath::kScalar;
        RenderState vector = state;
        vector.fill_path = FillPath::kVector;
        expect_identical(render(scalar, format, vertices, kWidth, kHeight),
                         render(vector, format, vertices, kWidth, kHeight), describe(state, format));
        ++combinations;
      }
    }
  }
  EXPECT_EQ(combinations, 3 * 8 * 6);
}

TEST(FillPathEquivalence, TenThousandSmallAndLargeTriangles) {
  std::mt19937 rng(7);
  RenderState state;
  state.viewport = {0, 0, 320, 240};
  std::vector<ClipVertex> vertices = random_triangles(rng, 9000, 1.1f);
  const std::vector<ClipVertex> large = random_triangles(rng, 1000, 40.0f);  // guard band and beyond
  vertices.insert(vertices.end(), large.begin(), large.end());
  RenderState scalar = state;
  scalar.fill_path = FillPath::kScalar;
  RenderState vector = state;
  vector.fill_path = FillPath::kVector;
  expect_identical(render(scalar, PixelFormat::kXrgb8888, vertices, 320, 240),
                   render(vector, PixelFormat::kXrgb8888, vertices, 320, 240), "10,000 triangles");
}

}  // namespace
}  // namespace gazelight::raster
