// Every fill path produces the scalar reference's bits: random triangles under every render state
// combination and pixel format, every kernel of the block fill's table (each reached by a state that
// selects it), 10,000 random triangles (loose and as an indexed mesh) under the
// states that reach each compiled-in variant of the block fill (textured and untextured, every
// format; texture coordinates beyond range, infinite and NaN included), and every scene in scenes/,
// compared byte for byte (colour and depth). A failure prints both frames' hashes and the first
// differing pixel.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "frame_compare.hpp"
#include "gazelight/raster/fill_kernels.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"

namespace gazelight::raster {
namespace {

struct Frame {
  ColorBuffer color;
  DepthBuffer depth;
};

std::vector<ClipVertex> random_triangles(std::mt19937& rng, int count, float reach) {
  return gazelight::test::random_clip_triangles(rng, count, reach);
}

// Sizes that are not powers of two: repeat wraps with a remainder there, not a mask.
Texture odd_texture() {
  std::vector<Rgba8> texels;
  for (int y = 0; y < 7; ++y) {
    for (int x = 0; x < 13; ++x) {
      texels.push_back({static_cast<uint8_t>(x * 19), static_cast<uint8_t>(255 - y * 31),
                        static_cast<uint8_t>((x * y * 7) & 0xFF), static_cast<uint8_t>(40 + x * 15)});
    }
  }
  return Texture(13, 7, std::move(texels));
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
  gazelight::test::expect_identical_frames(reference.color, reference.depth, candidate.color, candidate.depth,
                                           what, "scalar", "vector");
}

Frame render(const RenderState& state, PixelFormat format, const std::vector<ClipVertex>& vertices, int width,
             int height, uint64_t* fragments = nullptr) {
  Frame frame{ColorBuffer(width, height, format), DepthBuffer(width, height)};
  frame.color.clear({30, 60, 90, 200});
  frame.depth.clear(0.75);
  DrawStats stats;
  draw_triangles(state, vertices, RenderTarget{frame.color.view(), frame.depth.view()}, &stats);
  if (fragments != nullptr) *fragments = stats.fragments_written;
  return frame;
}

TEST(FillPathEquivalence, RandomTrianglesUnderEveryState) {
  std::mt19937 rng(20261213);
  const Texture texture = gazelight::test::checker_texture();
  const Texture odd = odd_texture();
  const Texture empty;
  constexpr int kWidth = 67;  // not a multiple of any lane count
  constexpr int kHeight = 45;
  int combinations = 0;
  for (PixelFormat format : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    for (int func = 0; func < 8; ++func) {
      for (int variant = 0; variant < 6; ++variant) {
        RenderState state = gazelight::test::combination_state(func, variant, kWidth, kHeight);
        // Variant 5 samples an empty texture, which reads white.
        const Texture* textures[6] = {nullptr, nullptr, nullptr, &odd, &texture, &empty};
        state.texture = textures[variant];
        state.sampler.wrap_s = variant == 3 ? TextureWrap::kClampToEdge : TextureWrap::kRepeat;
        std::vector<ClipVertex> vertices = random_triangles(rng, 40, variant == 2 ? 6.0f : 1.3f);
        // Texture coordinates beyond 2^24 texels, overflowing to infinity and (inf − inf) NaN.
        const float wild[] = {3e38f, -1e30f, 2e7f, -3e38f};
        for (size_t i = 0; i < 12; ++i) vertices[i].uv = {wild[i % 4], wild[(i / 4 + i) % 4]};
        RenderState scalar = state;
        scalar.fill_path = FillPath::kScalar;
        RenderState vector = state;
        vector.fill_path = FillPath::kVector;
        uint64_t scalar_fragments = 0;
        uint64_t vector_fragments = 0;
        expect_identical(render(scalar, format, vertices, kWidth, kHeight, &scalar_fragments),
                         render(vector, format, vertices, kWidth, kHeight, &vector_fragments),
                         describe(state, format));
        EXPECT_EQ(scalar_fragments, vector_fragments) << describe(state, format);
        // The random triangles reach in front of the cleared depth (0.75): the functions that pass
        // nearer fragments, or no depth test, must draw.
        const auto f = static_cast<DepthFunc>(func);
        if (!state.depth_test || f == DepthFunc::kLess || f == DepthFunc::kLequal ||
            f == DepthFunc::kNotequal || f == DepthFunc::kAlways) {
          EXPECT_GT(vector_fragments, 0u) << describe(state, format) << " must draw";
        }
        ++combinations;
      }
    }
  }
  EXPECT_EQ(combinations, 3 * 8 * 6);
}

// A state (and target format) that selects the block-fill kernel `key`; `n` varies what the kernel
// decides at run time (depth function inside kOther, texture environment, wraps, two-sided colours).
std::pair<RenderState, PixelFormat> state_for_kernel(const FillKernelKey& key, size_t n,
                                                     const Texture& checker, const Texture& odd) {
  RenderState state;
  state.viewport = {0, 0, 96, 64};
  state.blend = key.blend;
  state.secondary_color = key.secondary_color;
  state.two_sided = n % 2 == 0;
  state.depth_write = n % 5 != 0;
  state.tex_env = static_cast<TexEnv>(n % 3);
  switch (key.depth) {
    case KernelDepth::kOff:
      state.depth_test = false;
      break;
    case KernelDepth::kLess:
      state.depth_func = DepthFunc::kLess;
      break;
    case KernelDepth::kLequal:
      state.depth_func = DepthFunc::kLequal;
      break;
    case KernelDepth::kOther: {
      // Textured kernels without LESS or LEQUAL compiled in run those through kOther too.
      const bool textured_general =
          key.texturing == KernelTexturing::kNearest || key.texturing == KernelTexturing::kBilinear;
      constexpr DepthFunc kGeneral[] = {DepthFunc::kGreater, DepthFunc::kAlways, DepthFunc::kNotequal,
                                        DepthFunc::kGequal,  DepthFunc::kLess,   DepthFunc::kLequal};
      state.depth_func = kGeneral[n % (textured_general ? 6 : 4)];
      break;
    }
  }
  switch (key.texturing) {
    case KernelTexturing::kNone:
      break;
    case KernelTexturing::kNearest:
      state.texture = n % 2 == 0 ? &checker : &odd;
      state.sampler.wrap_t = n % 3 == 0 ? TextureWrap::kClampToEdge : TextureWrap::kRepeat;
      break;
    case KernelTexturing::kBilinear:
      // Not a power-of-two repeat into XRGB8888: the odd texture, or clamping.
      state.texture = key.format == PixelFormat::kXrgb8888 || n % 2 == 0 ? &odd : &checker;
      state.sampler.filter = TextureFilter::kBilinear;
      state.sampler.wrap_s = n % 3 == 0 ? TextureWrap::kClampToEdge : TextureWrap::kRepeat;
      break;
    case KernelTexturing::kBilinearRepeat:
      state.texture = &checker;
      state.sampler.filter = TextureFilter::kBilinear;
      break;
  }
  return {state, key.format};
}

// Every kernel of the block fill's table (fill_kernel_keys()), each reached by a state that selects
// it (checked with fill_kernel_key()), draws what the scalar specification draws.
TEST(FillPathEquivalence, EveryKernelOfTheTable) {
  const Texture checker = gazelight::test::checker_texture();
  const Texture odd = odd_texture();
  std::mt19937 rng(20261223);
  const std::span<const FillKernelKey> keys = fill_kernel_keys();
  ASSERT_EQ(keys.size(), 162u) << "72 untextured, 36 nearest, 36 bilinear, 18 power-of-two repeat kernels";
  for (size_t n = 0; n < keys.size(); ++n) {
    const FillKernelKey& key = keys[n];
    const std::string name = fill_kernel_name(key);
    for (size_t m = 0; m < n; ++m) ASSERT_FALSE(keys[m] == key) << name << " is listed twice";
    const auto [state, format] = state_for_kernel(key, n, checker, odd);
    Frame probe{ColorBuffer(96, 64, format), DepthBuffer(96, 64)};
    ASSERT_EQ(fill_kernel_key(state, RenderTarget{probe.color.view(), probe.depth.view()}), key)
        << name << ": the state must select its kernel";
    std::vector<ClipVertex> vertices = random_triangles(rng, 60, 1.2f);
    RenderState scalar = state;
    scalar.fill_path = FillPath::kScalar;
    RenderState vector = state;
    vector.fill_path = FillPath::kVector;
    const Frame reference = render(scalar, format, vertices, 96, 64);
    DrawStats stats;
    Frame candidate{ColorBuffer(96, 64, format), DepthBuffer(96, 64)};
    candidate.color.clear({30, 60, 90, 200});
    candidate.depth.clear(0.75);
    draw_triangles(vector, vertices, RenderTarget{candidate.color.view(), candidate.depth.view()}, &stats);
    EXPECT_GT(stats.fragments_written, 100u) << name << " must draw";
    expect_identical(reference, candidate, "kernel " + std::to_string(n) + ": " + name);
  }
}

// States that route the fill through each compiled-in variant of the block kernel: untextured in
// every format and blend, with secondary colour, each compiled-in depth function and the general
// one; textured nearest and bilinear, repeat (power of two and not) and clamp, every texture
// environment, into every format, and the XRGB8888 power-of-two repeat bilinear kernels without
// the depth test, with kLess and with another function.
std::vector<std::pair<RenderState, PixelFormat>> kernel_states(const Texture& texture, const Texture& odd) {
  std::vector<std::pair<RenderState, PixelFormat>> states;
  RenderState base;
  base.viewport = {0, 0, 320, 240};
  RenderState plain = base;  // the reference scene's state: back-face culling, depth less
  plain.cull = CullMode::kBack;
  states.emplace_back(plain, PixelFormat::kXrgb8888);
  RenderState blended = base;
  blended.depth_func = DepthFunc::kLequal;
  blended.blend = BlendMode::kAlpha;
  blended.secondary_color = true;
  blended.two_sided = true;
  states.emplace_back(blended, PixelFormat::kRgba8888);
  RenderState additive = base;
  additive.depth_func = DepthFunc::kGreater;
  additive.depth_write = false;
  additive.blend = BlendMode::kAdditive;
  additive.scissor_enabled = true;
  additive.scissor = {13, 7, 281, 219};
  states.emplace_back(additive, PixelFormat::kXrgb8888);
  RenderState no_depth = base;
  no_depth.depth_test = false;
  no_depth.cull = CullMode::kFront;
  states.emplace_back(no_depth, PixelFormat::kRgba8888);
  RenderState textured = base;
  textured.texture = &texture;
  textured.sampler.filter = TextureFilter::kBilinear;
  textured.tex_env = TexEnv::kModulate;
  states.emplace_back(textured, PixelFormat::kRgb565);
  RenderState rgb565 = base;
  rgb565.blend = BlendMode::kAlpha;
  states.emplace_back(rgb565, PixelFormat::kRgb565);
  RenderState replaced = base;  // the odd texture, nearest, repeat: the remainder wrap
  replaced.texture = &odd;
  replaced.tex_env = TexEnv::kReplace;
  replaced.cull = CullMode::kBack;
  states.emplace_back(replaced, PixelFormat::kXrgb8888);
  RenderState decal = base;  // the odd texture, bilinear, clamp along s and repeat along t
  decal.texture = &odd;
  decal.sampler.filter = TextureFilter::kBilinear;
  decal.sampler.wrap_s = TextureWrap::kClampToEdge;
  decal.tex_env = TexEnv::kDecal;
  decal.blend = BlendMode::kAlpha;
  decal.secondary_color = true;
  decal.depth_func = DepthFunc::kLequal;
  states.emplace_back(decal, PixelFormat::kRgba8888);
  RenderState modulated = base;  // the helicopter's walls: bilinear, repeat, modulate, depth less
  modulated.texture = &texture;
  modulated.sampler.filter = TextureFilter::kBilinear;
  modulated.tex_env = TexEnv::kModulate;
  states.emplace_back(modulated, PixelFormat::kXrgb8888);
  RenderState additive565 = base;  // nearest, clamp, additive, no depth test, secondary colour
  additive565.texture = &texture;
  additive565.sampler.wrap_s = TextureWrap::kClampToEdge;
  additive565.sampler.wrap_t = TextureWrap::kClampToEdge;
  additive565.depth_test = false;
  additive565.blend = BlendMode::kAdditive;
  additive565.secondary_color = true;
  states.emplace_back(additive565, PixelFormat::kRgb565);
  // Bilinear power-of-two repeat into XRGB8888 (its own kernels): no depth test, additive, secondary
  // colour, DECAL.
  RenderState glowing = base;
  glowing.texture = &texture;
  glowing.sampler.filter = TextureFilter::kBilinear;
  glowing.tex_env = TexEnv::kDecal;
  glowing.depth_test = false;
  glowing.blend = BlendMode::kAdditive;
  glowing.secondary_color = true;
  states.emplace_back(glowing, PixelFormat::kXrgb8888);
  RenderState behind = modulated;  // the same with depth kGequal, alpha blending
  behind.depth_func = DepthFunc::kGequal;
  behind.blend = BlendMode::kAlpha;
  states.emplace_back(behind, PixelFormat::kXrgb8888);
  return states;
}

// 9,900 small and 100 large (guard band and beyond) random triangles under the first six kernel
// states, one test per state: the suite's longest test under qemu, so ctest -j spreads it over the
// cores instead of running it on one while the other idles.
class FillPathEquivalenceTenThousand : public testing::TestWithParam<size_t> {};

TEST_P(FillPathEquivalenceTenThousand, SmallAndLargeTriangles) {
  std::mt19937 rng(7);
  std::vector<ClipVertex> vertices = random_triangles(rng, 9900, 1.1f);
  const std::vector<ClipVertex> large = random_triangles(rng, 100, 40.0f);
  vertices.insert(vertices.end(), large.begin(), large.end());
  ASSERT_EQ(vertices.size(), 30000u);
  // The first 1,000 again in other colours: exactly equal depths, where LESS and LEQUAL differ.
  for (size_t i = 0; i < 3000; ++i) {
    ClipVertex again = vertices[i];
    again.color = {again.color.b, again.color.r, again.color.g, again.color.a};
    vertices.push_back(again);
  }
  // Texture coordinates a sampler must survive: beyond 2^24 texels, overflowing to infinity, and
  // (inf − inf in the planes) NaN.
  for (size_t i = 0; i < 300; i += 3) {
    const float wild[] = {3e38f, -1e30f, 2e7f, -3e38f};
    for (size_t k = 0; k < 3; ++k) vertices[i + k].uv = {wild[(i + k) % 4], wild[(i + 2 * k + 1) % 4]};
  }
  const Texture texture = gazelight::test::checker_texture();
  const Texture odd = odd_texture();
  const size_t index = GetParam();
  const auto all_states = kernel_states(texture, odd);
  ASSERT_LT(index, all_states.size());
  const auto& [state, format] = all_states[index];
  RenderState scalar = state;
  scalar.fill_path = FillPath::kScalar;
  RenderState vector = state;
  vector.fill_path = FillPath::kVector;
  uint64_t scalar_fragments = 0;
  uint64_t vector_fragments = 0;
  expect_identical(render(scalar, format, vertices, 320, 240, &scalar_fragments),
                   render(vector, format, vertices, 320, 240, &vector_fragments),
                   "10,000 triangles, state " + std::to_string(index) + " " + describe(state, format));
  EXPECT_EQ(scalar_fragments, vector_fragments);
  EXPECT_GT(vector_fragments, 10000u) << "the triangles must actually draw";
}

// The first six states only (one textured, two RGB565): the scalar reference's large textured
// triangles make each state cost most of a second; the indexed mesh below runs every state.
INSTANTIATE_TEST_SUITE_P(FirstSixKernelStates, FillPathEquivalenceTenThousand,
                         testing::Range(size_t{0}, size_t{6}));

// A jittered grid mesh (neighbouring indices are neighbours on screen, as in real meshes), drawn
// through indices: shared vertices, and every 50th triangle reaching a vertex that collides with
// another in the vertex cache (a multiple of its 512 entries away). It must give what drawing the
// expanded, unindexed triangles with the scalar fill gives.
TEST(FillPathEquivalence, IndexedMeshMatchesExpandedTriangles) {
  constexpr uint32_t kColumns = 60;
  constexpr uint32_t kRows = 45;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> jitter(-0.4f, 0.4f);
  std::vector<ClipVertex> pool = random_triangles(rng, kColumns * kRows / 3, 1.0f);
  ASSERT_EQ(pool.size(), size_t{kColumns} * kRows);
  for (uint32_t row = 0; row < kRows; ++row) {
    for (uint32_t column = 0; column < kColumns; ++column) {
      ClipVertex& v = pool[row * kColumns + column];
      const float x = (static_cast<float>(column) + jitter(rng)) / (kColumns - 1) * 2.2f - 1.1f;
      const float y = (static_cast<float>(row) + jitter(rng)) / (kRows - 1) * 2.2f - 1.1f;
      v.clip = {x * v.clip.w, y * v.clip.w, v.clip.z, v.clip.w};
    }
  }
  const auto count = static_cast<uint32_t>(pool.size());
  std::vector<uint32_t> indices;
  for (uint32_t t = 0; indices.size() < 30000; ++t) {
    const uint32_t cell = t % ((kRows - 1) * kColumns);
    if (cell % kColumns == kColumns - 1) continue;  // no cell right of the last column
    const uint32_t a = cell;
    const uint32_t b = t % 50 == 0 ? (a + 512) % count : a + 1;
    const uint32_t c = t % 50 == 25 ? (a + 1024) % count : a + kColumns + (t % 2);
    indices.insert(indices.end(), {a, b, c});
  }
  std::vector<ClipVertex> expanded;
  for (uint32_t i : indices) expanded.push_back(pool[i]);
  const Texture texture = gazelight::test::checker_texture();
  const Texture odd = odd_texture();
  for (const auto& [state, format] : kernel_states(texture, odd)) {
    RenderState scalar = state;
    scalar.fill_path = FillPath::kScalar;
    Frame reference = render(scalar, format, expanded, 320, 240);
    for (FillPath path : {FillPath::kScalar, FillPath::kVector}) {
      RenderState indexed_state = state;
      indexed_state.fill_path = path;
      Frame indexed{ColorBuffer(320, 240, format), DepthBuffer(320, 240)};
      indexed.color.clear({30, 60, 90, 200});
      indexed.depth.clear(0.75);
      DrawStats stats;
      draw_triangles(indexed_state, pool, indices, RenderTarget{indexed.color.view(), indexed.depth.view()},
                     &stats);
      EXPECT_EQ(stats.triangles_submitted, 10000u);
      EXPECT_GT(stats.fragments_written, 10000u) << "the mesh must actually draw";
      expect_identical(reference, indexed,
                       std::string("indexed mesh, ") + (path == FillPath::kScalar ? "scalar" : "vector") +
                           " path, " + describe(state, format));
    }
  }
}

// Every scene in scenes/ (textures, lighting, blending, two eyes' worth of geometry) through the
// scene renderer with each fill path.
TEST(FillPathEquivalence, EveryShippedScene) {
  const std::filesystem::path directory = std::filesystem::path(GAZELIGHT_SOURCE_DIR) / "scenes";
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().extension() != ".json") continue;
    Result<scene::Scene> loaded = scene::load_scene(entry.path().string());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    const scene::Scene& world = loaded.value();
    for (PixelFormat format : {PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
      Frame frames[2] = {{ColorBuffer(320, 240, format), DepthBuffer(320, 240)},
                         {ColorBuffer(320, 240, format), DepthBuffer(320, 240)}};
      const FillPath paths[2] = {FillPath::kScalar, FillPath::kVector};
      for (int i = 0; i < 2; ++i) {
        scene::SceneRenderer renderer(world);
        renderer.set_fill_path(paths[i]);
        DrawStats stats;
        renderer.render(world.camera.camera(320.0f / 240.0f),
                        {frames[i].color.view(), frames[i].depth.view()}, &stats);
        EXPECT_GT(stats.fragments_written, 1000u) << entry.path() << " must actually draw";
      }
      expect_identical(frames[0], frames[1],
                       entry.path().filename().string() + " " + std::string(pixel_format_name(format)));
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 4) << "scenes/ should hold the shipped scenes";
}

}  // namespace
}  // namespace gazelight::raster
