// Degenerate and hostile geometry: rejected or clipped, never a crash, a hang or a write outside the
// target. Every case checks the guard memory around the target.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gazelight/raster/clipper.hpp"
#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kSize = 32;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

ClipVertex clip_vertex(float x, float y, float z, float w) {
  ClipVertex v;
  v.clip = {x, y, z, w};
  return v;
}

struct Result {
  int pixels_drawn = 0;
  DrawStats stats;
  bool guards_intact = false;
};

Result draw(const std::vector<ClipVertex>& vertices, RenderState state = plain_state(kSize, kSize)) {
  Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, true, 4);
  state.depth_test = true;
  state.depth_func = DepthFunc::kLequal;
  Result r;
  draw_triangles(state, vertices, canvas.target(), &r.stats);
  r.pixels_drawn = canvas.count_pixels_not(Rgba8{0, 0, 0, 0});
  r.guards_intact = canvas.guards_intact();
  return r;
}

TEST(Hostile, ZeroAreaAndCollinearTrianglesDrawNothing) {
  const std::vector<ClipVertex> vertices = {
      clip_vertex(0.1f, 0.1f, 0, 1),   clip_vertex(0.1f, 0.1f, 0, 1),
      clip_vertex(0.1f, 0.1f, 0, 1),  // a point
      clip_vertex(-0.5f, -0.5f, 0, 1), clip_vertex(0.0f, 0.0f, 0, 1),
      clip_vertex(0.5f, 0.5f, 0, 1),  // a line
      clip_vertex(-0.9f, 0.3f, 0, 1),  clip_vertex(0.9f, 0.3f, 0, 1),
      clip_vertex(0.0f, 0.3f, 0, 1),  // horizontal
  };
  const Result r = draw(vertices);
  EXPECT_EQ(r.pixels_drawn, 0);
  EXPECT_EQ(r.stats.triangles_submitted, 3u);
  EXPECT_EQ(r.stats.triangles_degenerate, 3u);
  EXPECT_EQ(r.stats.fragments_written, 0u);
  EXPECT_TRUE(r.guards_intact);
}

// Nearly collinear: collapses to zero area after snapping, or draws a sliver of at most a few pixels.
TEST(Hostile, SliversThinnerThanASubpixelDrawAlmostNothing) {
  const std::vector<ClipVertex> vertices = {clip_vertex(-0.9f, -0.9f, 0, 1), clip_vertex(0.9f, 0.9f, 0, 1),
                                            clip_vertex(0.0f, 1e-7f, 0, 1)};
  const Result r = draw(vertices);
  EXPECT_LE(r.pixels_drawn, 2);
  EXPECT_TRUE(r.guards_intact);
}

TEST(Hostile, NonFiniteCoordinatesAreRejected) {
  const float bad[] = {kNan, kInf, -kInf};
  for (float b : bad) {
    for (int component = 0; component < 4; ++component) {
      std::vector<ClipVertex> vertices = {clip_vertex(-0.9f, -0.9f, 0, 1), clip_vertex(0.9f, -0.9f, 0, 1),
                                          clip_vertex(0.0f, 0.9f, 0, 1)};
      vertices[1].clip[component] = b;
      const Result r = draw(vertices);
      EXPECT_EQ(r.pixels_drawn, 0) << "value " << b << " in component " << component;
      EXPECT_EQ(r.stats.triangles_clipped_away, 1u);
      EXPECT_TRUE(r.guards_intact);
    }
  }
}

// Non-finite attributes must not crash or poison neighbouring triangles; the pixels they produce are
// undefined but finite in memory.
TEST(Hostile, NonFiniteAttributesAreSurvived) {
  std::vector<ClipVertex> vertices = {clip_vertex(-0.9f, -0.9f, 0, 1), clip_vertex(0.9f, -0.9f, 0, 1),
                                      clip_vertex(0.0f, 0.9f, 0, 1)};
  vertices[0].color = {kNan, kInf, -kInf, kNan};
  vertices[1].uv = {kNan, kInf};
  vertices[2].secondary = {kInf, kNan, -kInf};
  const Texture texture(2, 2,
                        {Rgba8{1, 2, 3, 4}, Rgba8{5, 6, 7, 8}, Rgba8{9, 10, 11, 12}, Rgba8{13, 14, 15, 16}});
  RenderState state = plain_state(kSize, kSize);
  state.texture = &texture;
  state.sampler.filter = TextureFilter::kBilinear;
  state.secondary_color = true;
  state.blend = BlendMode::kAlpha;
  const Result r = draw(vertices, state);
  EXPECT_TRUE(r.guards_intact);
  EXPECT_GT(r.stats.triangles_rasterized, 0u) << "positions are fine, so the triangle is rasterized";
}

