// Texture sampling (nearest, bilinear, repeat, clamp) and GL's texture environment modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "gazelight/raster/tile_renderer.hpp"
#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

// A 4 × 2 texture whose texel (x, y) has red 10·x + 1, green 100·y + 7.
Texture labelled_texture() {
  std::vector<Rgba8> texels;
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      texels.push_back({static_cast<uint8_t>(10 * x + 1), static_cast<uint8_t>(100 * y + 7), 50, 255});
    }
  }
  return Texture(4, 2, texels);
}

Sampler sampler(TextureFilter filter, TextureWrap wrap) {
  Sampler s;
  s.filter = filter;
  s.wrap_s = wrap;
  s.wrap_t = wrap;
  return s;
}

TEST(Texture, HoldsItsTexelsRowByRow) {
  const Texture t = labelled_texture();
  EXPECT_EQ(t.width(), 4);
  EXPECT_EQ(t.height(), 2);
  EXPECT_FALSE(t.empty());
  EXPECT_EQ(t.texel(3, 1), (Rgba8{31, 107, 50, 255}));
  EXPECT_TRUE(Texture().empty());
}

TEST(Texture, NearestTakesFloorOfScaledCoordinates) {
  const Texture t = labelled_texture();
  const Sampler s = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      const auto fx = static_cast<float>(x);
      const auto fy = static_cast<float>(y);
      EXPECT_EQ(sample(t, s, (fx + 0.5f) / 4.0f, (fy + 0.5f) / 2.0f), t.texel(x, y));
      EXPECT_EQ(sample(t, s, fx / 4.0f, fy / 2.0f), t.texel(x, y)) << "a texel's lower edge belongs to it";
    }
  }
  EXPECT_EQ(sample(t, s, 0.2499f, 0.0f), t.texel(0, 0));
  EXPECT_EQ(sample(t, s, 0.2501f, 0.0f), t.texel(1, 0));
}

TEST(Texture, NearestRepeatWrapsBothWays) {
  const Texture t = labelled_texture();
  const Sampler s = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  EXPECT_EQ(sample(t, s, 1.0f, 0.0f), t.texel(0, 0));
  EXPECT_EQ(sample(t, s, 2.3f, 0.75f), t.texel(1, 1));  // floor(9.2) mod 4 = 1
  EXPECT_EQ(sample(t, s, -0.1f, -0.25f), t.texel(3, 1));  // floor(−0.4) = −1 → 3; floor(−0.5) = −1 → 1
  EXPECT_EQ(sample(t, s, -1.0f, -2.0f), t.texel(0, 0));
  EXPECT_EQ(sample(t, s, -3.9f, 5.2f), t.texel(0, 0));  // floor(−15.6) = −16 → 0; floor(10.4) = 10 → 0
}

TEST(Texture, NearestClampToEdgeStaysOnTheBorder) {
  const Texture t = labelled_texture();
  const Sampler s = sampler(TextureFilter::kNearest, TextureWrap::kClampToEdge);
  EXPECT_EQ(sample(t, s, 1.0f, 1.0f), t.texel(3, 1));
  EXPECT_EQ(sample(t, s, 7.0f, -3.0f), t.texel(3, 0));
  EXPECT_EQ(sample(t, s, -0.1f, 0.99f), t.texel(0, 1));
}

TEST(Texture, WrapModesAreIndependentPerAxis) {
  const Texture t = labelled_texture();
  Sampler s;
  s.wrap_s = TextureWrap::kRepeat;
  s.wrap_t = TextureWrap::kClampToEdge;
  EXPECT_EQ(sample(t, s, 1.1f, 1.6f), t.texel(0, 1));
  s.wrap_s = TextureWrap::kClampToEdge;
  s.wrap_t = TextureWrap::kRepeat;
  EXPECT_EQ(sample(t, s, 1.1f, 1.6f), t.texel(3, 1));
}

