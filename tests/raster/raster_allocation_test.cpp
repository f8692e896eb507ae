// The rasterizer's draw calls allocate nothing on the heap, whatever they draw: plain, clipped,
// textured, blended, into every pixel format.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/raster/rasterizer.hpp"

namespace gazelight::raster {
namespace {

std::vector<ClipVertex> ring_of_triangles(int count) {
  std::vector<ClipVertex> vertices;
  for (int i = 0; i < count; ++i) {
    const float angle = static_cast<float>(i) * 0.7f;
    // Some cross the near plane (z < -w) and the guard band, so clipping runs too.
    const float z = (i % 3 == 0) ? -1.5f : 0.2f;
    const float reach = (i % 5 == 0) ? 12.0f : 0.9f;
    ClipVertex a, b, c;
    a.clip = {0.0f, 0.0f, 0.1f, 1.0f};
    b.clip = {reach * std::cos(angle), reach * std::sin(angle), z, 1.0f};
    c.clip = {reach * std::cos(angle + 0.5f), reach * std::sin(angle + 0.5f), 0.5f, 1.0f};
    a.color = {1.0f, 0.5f, 0.2f, 0.7f};
    b.uv = {2.0f, 0.0f};
    c.uv = {0.0f, 3.0f};
    vertices.insert(vertices.end(), {a, b, c});
  }
  return vertices;
}

TEST(RasterAllocation, DrawCallsAllocateNothing) {
  const std::vector<ClipVertex> vertices = ring_of_triangles(64);
  std::vector<uint32_t> indices(vertices.size());
  for (size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<uint32_t>(i);
  Texture texture(4, 4, std::vector<Rgba8>(16, Rgba8{200, 100, 50, 128}));
  for (PixelFormat format : {PixelFormat::kRgba8888, PixelFormat::kXrgb8888, PixelFormat::kRgb565}) {
    ColorBuffer color(320, 240, format);
    DepthBuffer depth(320, 240);
    const RenderTarget target{color.view(), depth.view()};
    RenderState state;
    state.viewport = {0, 0, 320, 240};
    DrawStats stats;

    AllocationScope scope;
    clear_color(target, {0, 0, 0, 255});
    clear_depth(target, 1.0);
    draw_triangles(state, vertices, indices, target, &stats);
    state.texture = &texture;
    state.sampler.filter = TextureFilter::kBilinear;
    state.blend = BlendMode::kAlpha;
    state.depth_write = false;
    draw_triangles(state, vertices, target, &stats);
    state.blend = BlendMode::kAdditive;
    state.tex_env = TexEnv::kDecal;
    state.secondary_color = true;
    draw_triangles(state, vertices, indices, target, &stats);
    EXPECT_EQ(scope.allocations(), 0u) << "format " << pixel_format_name(format);
    EXPECT_GT(stats.fragments_written, 1000u);
    EXPECT_GT(stats.triangles_clipped_away + stats.triangles_rasterized, stats.triangles_submitted / 2);
  }
}

TEST(RasterAllocation, CounterSeesAllocations) {
  // The proof above is only as good as the counter: it must see an ordinary allocation.
  ASSERT_TRUE(allocation_counting_available());
  AllocationScope scope;
  auto* p = new std::vector<int>(100);
  asm volatile("" : : "g"(p) : "memory");  // keep the compiler from eliding the pair
  delete p;
  EXPECT_GE(scope.allocations(), 2u);
}

}  // namespace
}  // namespace gazelight::raster
