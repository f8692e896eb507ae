// The per-fragment operations beyond the common ones: fog, the alpha test (and its effect on
// depth), polygon offset, blending with any pair of GL factors, the logic op and the colour write
// mask — each against GL's equations written out here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "gazelight/raster/fill_kernels.hpp"
#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kOpsSize = 8;
constexpr uint64_t kOpsPixels = uint64_t{kOpsSize} * kOpsSize;

// A quad covering the whole target with one colour, at NDC depth `z_ndc`.
std::vector<ClipVertex> covering_quad(glm::vec4 color, double z_ndc = 0.0) {
  const auto v = [&](double x, double y) { return window_vertex(x, y, kOpsSize, kOpsSize, color, z_ndc); };
  return {v(0, 0), v(kOpsSize, 0), v(kOpsSize, kOpsSize), v(0, 0), v(kOpsSize, kOpsSize), v(0, kOpsSize)};
}

glm::vec4 from_unorm8(Rgba8 c) {
  return glm::vec4(c.r, c.g, c.b, c.a) / 255.0f;
}

constexpr AlphaFunc kAllFuncs[] = {AlphaFunc::kNever,    AlphaFunc::kLess,    AlphaFunc::kLequal,
                                   AlphaFunc::kEqual,    AlphaFunc::kGreater, AlphaFunc::kGequal,
                                   AlphaFunc::kNotequal, AlphaFunc::kAlways};

TEST(AlphaTest, EveryFunctionComparesTheFragmentAlphaWithTheReference) {
  // References on and between the 8-bit levels; fragment alphas around them.
  const double references[] = {0.0, 100.0 / 255.0, 0.5, 0.9, 1.0};
  const int alphas[] = {0, 99, 100, 101, 127, 128, 229, 230, 255};
  for (const FillPath path : {FillPath::kScalar, FillPath::kVector}) {
    for (const AlphaFunc func : kAllFuncs) {
      for (const double reference : references) {
        for (const int alpha : alphas) {
          Canvas canvas(kOpsSize, kOpsSize);
          canvas.clear({0, 0, 0, 0});
          RenderState state = plain_state(kOpsSize, kOpsSize);
          state.fill_path = path;
          state.alpha_test = true;
          state.alpha_func = func;
          state.alpha_reference = alpha_reference_from_unit(static_cast<float>(reference));
          const Rgba8 color{200, 40, 90, static_cast<uint8_t>(alpha)};
          DrawStats stats;
          draw_triangles(state, covering_quad(from_unorm8(color)), canvas.target(), &stats);
          const bool expected = gl_compare(func, alpha / 255.0, reference);
          SCOPED_TRACE("func " + std::to_string(static_cast<int>(func)) + ", reference " +
                       std::to_string(reference) + ", alpha " + std::to_string(alpha));
          EXPECT_EQ(stats.fragments_written, expected ? kOpsPixels : 0u);
          EXPECT_EQ(canvas.pixel(3, 5).r, expected ? 200 : 0);
          EXPECT_EQ(canvas.pixel(3, 5).a, expected ? alpha : 0);
        }
      }
    }
  }
}

TEST(AlphaTest, TheReferenceIsClampedAndRoundedToAFractionOfALevel) {
  EXPECT_EQ(alpha_reference_from_unit(0.0f), 0);
  EXPECT_EQ(alpha_reference_from_unit(-2.0f), 0);
  EXPECT_EQ(alpha_reference_from_unit(std::nanf("")), 0);
  EXPECT_EQ(alpha_reference_from_unit(1.0f), 255 * 256);
  EXPECT_EQ(alpha_reference_from_unit(7.0f), 255 * 256);
  EXPECT_EQ(alpha_reference_from_unit(0.5f), 32640) << "0.5 · 255 · 256";
  EXPECT_EQ(alpha_reference_from_unit(100.0f / 255.0f), 100 * 256) << "exactly on level 100";
}

