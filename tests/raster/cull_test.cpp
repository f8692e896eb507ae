// Face culling with GL's default front face: counter-clockwise in NDC (y up).
#include <gtest/gtest.h>

#include <vector>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kCullSize = 16;

ClipVertex ndc_vertex(float x, float y, float w = 1.0f) {
  ClipVertex v;
  v.clip = glm::vec4(x * w, y * w, 0.0f, w);
  return v;
}

// Counter-clockwise in NDC: (−0.8, −0.8) → (0.8, −0.8) → (0, 0.8).
std::vector<ClipVertex> ccw_triangle(float w = 1.0f) {
  return {ndc_vertex(-0.8f, -0.8f, w), ndc_vertex(0.8f, -0.8f, w), ndc_vertex(0.0f, 0.8f, w)};
}

std::vector<ClipVertex> reversed(std::vector<ClipVertex> v) {
  std::swap(v[1], v[2]);
  return v;
}

struct Drawn {
  int pixels;
  DrawStats stats;
};

Drawn draw_with(CullMode cull, const std::vector<ClipVertex>& tri) {
  Canvas canvas(kCullSize, kCullSize, PixelFormat::kRgba8888, false);
  RenderState state = plain_state(kCullSize, kCullSize);
  state.cull = cull;
  Drawn d{};
  draw_triangles(state, tri, canvas.target(), &d.stats);
  d.pixels = canvas.count_pixels_not(Rgba8{0, 0, 0, 0});
  return d;
}

TEST(Cull, CounterClockwiseInNdcIsFront) {
  const auto front = ccw_triangle();
  ASSERT_GT(signed_area_y_up({-0.8, -0.8}, {0.8, -0.8}, {0.0, 0.8}), 0.0);
  const Drawn none = draw_with(CullMode::kNone, front);
  ASSERT_GT(none.pixels, 20);
  EXPECT_EQ(draw_with(CullMode::kBack, front).pixels, none.pixels)
      << "a front face survives back-face culling";
  const Drawn culled = draw_with(CullMode::kFront, front);
  EXPECT_EQ(culled.pixels, 0) << "a front face is culled by front-face culling";
  EXPECT_EQ(culled.stats.triangles_culled, 1u);
  EXPECT_EQ(culled.stats.fragments_written, 0u);
}

TEST(Cull, ClockwiseInNdcIsBack) {
  const auto back = reversed(ccw_triangle());
  const Drawn none = draw_with(CullMode::kNone, back);
  ASSERT_GT(none.pixels, 20);
  EXPECT_EQ(draw_with(CullMode::kFront, back).pixels, none.pixels);
  const Drawn culled = draw_with(CullMode::kBack, back);
  EXPECT_EQ(culled.pixels, 0);
  EXPECT_EQ(culled.stats.triangles_culled, 1u);
}

// The facing is decided after the perspective divide: a negative-free but varying w must not flip it.
TEST(Cull, FacingIsDecidedOnScreenAfterTheDivide) {
  std::vector<ClipVertex> front = {ndc_vertex(-0.8f, -0.8f, 0.5f), ndc_vertex(0.8f, -0.8f, 4.0f),
                                   ndc_vertex(0.0f, 0.8f, 2.0f)};
  EXPECT_GT(draw_with(CullMode::kBack, front).pixels, 20);
  EXPECT_EQ(draw_with(CullMode::kFront, front).pixels, 0);
}

// Culling must also hold for a triangle that is clipped by the near plane into a polygon.
TEST(Cull, ClippedTrianglesKeepTheirFacing) {
  std::vector<ClipVertex> front = ccw_triangle();
  front[2].clip.z = -3.0f;  // behind the near plane: the triangle is cut into a quadrilateral
  const Drawn none = draw_with(CullMode::kNone, front);
  ASSERT_GT(none.pixels, 10);
  EXPECT_EQ(draw_with(CullMode::kBack, front).pixels, none.pixels);
  EXPECT_EQ(draw_with(CullMode::kFront, front).pixels, 0);
  EXPECT_EQ(draw_with(CullMode::kFront, reversed(front)).pixels, none.pixels);
}

// A viewport does not change facing (NDC y up maps to target rows top-down).
TEST(Cull, ViewportOffsetsDoNotChangeFacing) {
  Canvas canvas(kCullSize * 2, kCullSize, PixelFormat::kRgba8888, false);
  RenderState state = plain_state(kCullSize, kCullSize);
  state.viewport = PixelRect{kCullSize, 0, kCullSize, kCullSize};
  state.cull = CullMode::kBack;
  draw_triangles(state, ccw_triangle(), canvas.target());
  EXPECT_GT(canvas.count_pixels_not(Rgba8{0, 0, 0, 0}), 20);
  state.cull = CullMode::kFront;
  canvas.clear();
  draw_triangles(state, ccw_triangle(), canvas.target());
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 0, 0}), 0);
}

// Two-sided lighting: back faces take back_color (and back_secondary), front faces keep color.
TEST(Cull, TwoSidedPicksTheBackColourForBackFaces) {
  for (bool back : {false, true}) {
    std::vector<ClipVertex> tri = back ? reversed(ccw_triangle()) : ccw_triangle();
    for (ClipVertex& v : tri) {
      v.color = {1, 0, 0, 1};
      v.back_color = {0, 0, 1, 1};
      v.secondary = {0, 0.5f, 0};
      v.back_secondary = {0, 0.25f, 0};
    }
    Canvas canvas(kCullSize, kCullSize, PixelFormat::kRgba8888, false);
    RenderState state = plain_state(kCullSize, kCullSize);
    state.two_sided = true;
    state.secondary_color = true;
    draw_triangles(state, tri, canvas.target());
    const Rgba8 p = canvas.pixel(kCullSize / 2, kCullSize / 2);
    EXPECT_EQ(p.r, back ? 0 : 255) << (back ? "back" : "front");
    EXPECT_EQ(p.b, back ? 255 : 0) << (back ? "back" : "front");
    EXPECT_NEAR(p.g, back ? 64 : 128, 1) << (back ? "back" : "front");
    // Without two-sided lighting both faces use the front colour.
    state.two_sided = false;
    canvas.clear();
    draw_triangles(state, tri, canvas.target());
    EXPECT_EQ(canvas.pixel(kCullSize / 2, kCullSize / 2).r, 255);
  }
}

}  // namespace
}  // namespace gazelight::raster::testing
