// Depth: the stored window depth, every comparison function, the write mask, clears and depth range.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kDepthSize = 16;

// A quad covering the whole target at constant NDC depth.
std::vector<ClipVertex> full_quad(double z_ndc, glm::vec4 color, double w = 1.0) {
  const auto v = [&](double x, double y) {
    return window_vertex(x, y, kDepthSize, kDepthSize, color, z_ndc, w);
  };
  return {v(0, 0), v(kDepthSize, 0),          v(kDepthSize, kDepthSize),
          v(0, 0), v(kDepthSize, kDepthSize), v(0, kDepthSize)};
}

RenderState depth_state() {
  RenderState state = plain_state(kDepthSize, kDepthSize);
  state.depth_test = true;
  state.depth_write = true;
  return state;
}

const char* name(DepthFunc func) {
  static const char* names[] = {"NEVER",   "LESS",   "LEQUAL",   "EQUAL",
                                "GREATER", "GEQUAL", "NOTEQUAL", "ALWAYS"};
  return names[static_cast<int>(func)];
}

TEST(Depth, DepthToFixedMatchesTheDocumentedScale) {
  EXPECT_EQ(depth_to_fixed(0.0), 0u);
  EXPECT_EQ(depth_to_fixed(1.0), kDepthMax);
  EXPECT_EQ(kDepthMax, 0x40000000u) << "30 bits";
  EXPECT_EQ(depth_to_fixed(0.5), 0x20000000u);
  EXPECT_EQ(depth_to_fixed(0.25), 0x10000000u);
  EXPECT_EQ(depth_to_fixed(0.75), 0x30000000u);
  EXPECT_EQ(depth_to_fixed(0.1), 107374182u) << "0.1 · 2^30 = 107374182.4, rounded to nearest";
  EXPECT_EQ(depth_to_fixed(0.3), 322122547u) << "0.3 · 2^30 = 322122547.2";
  EXPECT_EQ(depth_to_fixed(0.7), 751619277u) << "0.7 · 2^30 = 751619276.8";
  EXPECT_EQ(depth_to_fixed(-3.0), 0u) << "clamped";
  EXPECT_EQ(depth_to_fixed(7.0), kDepthMax) << "clamped";
  EXPECT_EQ(depth_to_fixed(std::nan("")), 0u) << "NaN reads as the near plane";
  // Monotonic over a sweep.
  uint32_t previous = 0;
  for (int i = 0; i <= 1000; ++i) {
    const uint32_t d = depth_to_fixed(i / 1000.0);
    EXPECT_GE(d, previous);
    previous = d;
  }
}

TEST(Depth, ClearFillsEveryValueOrOnlyTheRect) {
  Canvas canvas(kDepthSize, kDepthSize);
  clear_depth(canvas.target(), 0.25);
  for (int y = 0; y < kDepthSize; ++y) {
    for (int x = 0; x < kDepthSize; ++x) {
      ASSERT_EQ(canvas.depth(x, y), 0x10000000u);
    }
  }
  const PixelRect rect{3, 5, 4, 2};
  clear_depth(canvas.target(), 1.0, &rect);
  for (int y = 0; y < kDepthSize; ++y) {
    for (int x = 0; x < kDepthSize; ++x) {
      const bool inside = x >= 3 && x < 7 && y >= 5 && y < 7;
      EXPECT_EQ(canvas.depth(x, y), inside ? kDepthMax : 0x10000000u) << x << "," << y;
    }
  }
  EXPECT_TRUE(canvas.guards_intact());
  DepthBuffer buffer(4, 3);
  buffer.clear(0.5);
  EXPECT_EQ(buffer.value(3, 2), 0x20000000u);
  buffer.clear();
  EXPECT_EQ(buffer.value(0, 0), kDepthMax);
}