// Bilinear around (s·W − ½, t·H − ½): exact at texel centres, weights in 1/256 steps between them.
TEST(Texture, BilinearIsExactAtTexelCentresAndBlendsBetween) {
  const Texture t(
      2, 2, {Rgba8{0, 0, 0, 0}, Rgba8{255, 100, 20, 255}, Rgba8{0, 200, 40, 255}, Rgba8{255, 255, 255, 255}});
  const Sampler s = sampler(TextureFilter::kBilinear, TextureWrap::kClampToEdge);
  EXPECT_EQ(sample(t, s, 0.25f, 0.25f), t.texel(0, 0));
  EXPECT_EQ(sample(t, s, 0.75f, 0.25f), t.texel(1, 0));
  EXPECT_EQ(sample(t, s, 0.75f, 0.75f), t.texel(1, 1));
  // Half way in s between texel (0,0) and (1,0).
  const Rgba8 mid = sample(t, s, 0.5f, 0.25f);
  EXPECT_NEAR(mid.r, 128, 1);
  EXPECT_NEAR(mid.g, 50, 1);
  EXPECT_NEAR(mid.b, 10, 1);
  EXPECT_NEAR(mid.a, 128, 1);
  // A quarter of the way: weights 3/4 and 1/4.
  const Rgba8 quarter = sample(t, s, 0.375f, 0.25f);
  EXPECT_NEAR(quarter.r, 64, 1);
  EXPECT_NEAR(quarter.g, 25, 1);
  // The centre of the texture blends all four equally.
  const Rgba8 centre = sample(t, s, 0.5f, 0.5f);
  EXPECT_NEAR(centre.r, 128, 1);
  EXPECT_NEAR(centre.g, 139, 1);  // (0 + 100 + 200 + 255) / 4 = 138.75
  EXPECT_NEAR(centre.b, 79, 1);   // (0 + 20 + 40 + 255) / 4 = 78.75
}

// sample_fixed()'s bilinear filter against its definition written out here: the 2 × 2 texels
// around (u − 128, v − 128) in 1/256 texel, two 8-bit lerps across, each rounded, one down.
TEST(Texture, SampleFixedBilinearIsThreeRoundedLerps) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<Rgba8> texels;
  for (int i = 0; i < 16; ++i) {
    texels.push_back({static_cast<uint8_t>(byte(rng)), static_cast<uint8_t>(byte(rng)),
                      static_cast<uint8_t>(byte(rng)), static_cast<uint8_t>(byte(rng))});
  }
  const Texture t(4, 4, texels);
  Sampler s;
  s.filter = TextureFilter::kBilinear;
  auto lerp = [](int a, int b, int w) { return (a * (256 - w) + b * w + 128) >> 8; };
  std::uniform_int_distribution<int32_t> coordinate(-4096, 4096 + 1023);
  for (int i = 0; i < 2000; ++i) {
    const int32_t u = coordinate(rng);
    const int32_t v = coordinate(rng);
    const int32_t us = u - 128;
    const int32_t vs = v - 128;
    const int x0 = ((us >> 8) % 4 + 4) % 4;
    const int y0 = ((vs >> 8) % 4 + 4) % 4;
    const int x1 = (x0 + 1) % 4;
    const int y1 = (y0 + 1) % 4;
    const int wx = us & 255;
    const int wy = vs & 255;
    const Rgba8 got = sample_fixed(t, s, u, v);
    for (int ch = 0; ch < 4; ++ch) {
      auto c = [&](int x, int y) {
        const Rgba8& texel = t.texel(x, y);
        const uint8_t channels[4] = {texel.r, texel.g, texel.b, texel.a};
        return static_cast<int>(channels[ch]);
      };
      const int expected = lerp(lerp(c(x0, y0), c(x1, y0), wx), lerp(c(x0, y1), c(x1, y1), wx), wy);
      const uint8_t got_channels[4] = {got.r, got.g, got.b, got.a};
      ASSERT_EQ(got_channels[ch], expected) << "u " << u << " v " << v << " channel " << ch;
    }
  }
}

// sample_fixed()'s nearest filter takes the texel holding (u, v), its lower edges included.
TEST(Texture, SampleFixedNearestTakesTheTexelHoldingTheCoordinate) {
  const Texture t = labelled_texture();
  const Sampler s;  // nearest, repeat
  EXPECT_EQ(sample_fixed(t, s, 0, 0), t.texel(0, 0));
  EXPECT_EQ(sample_fixed(t, s, 255, 255), t.texel(0, 0));
  EXPECT_EQ(sample_fixed(t, s, 256, 256), t.texel(1, 1));
  EXPECT_EQ(sample_fixed(t, s, -1, 0), t.texel(3, 0)) << "just below 0 wraps to the last texel";
  EXPECT_EQ(sample_fixed(t, s, 4 * 256 + 3 * 256, 2 * 256 + 1), t.texel(3, 0)) << "whole periods vanish";
}

TEST(Texture, BilinearClampReadsOnlyTheEdgeTexelAtTheBorder) {
  const Texture t = labelled_texture();
  const Sampler s = sampler(TextureFilter::kBilinear, TextureWrap::kClampToEdge);
  EXPECT_EQ(sample(t, s, 0.0f, 0.0f), t.texel(0, 0));
  EXPECT_EQ(sample(t, s, 1.0f, 1.0f), t.texel(3, 1));
  EXPECT_EQ(sample(t, s, -5.0f, 9.0f), t.texel(0, 1));
}

