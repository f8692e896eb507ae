// The fill rule: pixel centres exactly on edges shared by two triangles are filled exactly once, and
// which of the two triangles owns them follows the rule documented in rasterizer.hpp.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kFillRuleSize = 32;

// rasterizer.hpp documents a bottom-left rule as displayed (Mesa's, seen through the y flip): a centre
// on a left edge (interior to its right) or on an exactly horizontal bottom edge (interior above it on
// screen) is filled, one on a right or top edge is not.
constexpr bool kTopEdgeInclusive = false;

struct Quad {
  double x0, y0, x1, y1;  // window coordinates, top-down
};

// Two triangles per axis-aligned quad, split along the diagonal chosen by `main_diagonal`.
std::vector<ClipVertex> quad_triangles(const Quad& q, bool main_diagonal, glm::vec4 color) {
  const auto v = [&](double x, double y) { return window_vertex(x, y, kFillRuleSize, kFillRuleSize, color); };
  if (main_diagonal) {
    return {v(q.x0, q.y0), v(q.x1, q.y0), v(q.x1, q.y1), v(q.x0, q.y0), v(q.x1, q.y1), v(q.x0, q.y1)};
  }
  return {v(q.x0, q.y0), v(q.x1, q.y0), v(q.x0, q.y1), v(q.x1, q.y0), v(q.x1, q.y1), v(q.x0, q.y1)};
}

// Pixels an axis-aligned quad with edges through pixel centres owns under the documented rule.
bool quad_owns(const Quad& q, int x, int y) {
  const double cx = x + 0.5;
  const double cy = y + 0.5;
  const bool in_x = cx >= q.x0 && cx < q.x1;
  const bool in_y = kTopEdgeInclusive ? (cy >= q.y0 && cy < q.y1) : (cy > q.y0 && cy <= q.y1);
  return in_x && in_y;
}

std::vector<int> draw_coverage(const std::vector<ClipVertex>& vertices) {
  Canvas canvas(kFillRuleSize, kFillRuleSize, PixelFormat::kRgba8888, false);
  draw_triangles(coverage_state(kFillRuleSize, kFillRuleSize), vertices, canvas.target());
  return canvas.red_channel();
}