TEST(AlphaTest, DiscardedFragmentsWriteNeitherColourNorDepth) {
  Canvas canvas(kOpsSize, kOpsSize);
  canvas.clear({10, 20, 30, 40}, 1.0);
  RenderState state = plain_state(kOpsSize, kOpsSize);
  state.depth_test = true;
  state.depth_write = true;
  state.alpha_test = true;
  state.alpha_func = AlphaFunc::kGreater;
  state.alpha_reference = alpha_reference_from_unit(0.5f);
  const RenderTarget target = canvas.target();
  const uint32_t cleared_depth = canvas.depth(2, 2);

  // Nearer, but transparent: discarded, so the depth buffer still holds the clear value.
  draw_triangles(state, covering_quad({1, 1, 1, 0.25f}, -0.5), target);
  EXPECT_EQ(canvas.depth(2, 2), cleared_depth);
  EXPECT_EQ(canvas.pixel(2, 2).r, 10);

  // Farther and opaque: drawn, since the discarded quad left no depth behind.
  draw_triangles(state, covering_quad({0, 1, 0, 1}, 0.5), target);
  EXPECT_EQ(canvas.pixel(2, 2).g, 255);
  EXPECT_EQ(canvas.depth(2, 2), expected_stored_depth(window_depth(0.5)));

  // Behind what is there now and opaque: the depth test still discards it.
  draw_triangles(state, covering_quad({0, 0, 1, 1}, 0.75), target);
  EXPECT_EQ(canvas.pixel(2, 2).b, 0);
}

double factor(BlendFactor f, int channel, const double s[4], const double d[4]) {
  switch (f) {
    case BlendFactor::kZero:
      return 0;
    case BlendFactor::kOne:
      return 1;
    case BlendFactor::kSrcColor:
      return s[channel];
    case BlendFactor::kOneMinusSrcColor:
      return 1 - s[channel];
    case BlendFactor::kDstColor:
      return d[channel];
    case BlendFactor::kOneMinusDstColor:
      return 1 - d[channel];
    case BlendFactor::kSrcAlpha:
      return s[3];
    case BlendFactor::kOneMinusSrcAlpha:
      return 1 - s[3];
    case BlendFactor::kDstAlpha:
      return d[3];
    case BlendFactor::kOneMinusDstAlpha:
      return 1 - d[3];
    case BlendFactor::kSrcAlphaSaturate:
      return channel == 3 ? 1 : std::min(s[3], 1 - d[3]);
  }
  return 0;
}

TEST(BlendFactors, EveryPairFollowsGLsBlendEquation) {
  const Rgba8 source{200, 64, 13, 96};
  const Rgba8 destination{30, 180, 250, 170};
  constexpr int kFactors = static_cast<int>(BlendFactor::kSrcAlphaSaturate) + 1;
  for (const PixelFormat format : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888}) {
    for (int sf = 0; sf < kFactors; ++sf) {
      for (int df = 0; df < kFactors; ++df) {
        Canvas canvas(kOpsSize, kOpsSize, format);
        canvas.clear(destination);
        const Rgba8 stored = canvas.pixel(1, 1);  // XRGB8888 holds no alpha: it reads as 1
        RenderState state = plain_state(kOpsSize, kOpsSize);
        state.blend = BlendMode::kFactors;
        state.blend_source = static_cast<BlendFactor>(sf);
        state.blend_destination = static_cast<BlendFactor>(df);
        draw_triangles(state, covering_quad(from_unorm8(source)), canvas.target());
        const double s[4] = {source.r / 255.0, source.g / 255.0, source.b / 255.0, source.a / 255.0};
        const double d[4] = {stored.r / 255.0, stored.g / 255.0, stored.b / 255.0, stored.a / 255.0};
        const Rgba8 got = canvas.pixel(4, 4);
        const int channels[4] = {got.r, got.g, got.b, got.a};
        const int checked = format == PixelFormat::kRgba8888 ? 4 : 3;
        for (int c = 0; c < checked; ++c) {
          const double exact =
              s[c] * factor(state.blend_source, c, s, d) + d[c] * factor(state.blend_destination, c, s, d);
          const int expected = static_cast<int>(std::lround(std::min(1.0, exact) * 255.0));
          EXPECT_EQ(channels[c], expected)
              << pixel_format_name(format) << " factors " << sf << ", " << df << " channel " << c;
        }
      }
    }
  }
}