// Huge but finite coordinates: a triangle containing the whole view volume is clipped to the guard
// band and must then cover every pixel exactly once.
TEST(Hostile, HugeCoordinatesCoverTheViewportExactlyOnce) {
  const float huge[] = {1e30f, 3.4e38f, 1e10f, 65536.0f};
  for (float h : huge) {
    std::vector<ClipVertex> vertices = {clip_vertex(-h, -h, 0, 1), clip_vertex(h, -h, 0, 1),
                                        clip_vertex(0, h, 0, 1)};
    for (ClipVertex& v : vertices) {
      v.color = coverage_color();
    }
    Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, false);
    draw_triangles(coverage_state(kSize, kSize), vertices, canvas.target());
    const std::vector<int> counts = canvas.red_channel();
    for (size_t i = 0; i < counts.size(); ++i) {
      ASSERT_EQ(counts[i], 1) << "magnitude " << h << " pixel " << i % kSize << "," << i / kSize << "\n"
                              << ascii_map(counts, kSize, kSize);
    }
    EXPECT_TRUE(canvas.guards_intact());
  }
}

TEST(Hostile, HugeCoordinatesOutsideAreClippedAway) {
  const std::vector<ClipVertex> vertices = {clip_vertex(1e30f, 1e30f, 0, 1), clip_vertex(2e30f, 1e30f, 0, 1),
                                            clip_vertex(1e30f, 3e30f, 0, 1), clip_vertex(-1e30f, 0, 0, 1),
                                            clip_vertex(-1e30f, 1, 0, 1),    clip_vertex(-2e30f, 0, 0, 1)};
  const Result r = draw(vertices);
  EXPECT_EQ(r.pixels_drawn, 0);
  EXPECT_EQ(r.stats.triangles_clipped_away, 2u);
  EXPECT_TRUE(r.guards_intact);
}

TEST(Hostile, TrianglesFarOutsideTheGuardBandAreClippedAway) {
  const float g = kGuardBand;
  const std::vector<ClipVertex> vertices = {
      clip_vertex(g + 1, 0, 0, 1),   clip_vertex(g + 5, 1, 0, 1),   clip_vertex(g + 2, -1, 0, 1),
      clip_vertex(0, -g - 1, 0, 1),  clip_vertex(1, -g - 1, 0, 1),  clip_vertex(0, -g - 9, 0, 1),
      clip_vertex(-100, 100, 0, 10), clip_vertex(-110, 100, 0, 10), clip_vertex(-100, 120, 0, 10)};
  const Result r = draw(vertices);
  EXPECT_EQ(r.pixels_drawn, 0);
  EXPECT_EQ(r.stats.triangles_clipped_away, 3u);
  EXPECT_TRUE(r.guards_intact);
}

// A visible triangle negated component-wise (w < 0 everywhere) lies outside GL's clip volume
// (−w ≤ x, y, z ≤ w has no solution for w < 0) and draws nothing, although x/w, y/w, z/w are inside.
TEST(Hostile, NegativeWTrianglesDrawNothing) {
  const std::vector<ClipVertex> vertices = {clip_vertex(0.9f, 0.9f, 0, -1), clip_vertex(-0.9f, 0.9f, 0, -1),
                                            clip_vertex(0.0f, -0.9f, 0, -1)};
  const Result r = draw(vertices);
  EXPECT_EQ(r.pixels_drawn, 0);
  EXPECT_TRUE(r.guards_intact);
}