// Vertices at pixel centres with dyadic depths: the stored value is the vertex's depth to within the
// depth plane's rounding bound, ½ · (1 + |dx| + |dy|) units for a pixel (dx, dy) from the plane's
// origin, the centre of the box (here at most 6 + 6 pixels away), for w = 1 and w ≠ 1.
TEST(Depth, ExactAtVerticesOnPixelCentres) {
  for (double w : {1.0, 2.0, 0.5}) {
    for (double z_ndc : {-1.0, -0.5, 0.0, 0.25, 0.5, 0.75}) {
      Canvas canvas(kDepthSize, kDepthSize);
      RenderState state = depth_state();
      state.depth_func = DepthFunc::kAlways;
      // The first vertex sits on centre (2.5, 12.5), where the vertical left edge meets the
      // horizontal bottom edge (both inclusive under the bottom-left rule); the others differ in depth.
      const std::vector<ClipVertex> tri = {
          window_vertex(2.5, 12.5, kDepthSize, kDepthSize, glm::vec4(1), z_ndc, w),
          window_vertex(14.5, 12.5, kDepthSize, kDepthSize, glm::vec4(1), 0.9, w * 2.0),
          window_vertex(2.5, 0.5, kDepthSize, kDepthSize, glm::vec4(1), -0.9, w * 3.0)};
      draw_triangles(state, tri, canvas.target());
      constexpr double kBound = 0.5 * (1 + 6 + 6);
      EXPECT_NEAR(static_cast<double>(canvas.depth(2, 12)),
                  static_cast<double>(expected_stored_depth(window_depth(z_ndc))), kBound)
          << "z_ndc " << z_ndc << " w " << w;
    }
  }
}

TEST(Depth, FarPlaneStoresTheMaximum) {
  Canvas canvas(kDepthSize, kDepthSize);
  clear_depth(canvas.target(), 0.0);
  RenderState state = depth_state();
  state.depth_func = DepthFunc::kAlways;
  draw_triangles(state, full_quad(1.0, glm::vec4(1)), canvas.target());
  EXPECT_EQ(canvas.depth(5, 5), kDepthMax);
  draw_triangles(state, full_quad(-1.0, glm::vec4(1)), canvas.target());
  EXPECT_EQ(canvas.depth(5, 5), 0u);
}

TEST(Depth, DepthRangeMapsNdcLikeGlDepthRange) {
  struct Case {
    float near_value, far_value;
    double z_ndc;
  };
  const Case cases[] = {{0.25f, 0.75f, -1.0}, {0.25f, 0.75f, 1.0}, {0.25f, 0.75f, 0.0},
                        {1.0f, 0.0f, -1.0},   {1.0f, 0.0f, 0.5},   {0.5f, 0.5f, 0.75}};
  for (const Case& c : cases) {
    Canvas canvas(kDepthSize, kDepthSize);
    RenderState state = depth_state();
    state.depth_func = DepthFunc::kAlways;
    state.depth_near = c.near_value;
    state.depth_far = c.far_value;
    draw_triangles(state, full_quad(c.z_ndc, glm::vec4(1)), canvas.target());
    EXPECT_EQ(canvas.depth(7, 7), expected_stored_depth(window_depth(c.z_ndc, c.near_value, c.far_value)))
        << "range " << c.near_value << ".." << c.far_value << " z_ndc " << c.z_ndc;
  }
}

// Window depth is linear in screen space: check it across a sloped triangle against a double
// evaluation of the plane, allowing 2^-23 of the range (the fixed-point plane's rounding, at most
// ½ · (1 + 64) units here, plus the vertices' float depths).
TEST(Depth, InterpolatedLinearlyInScreenSpace) {
  Canvas canvas(kDepthSize, kDepthSize);
  RenderState state = depth_state();
  state.depth_func = DepthFunc::kAlways;
  // Plane z_ndc = -0.75 + 0.05 x + 0.04 y through three vertices of a big triangle with varying w.
  const auto z_at = [](double x, double y) { return -0.75 + 0.05 * x + 0.04 * y; };
  const std::vector<ClipVertex> tri = {
      window_vertex(0, 0, kDepthSize, kDepthSize, glm::vec4(1), z_at(0, 0), 1.0),
      window_vertex(32, 0, kDepthSize, kDepthSize, glm::vec4(1), z_at(32, 0), 3.0),
      window_vertex(0, 32, kDepthSize, kDepthSize, glm::vec4(1), z_at(0, 32), 0.5)};
  draw_triangles(state, tri, canvas.target());
  int checked = 0;
  for (int y = 0; y < kDepthSize; ++y) {
    for (int x = 0; x + y < kDepthSize; ++x) {
      const double expected = window_depth(z_at(x + 0.5, y + 0.5)) * kDepthMax;
      EXPECT_NEAR(static_cast<double>(canvas.depth(x, y)), expected, kDepthMax / double{1 << 23})
          << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// Every function against stored 0.5 with fragments in front of, at and behind it.
TEST(Depth, EveryFunctionComparesLikeGl) {
  const glm::vec4 green{0, 1, 0, 1};
  for (int f = 0; f <= static_cast<int>(DepthFunc::kAlways); ++f) {
    const auto func = static_cast<DepthFunc>(f);
    for (double z_ndc : {-0.5, 0.0, 0.5}) {  // window depth 0.25, 0.5, 0.75
      Canvas canvas(kDepthSize, kDepthSize);
      clear_color(canvas.target(), Rgba8{0, 0, 0, 255});
      clear_depth(canvas.target(), 0.5);
      RenderState state = depth_state();
      state.depth_func = func;
      DrawStats stats;
      draw_triangles(state, full_quad(z_ndc, green), canvas.target(), &stats);
      const uint32_t fragment = expected_stored_depth(window_depth(z_ndc));
      const bool pass = gl_compare(func, fragment, depth_to_fixed(0.5));
      const std::string what =
          std::string(name(func)) + " with window depth " + std::to_string(window_depth(z_ndc));
      EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 255, 0, 255}), pass ? 0 : kDepthSize * kDepthSize) << what;
      EXPECT_EQ(canvas.depth(3, 9), pass ? fragment : depth_to_fixed(0.5)) << what;
      EXPECT_EQ(stats.fragments_written, pass ? static_cast<uint64_t>(kDepthSize * kDepthSize) : 0u) << what;
    }
  }
}