TEST(BlendFactors, TheCommonPairsDrawWhatTheirOwnModesDraw) {
  // A Gouraud triangle sweeps many source values over a gradient of destination values.
  const std::vector<ClipVertex> triangle = {
      window_vertex(0, 0, kOpsSize, kOpsSize, {1, 0.2f, 0, 0.1f}),
      window_vertex(kOpsSize, 0, kOpsSize, kOpsSize, {0, 1, 0.3f, 0.9f}),
      window_vertex(0, kOpsSize, kOpsSize, kOpsSize, {0.4f, 0, 1, 0.6f})};
  struct Pair {
    BlendMode mode;
    BlendFactor source;
    BlendFactor destination;
  };
  for (const Pair pair : {Pair{BlendMode::kAlpha, BlendFactor::kSrcAlpha, BlendFactor::kOneMinusSrcAlpha},
                          Pair{BlendMode::kAdditive, BlendFactor::kOne, BlendFactor::kOne},
                          Pair{BlendMode::kOff, BlendFactor::kOne, BlendFactor::kZero}}) {
    Canvas by_mode(kOpsSize, kOpsSize);
    Canvas by_factors(kOpsSize, kOpsSize);
    for (Canvas* canvas : {&by_mode, &by_factors}) {
      canvas->clear({90, 160, 220, 128});
      const std::vector<ClipVertex> backdrop = covering_quad({0.8f, 0.5f, 0.1f, 0.7f});
      draw_triangles(plain_state(kOpsSize, kOpsSize), backdrop, canvas->target());
    }
    RenderState mode_state = plain_state(kOpsSize, kOpsSize);
    mode_state.blend = pair.mode;
    draw_triangles(mode_state, triangle, by_mode.target());
    RenderState factor_state = plain_state(kOpsSize, kOpsSize);
    factor_state.blend = BlendMode::kFactors;
    factor_state.blend_source = pair.source;
    factor_state.blend_destination = pair.destination;
    draw_triangles(factor_state, triangle, by_factors.target());
    for (int y = 0; y < kOpsSize; ++y) {
      for (int x = 0; x < kOpsSize; ++x) {
        const Rgba8 a = by_mode.pixel(x, y);
        const Rgba8 b = by_factors.pixel(x, y);
        EXPECT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a)
            << "mode " << static_cast<int>(pair.mode) << " at " << x << ", " << y;
      }
    }
  }
}

TEST(ColorWriteMask, ChannelsLeftOutKeepWhatTheTargetHolds) {
  const Rgba8 stored{11, 122, 233, 44};
  const Rgba8 drawn{250, 5, 128, 201};
  for (const PixelFormat format : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    for (int mask = 0; mask <= kWriteAll; ++mask) {
      Canvas canvas(kOpsSize, kOpsSize, format);
      canvas.clear(stored);
      const Rgba8 before = canvas.pixel(2, 6);
      Canvas unmasked(kOpsSize, kOpsSize, format);
      unmasked.clear(drawn);
      const Rgba8 all = unmasked.pixel(2, 6);  // `drawn` as the format stores it
      RenderState state = plain_state(kOpsSize, kOpsSize);
      state.color_write_mask = static_cast<uint8_t>(mask);
      DrawStats stats;
      draw_triangles(state, covering_quad(from_unorm8(drawn)), canvas.target(), &stats);
      const Rgba8 got = canvas.pixel(2, 6);
      SCOPED_TRACE(std::string(pixel_format_name(format)) + " mask " + std::to_string(mask));
      EXPECT_EQ(got.r, (mask & kWriteRed) != 0 ? all.r : before.r);
      EXPECT_EQ(got.g, (mask & kWriteGreen) != 0 ? all.g : before.g);
      EXPECT_EQ(got.b, (mask & kWriteBlue) != 0 ? all.b : before.b);
      if (format == PixelFormat::kRgba8888) {
        EXPECT_EQ(got.a, (mask & kWriteAlpha) != 0 ? all.a : before.a);
      }
      EXPECT_EQ(stats.fragments_written, kOpsPixels);
      EXPECT_TRUE(canvas.guards_intact());
    }
  }
}