// w = 0 is a point at infinity. All three there (or at the origin): nothing. One at infinity in
// direction (1, 1) with z = 0 (on the near plane): the triangle reaches to infinity along it, the strip
// −1.8 ≤ y − x ≤ 0 above y = −0.9 on screen. One with z = −1 (in front of the near plane): the near
// plane cuts its edges half way, at NDC (0.1, 0.1) and (1.9, 0.1), leaving the same strip up to y = 0.1.
// Pixels more than one pixel inside the region must be drawn, those more than one outside must not.
TEST(Hostile, ZeroWDrawsWhatTheClipVolumeHolds) {
  struct Case {
    std::vector<ClipVertex> vertices;
    float top;  // upper bound of the region in NDC y; below −1: nothing is drawn
  };
  const Case cases[] = {
      {{clip_vertex(0, 0, 0, 0), clip_vertex(0, 0, 0, 0), clip_vertex(0, 0, 0, 0)}, -2.0f},
      {{clip_vertex(0.5f, 0.5f, 0, 0), clip_vertex(-0.9f, -0.9f, 0, 1), clip_vertex(0.9f, -0.9f, 0, 1)},
       1e9f},
      {{clip_vertex(0, 0, 0, 0), clip_vertex(-0.9f, -0.9f, 0, 1), clip_vertex(0.9f, -0.9f, 0, 1)}, -2.0f},
      {{clip_vertex(1, 1, -1, 0), clip_vertex(-0.9f, -0.9f, 0, 1), clip_vertex(0.9f, -0.9f, 0, 1)}, 0.1f},
  };
  const float margin = 2.0f / kSize;  // one pixel in NDC
  for (size_t k = 0; k < std::size(cases); ++k) {
    Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, true, 4);
    RenderState state = plain_state(kSize, kSize);
    DrawStats stats;
    draw_triangles(state, cases[k].vertices, canvas.target(), &stats);
    EXPECT_TRUE(canvas.guards_intact()) << "case " << k;
    int inside = 0, missing = 0, stray = 0;
    for (int py = 0; py < kSize; ++py) {
      for (int px = 0; px < kSize; ++px) {
        const float x = (static_cast<float>(px) + 0.5f) * 2.0f / kSize - 1.0f;
        const float y = 1.0f - (static_cast<float>(py) + 0.5f) * 2.0f / kSize;
        const float diagonal = y - x;  // the strip between the edges from (−0.9, −0.9) and (0.9, −0.9)
        const bool well_inside = cases[k].top > -1.0f && diagonal > -1.8f + margin && diagonal < -margin &&
                                 y > -0.9f + margin && y < cases[k].top - margin;
        const bool well_outside = cases[k].top <= -1.0f || diagonal < -1.8f - margin || diagonal > margin ||
                                  y < -0.9f - margin || y > cases[k].top + margin;
        const Rgba8 p = canvas.pixel(px, py);
        const bool drawn = p.r != 0 || p.g != 0 || p.b != 0;
        inside += well_inside ? 1 : 0;
        missing += well_inside && !drawn ? 1 : 0;
        stray += well_outside && drawn ? 1 : 0;
      }
    }
    EXPECT_EQ(missing, 0) << "case " << k << ": of " << inside << " pixels well inside";
    EXPECT_EQ(stray, 0) << "case " << k;
    if (cases[k].top > -1.0f) {
      EXPECT_GT(inside, 100) << "case " << k;
    } else {
      EXPECT_EQ(stats.fragments_written, 0u) << "case " << k;
    }
  }
}

// Mixed signs of w: the triangle passes "through infinity". Clipping against near must keep only the
// part in front of the eye. Here a perspective-style triangle: two vertices in front (w > 0), one
// behind (w < 0, z < −w); the visible part is the near-clipped quadrilateral.
TEST(Hostile, MixedSignWIsClippedAtTheNearPlane) {
  // Eye-space points (x, y, z_eye) through GL's glFrustum(−1, 1, −1, 1, 1, 10) matrix.
  const auto project = [](float x, float y, float z_eye) {
    const float n = 1.0f, f = 10.0f;
    return clip_vertex(x, y, -(f + n) / (f - n) * z_eye - 2.0f * f * n / (f - n), -z_eye);
  };
  const std::vector<ClipVertex> vertices = {project(-1.5f, -0.5f, -3.0f), project(1.5f, -0.5f, -3.0f),
                                            project(0.0f, -0.5f, 2.0f)};  // behind the eye
  Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, false);
  RenderState state = coverage_state(kSize, kSize);
  std::vector<ClipVertex> colored = vertices;
  for (ClipVertex& v : colored) {
    v.color = coverage_color();
  }
  draw_triangles(state, colored, canvas.target());
  const std::vector<int> counts = canvas.red_channel();
  // The floor-like triangle at y = −0.5 is seen below the horizon only: rows above the middle stay empty,
  // and the row with the nearest points (clipped at z_eye = −1, NDC y = −0.5) is drawn.
  int drawn_above = 0, drawn_below = 0, over = 0;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int c = counts[static_cast<size_t>(y) * kSize + x];
      over += c > 1 ? 1 : 0;
      (y < kSize / 2 ? drawn_above : drawn_below) += c;
    }
  }
  EXPECT_EQ(drawn_above, 0) << ascii_map(counts, kSize, kSize);
  EXPECT_GT(drawn_below, 50) << ascii_map(counts, kSize, kSize);
  EXPECT_EQ(over, 0) << ascii_map(counts, kSize, kSize);
  // NDC y of the near-plane cut: −0.5 / 1 = −0.5 → window y 24; centres below it (rows 24..) are empty.
  for (int y = 24; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      EXPECT_EQ(counts[static_cast<size_t>(y) * kSize + x], 0)
          << "row " << y << " is nearer than the near plane";
    }
  }
  EXPECT_TRUE(canvas.guards_intact());
}