TEST(Depth, WriteMaskOffKeepsTheBufferButStillTests) {
  Canvas canvas(kDepthSize, kDepthSize);
  clear_depth(canvas.target(), 0.5);
  RenderState state = depth_state();
  state.depth_write = false;
  draw_triangles(state, full_quad(-0.5, glm::vec4(1, 0, 0, 1)), canvas.target());
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{255, 0, 0, 255}), 0) << "fragments in front pass";
  EXPECT_EQ(canvas.depth(4, 4), depth_to_fixed(0.5)) << "but the depth buffer is not written";
  draw_triangles(state, full_quad(0.5, glm::vec4(0, 0, 1, 1)), canvas.target());
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{255, 0, 0, 255}), 0) << "fragments behind still fail";
}

// GL: with the depth test disabled, fragments always pass and the depth buffer is not updated.
TEST(Depth, DisabledTestPassesAndDoesNotWrite) {
  Canvas canvas(kDepthSize, kDepthSize);
  clear_depth(canvas.target(), 0.25);
  RenderState state = depth_state();
  state.depth_test = false;
  state.depth_write = true;
  draw_triangles(state, full_quad(0.5, glm::vec4(0, 1, 0, 1)), canvas.target());
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 255, 0, 255}), 0);
  EXPECT_EQ(canvas.depth(2, 2), depth_to_fixed(0.25));
}

TEST(Depth, TargetWithoutDepthMemoryDrawsEverything) {
  Canvas canvas(kDepthSize, kDepthSize, PixelFormat::kRgba8888, false);
  const RenderState state = depth_state();
  draw_triangles(state, full_quad(0.5, glm::vec4(0, 1, 0, 1)), canvas.target());
  draw_triangles(state, full_quad(0.9, glm::vec4(0, 0, 1, 1)), canvas.target());
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 255, 255}), 0);
  EXPECT_TRUE(canvas.guards_intact());
}

// Two interpenetrating quads: the nearer one wins pixel by pixel with LESS.
TEST(Depth, InterpenetratingQuadsResolvePerPixel) {
  Canvas canvas(kDepthSize, kDepthSize);
  const RenderState state = depth_state();
  const auto ramp = [](double z_left, double z_right, glm::vec4 c) {
    const auto v = [&](double x, double y) {
      return window_vertex(x, y, kDepthSize, kDepthSize, c, z_left + (z_right - z_left) * x / kDepthSize);
    };
    return std::vector<ClipVertex>{v(0, 0), v(kDepthSize, 0),          v(kDepthSize, kDepthSize),
                                   v(0, 0), v(kDepthSize, kDepthSize), v(0, kDepthSize)};
  };
  draw_triangles(state, ramp(-0.8, 0.8, glm::vec4(1, 0, 0, 1)), canvas.target());  // red nearer on the left
  draw_triangles(state, ramp(0.79, -0.81, glm::vec4(0, 0, 1, 1)), canvas.target());
  // The planes cross at x = 7.99..: pixel centres 0..7 red, 8..15 blue.
  for (int x = 0; x < kDepthSize; ++x) {
    EXPECT_EQ(canvas.pixel(x, 5).r, x < 8 ? 255 : 0) << x;
    EXPECT_EQ(canvas.pixel(x, 5).b, x < 8 ? 0 : 255) << x;
  }
}

}  // namespace
}  // namespace gazelight::raster::testing