TEST(Fog, TheColourMovesTowardsTheFogColourByTheFactor) {
  const Rgba8 drawn{240, 120, 10, 77};
  const Rgba8 fog{20, 200, 160, 255};
  for (const float factor : {0.0f, 0.25f, 0.5f, 1.0f}) {
    Canvas canvas(kOpsSize, kOpsSize);
    canvas.clear({0, 0, 0, 0});
    RenderState state = plain_state(kOpsSize, kOpsSize);
    state.fog = true;
    state.fog_color = fog;
    std::vector<ClipVertex> quad = covering_quad(from_unorm8(drawn));
    for (ClipVertex& v : quad) v.fog = factor;
    draw_triangles(state, quad, canvas.target());
    const double f = std::lround(factor * 255.0) / 255.0;  // the factor as an 8-bit level
    auto expected = [&](int c, int fog_c) {
      return static_cast<int>(std::lround(f * c + (1.0 - f) * fog_c));
    };
    const Rgba8 got = canvas.pixel(5, 2);
    SCOPED_TRACE("factor " + std::to_string(factor));
    EXPECT_EQ(got.r, expected(drawn.r, fog.r));
    EXPECT_EQ(got.g, expected(drawn.g, fog.g));
    EXPECT_EQ(got.b, expected(drawn.b, fog.b));
    EXPECT_EQ(got.a, drawn.a) << "fog leaves alpha alone";
  }
}

TEST(Fog, TheFactorIsInterpolatedAcrossTheTriangle) {
  // Fog factor 1 on the left edge, 0 on the right: the colour runs from the fragment's to the fog's.
  Canvas canvas(kOpsSize * 4, kOpsSize);
  RenderState state = plain_state(kOpsSize * 4, kOpsSize);
  state.fog = true;
  state.fog_color = {0, 0, 255, 255};
  std::vector<ClipVertex> quad = covering_quad({1, 0, 0, 1});
  for (ClipVertex& v : quad) v.fog = v.clip.x < 0.0f ? 1.0f : 0.0f;
  draw_triangles(state, quad, canvas.target());
  int previous_red = 256;
  for (int x = 0; x < kOpsSize * 4; ++x) {
    const Rgba8 p = canvas.pixel(x, 3);
    EXPECT_LT(p.r, previous_red) << "red falls from left to right, at " << x;
    EXPECT_NEAR(p.r + p.b, 255, 1) << "the two colours share the pixel, at " << x;
    previous_red = p.r;
  }
}

uint8_t gl_logic_op(int op, uint8_t s, uint8_t d) {
  const unsigned results[16] = {0u,       s & d,    s & ~d, s,      ~s & d, d,      s ^ d,    s | d,
                                ~(s | d), ~(s ^ d), ~d,     s | ~d, ~s,     ~s | d, ~(s & d), 0xFFu};
  return static_cast<uint8_t>(results[op] & 0xFFu);
}

TEST(LogicOp, EveryOpCombinesTheStoredBits) {
  const Rgba8 stored{0x3C, 0xA5, 0x0F, 0x81};
  const Rgba8 drawn{0x55, 0xF0, 0x99, 0x42};
  for (int op = 0; op < 16; ++op) {
    Canvas canvas(kOpsSize, kOpsSize);
    canvas.clear(stored);
    RenderState state = plain_state(kOpsSize, kOpsSize);
    state.logic_op = static_cast<LogicOp>(op);
    // The logic op replaces blending; kCopy is no logic op (GL ES turns blending off for it).
    state.blend = state.logic_op == LogicOp::kCopy ? BlendMode::kOff : BlendMode::kAlpha;
    draw_triangles(state, covering_quad(from_unorm8(drawn)), canvas.target());
    const Rgba8 got = canvas.pixel(6, 1);
    SCOPED_TRACE("op " + std::to_string(op));
    EXPECT_EQ(got.r, gl_logic_op(op, drawn.r, stored.r));
    EXPECT_EQ(got.g, gl_logic_op(op, drawn.g, stored.g));
    EXPECT_EQ(got.b, gl_logic_op(op, drawn.b, stored.b));
    EXPECT_EQ(got.a, gl_logic_op(op, drawn.a, stored.a));
  }
  // RGB565: on the packed 5-6-5 bits.
  Canvas canvas(kOpsSize, kOpsSize, PixelFormat::kRgb565);
  canvas.clear(stored);
  uint16_t before = 0;
  std::memcpy(&before, canvas.pixel_bytes(2, 2), 2);
  Canvas drawn_alone(kOpsSize, kOpsSize, PixelFormat::kRgb565);
  drawn_alone.clear(drawn);
  uint16_t source = 0;
  std::memcpy(&source, drawn_alone.pixel_bytes(2, 2), 2);
  RenderState state = plain_state(kOpsSize, kOpsSize);
  state.logic_op = LogicOp::kXor;
  draw_triangles(state, covering_quad(from_unorm8(drawn)), canvas.target());
  uint16_t after = 0;
  std::memcpy(&after, canvas.pixel_bytes(2, 2), 2);
  EXPECT_EQ(after, static_cast<uint16_t>(before ^ source));
}