// An orthographic triangle whose NDC depth runs from −3 to +3 across x: only the middle third,
// −1 ≤ z ≤ 1, may be drawn.
TEST(Hostile, NearAndFarPlanesCutTheCorrectPart) {
  const auto v = [](double x, double y, double z) {
    return window_vertex(x, y, kSize, kSize, coverage_color(), z);
  };
  // z_ndc = −3 + 6·x/32 along x: −1 at x = 10.67, +1 at x = 21.33.
  const std::vector<ClipVertex> quad = {v(0, 0, -3), v(32, 0, 3),  v(32, 32, 3),
                                        v(0, 0, -3), v(32, 32, 3), v(0, 32, -3)};
  Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, false);
  draw_triangles(coverage_state(kSize, kSize), quad, canvas.target());
  const std::vector<int> counts = canvas.red_channel();
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const int expected = (x + 0.5 > 32.0 / 3.0 && x + 0.5 < 64.0 / 3.0) ? 1 : 0;
      ASSERT_EQ(counts[static_cast<size_t>(y) * kSize + x], expected) << x << "," << y << "\n"
                                                                      << ascii_map(counts, kSize, kSize);
    }
  }
}

TEST(Hostile, OutOfRangeIndicesSkipOnlyTheirTriangle) {
  std::vector<ClipVertex> vertices = {clip_vertex(-1, -1, 0, 1), clip_vertex(1, -1, 0, 1),
                                      clip_vertex(1, 1, 0, 1), clip_vertex(-1, 1, 0, 1)};
  const std::vector<uint32_t> indices = {0, 1, 4, 0, 1, 2, 0xFFFFFFFFu,
                                         0, 1, 0, 2, 3, 7};  // trailing index ignored
  Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, true, 4);
  DrawStats stats;
  draw_triangles(plain_state(kSize, kSize), vertices, indices, canvas.target(), &stats);
  EXPECT_EQ(stats.triangles_submitted, 4u);
  EXPECT_EQ(stats.triangles_clipped_away, 2u);
  EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 0, 0}), kSize * kSize) << "both valid triangles drawn";
  EXPECT_TRUE(canvas.guards_intact());
  // Empty inputs.
  draw_triangles(plain_state(kSize, kSize), {}, indices, canvas.target(), &stats);
  draw_triangles(plain_state(kSize, kSize), vertices, {}, canvas.target(), &stats);
  draw_triangles(plain_state(kSize, kSize), std::span<const ClipVertex>(vertices.data(), 2), canvas.target(),
                 &stats);
  EXPECT_EQ(stats.triangles_submitted, 8u)
      << "an empty vertex array makes all four index triples out of range";
}

TEST(Hostile, OversizedViewportsAndTargetsDrawNothing) {
  const std::vector<ClipVertex> vertices = {clip_vertex(-1, -1, 0, 1), clip_vertex(1, -1, 0, 1),
                                            clip_vertex(0, 1, 0, 1)};
  const PixelRect bad_viewports[] = {{0, 0, kMaxViewportSize + 1, kSize},
                                     {0, 0, kSize, kMaxViewportSize * 2},
                                     {0, 0, 0, kSize},
                                     {0, 0, kSize, -5},
                                     {std::numeric_limits<int>::max() - 10, 0, 64, 64},
                                     {0, std::numeric_limits<int>::min() + 10, 64, 64}};
  for (const PixelRect& viewport : bad_viewports) {
    Canvas canvas(kSize, kSize, PixelFormat::kRgba8888, true, 4);
    RenderState state = plain_state(kSize, kSize);
    state.viewport = viewport;
    EXPECT_FALSE(validate_target(state, canvas.target()))
        << viewport.x << "," << viewport.y << " " << viewport.width << "x" << viewport.height;
    draw_triangles(state, vertices, canvas.target());
    EXPECT_EQ(canvas.count_pixels_not(Rgba8{0, 0, 0, 0}), 0);
    EXPECT_TRUE(canvas.guards_intact());
  }
  // A target wider than kMaxTargetSize (one row high, so the test stays small).
  Canvas wide(kMaxTargetSize + 1, 1, PixelFormat::kRgb565, false);
  RenderState state = plain_state(64, 1);
  EXPECT_FALSE(validate_target(state, wide.target()));
  draw_triangles(state, vertices, wide.target());
  EXPECT_EQ(wide.count_pixels_not(Rgba8{0, 0, 0, 0}), 0);
  // A valid state for comparison.
  Canvas ok(kSize, kSize);
  EXPECT_TRUE(validate_target(plain_state(kSize, kSize), ok.target()));
}