TEST(Texture, BilinearRepeatBlendsAcrossTheSeam) {
  const Texture t(2, 1, {Rgba8{0, 0, 0, 255}, Rgba8{200, 0, 0, 255}});
  const Sampler s = sampler(TextureFilter::kBilinear, TextureWrap::kRepeat);
  // s = 0 lies half way between texel 1 (wrapped) and texel 0.
  EXPECT_NEAR(sample(t, s, 0.0f, 0.5f).r, 100, 1);
  EXPECT_NEAR(sample(t, s, 1.0f, 0.5f).r, 100, 1);
  const Sampler clamped = sampler(TextureFilter::kBilinear, TextureWrap::kClampToEdge);
  EXPECT_EQ(sample(t, clamped, 0.0f, 0.5f).r, 0);
}

TEST(Texture, NonFiniteAndHugeCoordinatesAreSafe) {
  const Texture t = labelled_texture();
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear}) {
    for (TextureWrap wrap : {TextureWrap::kRepeat, TextureWrap::kClampToEdge}) {
      const Sampler s = sampler(filter, wrap);
      EXPECT_EQ(sample(t, s, nan, 0.5f), t.texel(0, 0));
      EXPECT_EQ(sample(t, s, 0.5f, inf), t.texel(0, 0));
      EXPECT_EQ(sample(t, s, -inf, -inf), t.texel(0, 0));
      // Large but finite, beyond ±2^22 texels: read as coordinate 0 on that axis, without overflow
      // (UBSan checks).
      for (float big : {1e30f, -1e30f, 3e9f, -3e9f, 16777216.0f}) {
        EXPECT_EQ(sample(t, s, big, big), sample_fixed(t, s, 0, 0)) << big;
        EXPECT_EQ(sample(t, s, big, 0.625f), sample_fixed(t, s, 0, 320))
            << big << ": t = 0.625 is 320/256 texels";
      }
    }
  }
}

// Texturing through draw_triangles: texel row 0 is t = 0, and a quad with t = 0 along its top edge
// shows row 0 at the top.
TEST(Texture, MappedOntoAQuadWithRowZeroAtTEqualsZero) {
  constexpr int kSize = 64;
  std::vector<Rgba8> texels;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      texels.push_back({static_cast<uint8_t>(60 * x), static_cast<uint8_t>(60 * y), 255, 255});
    }
  }
  const Texture t(4, 4, texels);
  const auto v = [&](double x, double y, float s, float tt) {
    ClipVertex vertex = window_vertex(x, y, kSize, kSize);
    vertex.uv = {s, tt};
    return vertex;
  };
  const std::vector<ClipVertex> quad = {v(0, 0, 0, 0), v(64, 0, 1, 0),  v(64, 64, 1, 1),
                                        v(0, 0, 0, 0), v(64, 64, 1, 1), v(0, 64, 0, 1)};
  RenderState state = plain_state(kSize, kSize);
  state.texture = &t;
  state.tex_env = TexEnv::kReplace;
  Canvas canvas(kSize, kSize);
  draw_triangles(state, quad, canvas.target());
  for (int by = 0; by < 4; ++by) {
    for (int bx = 0; bx < 4; ++bx) {
      for (int y = by * 16 + 1; y < by * 16 + 15; ++y) {
        for (int x = bx * 16 + 1; x < bx * 16 + 15; ++x) {
          ASSERT_EQ(canvas.pixel(x, y), t.texel(bx, by)) << "pixel " << x << "," << y;
        }
      }
    }
  }
}