void expect_coverage(const std::vector<int>& counts, const std::vector<Quad>& quads,
                     const std::string& what) {
  std::vector<int> expected(counts.size(), 0);
  for (int y = 0; y < kFillRuleSize; ++y) {
    for (int x = 0; x < kFillRuleSize; ++x) {
      for (const Quad& q : quads) {
        expected[static_cast<size_t>(y) * kFillRuleSize + x] += quad_owns(q, x, y) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(counts, expected) << what << "\nactual:\n"
                              << ascii_map(counts, kFillRuleSize, kFillRuleSize) << "expected:\n"
                              << ascii_map(expected, kFillRuleSize, kFillRuleSize);
}

TEST(FillRule, QuadSplitByEitherDiagonalFillsEachPixelOnce) {
  const Quad q{2.5, 3.5, 10.5, 9.5};
  for (bool diagonal : {true, false}) {
    expect_coverage(draw_coverage(quad_triangles(q, diagonal, coverage_color())), {q},
                    diagonal ? "main diagonal" : "anti-diagonal");
  }
}

TEST(FillRule, HorizontalSharedEdgeThroughPixelCentres) {
  const Quad upper{2.5, 3.5, 20.5, 9.5};
  const Quad lower{2.5, 9.5, 20.5, 17.5};
  std::vector<ClipVertex> vertices = quad_triangles(upper, true, coverage_color());
  const std::vector<ClipVertex> more = quad_triangles(lower, false, coverage_color());
  vertices.insert(vertices.end(), more.begin(), more.end());
  expect_coverage(draw_coverage(vertices), {upper, lower}, "two quads stacked");
}

TEST(FillRule, VerticalSharedEdgeThroughPixelCentres) {
  const Quad left{2.5, 3.5, 11.5, 20.5};
  const Quad right{11.5, 3.5, 25.5, 20.5};
  std::vector<ClipVertex> vertices = quad_triangles(left, false, coverage_color());
  const std::vector<ClipVertex> more = quad_triangles(right, true, coverage_color());
  vertices.insert(vertices.end(), more.begin(), more.end());
  expect_coverage(draw_coverage(vertices), {left, right}, "two quads side by side");
}

// Which triangle owns a centre on a shared edge: draw the two halves in different colours.
TEST(FillRule, OwnerOfCentresOnHorizontalAndVerticalEdges) {
  const Quad q{4.5, 4.5, 12.5, 12.5};
  Canvas canvas(kFillRuleSize, kFillRuleSize, PixelFormat::kRgba8888, false);
  const glm::vec4 red{1, 0, 0, 1};
  const std::vector<ClipVertex> vertices = quad_triangles(q, true, red);
  draw_triangles(plain_state(kFillRuleSize, kFillRuleSize), vertices, canvas.target());
  // Top edge y = 4.5, left edge x = 4.5, bottom y = 12.5, right x = 12.5 (corners excluded here).
  for (int i = 5; i < 12; ++i) {
    EXPECT_EQ(canvas.pixel(4, i).r, 255) << "left edge centre (4, " << i << ") must be filled";
    EXPECT_EQ(canvas.pixel(12, i).r, 0) << "right edge centre (12, " << i << ") must not be filled";
    EXPECT_EQ(canvas.pixel(i, 4).r, kTopEdgeInclusive ? 255 : 0) << "top edge centre (" << i << ", 4)";
    EXPECT_EQ(canvas.pixel(i, 12).r, kTopEdgeInclusive ? 0 : 255) << "bottom edge centre (" << i << ", 12)";
  }
}

// A sloped shared edge through centres: x + y = const. Pixels on it go to exactly one triangle, the
// one lying to the right of the edge (the edge is a left edge of that triangle).
TEST(FillRule, DiagonalSharedEdgeThroughPixelCentres) {
  Canvas canvas(kFillRuleSize, kFillRuleSize, PixelFormat::kRgba8888, false);
  RenderState state = plain_state(kFillRuleSize, kFillRuleSize);
  state.blend = BlendMode::kAdditive;
  const auto v = [](double x, double y, glm::vec4 c) {
    return window_vertex(x, y, kFillRuleSize, kFillRuleSize, c);
  };
  const glm::vec4 upper_left{1.0f / 255.0f, 0, 0, 0};   // adds 1 to red
  const glm::vec4 lower_right{0, 1.0f / 255.0f, 0, 0};  // adds 1 to green
  // Square 2.5..22.5 split by the anti-diagonal from (22.5, 2.5) to (2.5, 22.5).
  const std::vector<ClipVertex> vertices = {v(2.5, 2.5, upper_left),    v(22.5, 2.5, upper_left),
                                            v(2.5, 22.5, upper_left),   v(22.5, 2.5, lower_right),
                                            v(22.5, 22.5, lower_right), v(2.5, 22.5, lower_right)};
  draw_triangles(state, vertices, canvas.target());
  for (int y = 3; y < 22; ++y) {
    const int x = 25 - y - 1;  // centre (x + 0.5) + (y + 0.5) = 25 lies on the diagonal
    const Rgba8 p = canvas.pixel(x, y);
    EXPECT_EQ(p.r + p.g, 1) << "diagonal centre (" << x << ", " << y << ") filled " << p.r + p.g << " times";
    // The second triangle lies to the right of the diagonal (larger x on the same row).
    EXPECT_EQ(p.g, 1) << "diagonal centre (" << x << ", " << y << ") belongs to the triangle on its right";
  }
}

// Many triangles meeting at one vertex placed exactly on a pixel centre, with edges through further
// centres: the shared centre and every centre on a spoke is filled exactly once.
TEST(FillRule, FanAroundAPixelCentreFillsItOnce) {
  const double cx = 15.5;
  const double cy = 15.5;
  const int offsets[][2] = {{8, 0}, {8, 8}, {0, 8}, {-8, 8}, {-8, 0}, {-8, -8}, {0, -8}, {8, -8}, {8, 0}};
  // The second round squashes y by ½: spokes of slope ±½ pass through every other centre.
  for (double y_scale : {1.0, 0.5}) {
    std::vector<ClipVertex> vertices;
    for (int i = 0; i < 8; ++i) {
      const int* a = offsets[i];
      const int* b = offsets[i + 1];
      vertices.push_back(window_vertex(cx, cy, kFillRuleSize, kFillRuleSize, coverage_color()));
      vertices.push_back(
          window_vertex(cx + a[0], cy + a[1] * y_scale, kFillRuleSize, kFillRuleSize, coverage_color()));
      vertices.push_back(
          window_vertex(cx + b[0], cy + b[1] * y_scale, kFillRuleSize, kFillRuleSize, coverage_color()));
    }
    const std::vector<int> counts = draw_coverage(vertices);
    EXPECT_EQ(counts[15 * kFillRuleSize + 15], 1) << ascii_map(counts, kFillRuleSize, kFillRuleSize);
    int over = 0;
    for (int c : counts) {
      over += c > 1 ? 1 : 0;
    }
    EXPECT_EQ(over, 0) << ascii_map(counts, kFillRuleSize, kFillRuleSize);
  }
}

// The fill rule must not depend on the winding: the same quad drawn CW and CCW owns the same pixels.
TEST(FillRule, IndependentOfWinding) {
  const Quad q{3.5, 5.5, 17.5, 12.5};
  std::vector<ClipVertex> ccw = quad_triangles(q, true, coverage_color());
  std::vector<ClipVertex> cw = ccw;
  std::swap(cw[1], cw[2]);
  std::swap(cw[4], cw[5]);
  EXPECT_EQ(draw_coverage(ccw), draw_coverage(cw));
  expect_coverage(draw_coverage(cw), {q}, "clockwise");
}

}  // namespace
}  // namespace gazelight::raster::testing