// The largest viewport with geometry at the guard band edges: window coordinates reach the edge of
// the documented bit budget; two triangles spanning ±(guard band − ε) must still fill every pixel of
// a corner of the viewport exactly once.
TEST(Hostile, MaximumViewportAtTheGuardBandStaysExact) {
  constexpr int kCorner = 64;
  Canvas canvas(kCorner, kCorner, PixelFormat::kRgba8888, false);
  RenderState state = coverage_state(kCorner, kCorner);
  for (const PixelRect viewport : {PixelRect{0, 0, kMaxViewportSize, kMaxViewportSize},
                                   PixelRect{kCorner - kMaxViewportSize, kCorner - kMaxViewportSize,
                                             kMaxViewportSize, kMaxViewportSize}}) {
    state.viewport = viewport;
    canvas.clear();
    const float e = kGuardBand * 0.999f;
    std::vector<ClipVertex> quad = {clip_vertex(-e, -e, 0, 1), clip_vertex(e, -e, 0, 1),
                                    clip_vertex(e, e, 0, 1),   clip_vertex(-e, -e, 0, 1),
                                    clip_vertex(e, e, 0, 1),   clip_vertex(-e, e, 0, 1)};
    for (ClipVertex& v : quad) {
      v.color = coverage_color();
    }
    draw_triangles(state, quad, canvas.target());
    const std::vector<int> counts = canvas.red_channel();
    for (size_t i = 0; i < counts.size(); ++i) {
      ASSERT_EQ(counts[i], 1) << "viewport at " << viewport.x << " pixel " << i % kCorner << ","
                              << i / kCorner;
    }
    EXPECT_TRUE(canvas.guards_intact());
  }
}

// Random garbage: a bounded number of random triangles mixing huge, tiny, NaN, Inf, zero and negative
// values in every component. The loop count is the time bound; the test checks memory stays intact.
TEST(Hostile, RandomGarbageNeverWritesOutside) {
  std::mt19937 rng(1234);
  const float specials[] = {kNan, kInf,  -kInf, 0.0f,  -0.0f,   1e30f,   -1e30f,   1e-30f, -1e-30f,
                            1.0f, -1.0f, 8.0f,  -8.0f, 8.0001f, 3.4e38f, -3.4e38f, 1e-45f, 16777216.0f};
  std::uniform_int_distribution<size_t> pick(0, std::size(specials) - 1);
  std::uniform_real_distribution<float> any(-20.0f, 20.0f);
  std::uniform_int_distribution<int> coin(0, 3);
  Canvas canvas(kSize, kSize, PixelFormat::kRgb565, true, 6);
  RenderState state = plain_state(kSize, kSize);
  state.depth_test = true;
  state.blend = BlendMode::kAlpha;
  std::vector<ClipVertex> vertices(3 * 4000);
  for (ClipVertex& v : vertices) {
    for (int c = 0; c < 4; ++c) {
      v.clip[c] = coin(rng) == 0 ? specials[pick(rng)] : any(rng);
    }
    v.color = {any(rng), any(rng), any(rng), any(rng)};
    v.uv = {coin(rng) == 0 ? specials[pick(rng)] : any(rng), any(rng)};
  }
  DrawStats stats;
  draw_triangles(state, vertices, canvas.target(), &stats);
  EXPECT_EQ(stats.triangles_submitted, 4000u);
  EXPECT_GT(stats.triangles_clipped_away, 100u) << "many of these triangles are non-finite";
  EXPECT_GT(stats.triangles_rasterized, 100u) << "and many are ordinary";
  EXPECT_TRUE(canvas.guards_intact());
}

}  // namespace
}  // namespace gazelight::raster::testing