// The rasterizer computes with denormals flushed to zero (raster/src/flush_denormals.hpp), as ARMv7's
// NEON lanes do, on every path: texture coordinates of −1000 × the smallest denormal are −0, so they
// sample texel (0, 0); kept, they would fall just below 0 and wrap to the last texel (3, 1).
TEST(Texture, DenormalCoordinatesAreZeroOnEveryPath) {
  constexpr int kSide = 16;
  const Texture t = labelled_texture();
  const Sampler nearest_repeat = sampler(TextureFilter::kNearest, TextureWrap::kRepeat);
  const float tiny = -1000.0f * std::numeric_limits<float>::denorm_min();
  ASSERT_EQ(std::fpclassify(tiny), FP_SUBNORMAL);
  ASSERT_EQ(sample(t, nearest_repeat, tiny, tiny), t.texel(3, 1))
      << "outside a draw the caller's floating-point mode applies (IEEE denormals here)";
  const auto v = [&](double x, double y) {
    ClipVertex vertex = window_vertex(x, y, kSide, kSide);
    vertex.uv = {tiny, tiny};
    return vertex;
  };
  const std::vector<ClipVertex> quad = {v(0, 0), v(kSide, 0),     v(kSide, kSide),
                                        v(0, 0), v(kSide, kSide), v(0, kSide)};
  RenderState state = plain_state(kSide, kSide);
  state.texture = &t;
  state.sampler = nearest_repeat;
  state.tex_env = TexEnv::kReplace;
  Result<std::unique_ptr<TileRenderer>> tiles = TileRenderer::create(TileRendererOptions{});
  ASSERT_TRUE(tiles.ok()) << tiles.error().message;
  for (FillPath path : {FillPath::kScalar, FillPath::kVector}) {
    state.fill_path = path;
    for (bool binned : {false, true}) {
      Canvas canvas(kSide, kSide);
      if (binned) {
        tiles.value()->begin(canvas.target());
        tiles.value()->submit(state, quad);
        tiles.value()->flush();
      } else {
        draw_triangles(state, quad, canvas.target());
      }
      for (int y = 0; y < kSide; ++y) {
        for (int x = 0; x < kSide; ++x) {
          ASSERT_EQ(canvas.pixel(x, y), t.texel(0, 0))
              << (path == FillPath::kScalar ? "scalar" : "vector") << (binned ? " binned" : " immediate")
              << " pixel " << x << "," << y;
        }
      }
    }
  }
  EXPECT_EQ(sample(t, nearest_repeat, tiny, tiny), t.texel(3, 1)) << "the draw restored the caller's mode";
}

// GL 1.5 table 3.22 for an RGBA texture, with Cf the fragment colour and Ct the texel.
TEST(Texture, EnvironmentModesFollowGl) {
  constexpr int kSize = 8;
  const Rgba8 texel{200, 100, 50, 128};
  const Texture t(1, 1, {texel});
  const glm::vec4 cf{0.5f, 1.0f, 0.25f, 0.75f};
  const std::vector<ClipVertex> tri = {window_vertex(0, 0, kSize, kSize, cf),
                                       window_vertex(16, 0, kSize, kSize, cf),
                                       window_vertex(0, 16, kSize, kSize, cf)};
  const double ct[4] = {200 / 255.0, 100 / 255.0, 50 / 255.0, 128 / 255.0};
  const double f[4] = {cf.r, cf.g, cf.b, cf.a};
  struct Case {
    TexEnv env;
    double expected[4];
  };
  const Case cases[] = {
      {TexEnv::kReplace, {ct[0], ct[1], ct[2], ct[3]}},
      {TexEnv::kModulate, {f[0] * ct[0], f[1] * ct[1], f[2] * ct[2], f[3] * ct[3]}},
      {TexEnv::kDecal,
       {f[0] * (1 - ct[3]) + ct[0] * ct[3], f[1] * (1 - ct[3]) + ct[1] * ct[3],
        f[2] * (1 - ct[3]) + ct[2] * ct[3], f[3]}},
  };
  for (const Case& c : cases) {
    RenderState state = plain_state(kSize, kSize);
    state.texture = &t;
    state.tex_env = c.env;
    Canvas canvas(kSize, kSize);
    draw_triangles(state, tri, canvas.target());
    const Rgba8 p = canvas.pixel(2, 2);
    const int got[4] = {p.r, p.g, p.b, p.a};
    for (int ch = 0; ch < 4; ++ch) {
      EXPECT_NEAR(got[ch], c.expected[ch] * 255.0, 1.0)
          << "tex env " << static_cast<int>(c.env) << " channel " << ch;
    }
  }
}

TEST(Texture, NullTextureDisablesTexturing) {
  constexpr int kSize = 8;
  const glm::vec4 cf{0.0f, 1.0f, 0.0f, 1.0f};
  const std::vector<ClipVertex> tri = {window_vertex(0, 0, kSize, kSize, cf),
                                       window_vertex(16, 0, kSize, kSize, cf),
                                       window_vertex(0, 16, kSize, kSize, cf)};
  RenderState state = plain_state(kSize, kSize);
  state.tex_env = TexEnv::kReplace;
  Canvas canvas(kSize, kSize);
  draw_triangles(state, tri, canvas.target());
  EXPECT_EQ(canvas.pixel(1, 1), (Rgba8{0, 255, 0, 255}));
}

}  // namespace
}  // namespace gazelight::raster::testing