TEST(PolygonOffset, UnitsAndTheSlopeMoveEveryPixelsDepth) {
  Canvas flat(kOpsSize, kOpsSize);
  flat.clear({0, 0, 0, 0}, 1.0);
  RenderState state = plain_state(kOpsSize, kOpsSize);
  state.depth_test = true;
  state.depth_write = true;
  state.depth_func = DepthFunc::kAlways;
  state.polygon_offset = true;
  state.polygon_offset_units = -8.0f;
  draw_triangles(state, covering_quad({1, 1, 1, 1}, 0.0), flat.target());
  EXPECT_EQ(flat.depth(3, 3), expected_stored_depth(window_depth(0.0) - 8.0 * kPolygonOffsetUnit));

  // A quad whose depth rises along x: the factor multiplies that slope (window depth per pixel).
  auto sloped = [](double z_left, double z_right) {
    const auto v = [&](double x, double y, double z) {
      return window_vertex(x, y, kOpsSize, kOpsSize, glm::vec4(1.0f), z);
    };
    return std::vector<ClipVertex>{
        v(0, 0, z_left), v(kOpsSize, 0, z_right),        v(kOpsSize, kOpsSize, z_right),
        v(0, 0, z_left), v(kOpsSize, kOpsSize, z_right), v(0, kOpsSize, z_left)};
  };
  Canvas plain(kOpsSize, kOpsSize);
  Canvas offset(kOpsSize, kOpsSize);
  for (Canvas* canvas : {&plain, &offset}) canvas->clear({0, 0, 0, 0}, 1.0);
  RenderState no_offset = state;
  no_offset.polygon_offset = false;
  draw_triangles(no_offset, sloped(-0.5, 0.3), plain.target());
  RenderState with_factor = state;
  with_factor.polygon_offset_units = 0.0f;
  with_factor.polygon_offset_factor = 2.0f;
  draw_triangles(with_factor, sloped(-0.5, 0.3), offset.target());
  // NDC 0.8 over the width is window depth 0.4 over kOpsSize pixels.
  const double slope = 0.4 / kOpsSize;
  for (int x = 0; x < kOpsSize; ++x) {
    const double moved = static_cast<double>(offset.depth(x, 4)) - static_cast<double>(plain.depth(x, 4));
    EXPECT_NEAR(moved, 2.0 * slope * kDepthMax, 64.0) << "at " << x << " (float vertex depths)";
  }
}

TEST(TexEnv, AddAndBlendFollowGlsEquations) {
  const Rgba8 texel{200, 30, 128, 100};
  const Texture texture(1, 1, {texel});
  const Rgba8 fragment{90, 240, 64, 200};
  const Rgba8 env{10, 250, 160, 0};
  for (const TexEnv mode : {TexEnv::kAdd, TexEnv::kBlend}) {
    Canvas canvas(kOpsSize, kOpsSize);
    canvas.clear({0, 0, 0, 0});
    RenderState state = plain_state(kOpsSize, kOpsSize);
    state.texture = &texture;
    state.tex_env = mode;
    state.tex_env_color = env;
    draw_triangles(state, covering_quad(from_unorm8(fragment)), canvas.target());
    const Rgba8 got = canvas.pixel(4, 4);
    auto blend = [](double f, double t, double c) { return std::lround((f * (255 - t) + c * t) / 255.0); };
    auto add = [](int f, int t) { return std::min(255, f + t); };
    const long alpha = std::lround(fragment.a * texel.a / 255.0);
    if (mode == TexEnv::kAdd) {
      EXPECT_EQ(got.r, add(fragment.r, texel.r));
      EXPECT_EQ(got.g, add(fragment.g, texel.g));
      EXPECT_EQ(got.b, add(fragment.b, texel.b));
    } else {
      EXPECT_EQ(got.r, blend(fragment.r, texel.r, env.r));
      EXPECT_EQ(got.g, blend(fragment.g, texel.g, env.g));
      EXPECT_EQ(got.b, blend(fragment.b, texel.b, env.b));
    }
    EXPECT_EQ(got.a, alpha) << "both multiply alpha";
  }
}

TEST(FragmentOps, StatesBeyondTheBlockKernelsFillWithTheScalarPath) {
  RenderState state = plain_state(kOpsSize, kOpsSize);
  EXPECT_TRUE(block_fill_covers(state));
  RenderState alpha_tested = state;
  alpha_tested.alpha_test = true;
  EXPECT_FALSE(block_fill_covers(alpha_tested));
  RenderState factors = state;
  factors.blend = BlendMode::kFactors;
  EXPECT_FALSE(block_fill_covers(factors));
  RenderState masked = state;
  masked.color_write_mask = kWriteRed | kWriteAlpha;
  EXPECT_FALSE(block_fill_covers(masked));
  RenderState fogged = state;
  fogged.fog = true;
  EXPECT_FALSE(block_fill_covers(fogged));
  RenderState logic = state;
  logic.logic_op = LogicOp::kXor;
  EXPECT_FALSE(block_fill_covers(logic));
  const Texture white(1, 1, {Rgba8{255, 255, 255, 255}});
  RenderState added = state;
  added.texture = &white;
  added.tex_env = TexEnv::kAdd;
  EXPECT_FALSE(block_fill_covers(added));
  added.texture = nullptr;
  EXPECT_TRUE(block_fill_covers(added)) << "the environment matters only with a texture";

  // A textured, fogged, blended, alpha-tested, depth-tested draw is the same image on both paths.
  std::vector<Rgba8> texels(size_t{16} * 16);
  for (int i = 0; i < 256; ++i) {
    texels[static_cast<size_t>(i)] = {static_cast<uint8_t>(i), static_cast<uint8_t>(255 - i),
                                      static_cast<uint8_t>(i * 7), static_cast<uint8_t>(i * 13)};
  }
  const Texture texture(16, 16, texels);
  std::vector<ClipVertex> quad = covering_quad({0.9f, 0.8f, 0.7f, 0.9f}, -0.2);
  const float uv[6][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 0}, {2, 2}, {0, 2}};
  for (size_t i = 0; i < quad.size(); ++i) {
    quad[i].uv = {uv[i][0], uv[i][1]};
    quad[i].fog = uv[i][0] * 0.4f + 0.1f;
  }
  Canvas scalar(kOpsSize * 4, kOpsSize * 4);
  Canvas vector(kOpsSize * 4, kOpsSize * 4);
  for (const FillPath path : {FillPath::kScalar, FillPath::kVector}) {
    Canvas& canvas = path == FillPath::kScalar ? scalar : vector;
    canvas.clear({40, 50, 60, 255}, 0.6);
    RenderState s = alpha_tested;
    s.viewport = {0, 0, kOpsSize * 4, kOpsSize * 4};
    s.fill_path = path;
    s.depth_test = true;
    s.depth_write = true;
    s.alpha_func = AlphaFunc::kGequal;
    s.alpha_reference = alpha_reference_from_unit(0.3f);
    s.blend = BlendMode::kFactors;
    s.blend_source = BlendFactor::kDstColor;
    s.blend_destination = BlendFactor::kOneMinusSrcAlpha;
    s.texture = &texture;
    s.fog = true;
    s.fog_color = {250, 240, 30, 255};
    s.sampler.filter = TextureFilter::kBilinear;
    draw_triangles(s, quad, canvas.target());  // the quad covers the whole viewport
  }
  int drawn = 0;
  for (int y = 0; y < kOpsSize * 4; ++y) {
    for (int x = 0; x < kOpsSize * 4; ++x) {
      const Rgba8 a = scalar.pixel(x, y);
      const Rgba8 b = vector.pixel(x, y);
      ASSERT_TRUE(a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a) << x << ", " << y;
      ASSERT_EQ(scalar.depth(x, y), vector.depth(x, y)) << x << ", " << y;
      if (a.r != 40 || a.g != 50 || a.b != 60) ++drawn;
    }
  }
  EXPECT_GT(drawn, 100) << "the draw must reach pixels for the comparison to mean anything";
  EXPECT_LT(drawn, kOpsSize * kOpsSize * 16) << "the alpha test discards part of the quad";
}

}  // namespace
}  // namespace gazelight::raster::testing
