// Attribute interpolation: Gouraud colour, perspective correctness, clamping and the secondary colour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kAttributeSize = 64;

struct Barycentric {
  double a, b, c;
};

// Screen-space barycentrics of centre p in triangle (p0, p1, p2) (window coordinates).
Barycentric barycentric(glm::dvec2 p, glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2) {
  const double area = signed_area_y_up(p0, p1, p2);
  return {signed_area_y_up(p, p1, p2) / area, signed_area_y_up(p0, p, p2) / area,
          signed_area_y_up(p0, p1, p) / area};
}

// Inside by a margin, so snapping and the fill rule do not matter.
bool well_inside(const Barycentric& l) {
  return std::min({l.a, l.b, l.c}) > 0.02;
}

TEST(Attributes, GouraudColourIsScreenLinearWithEqualW) {
  const glm::dvec2 p0{3.5, 2.5}, p1{60.5, 10.5}, p2{12.5, 61.5};  // on pixel centres
  const std::vector<ClipVertex> tri = {
      window_vertex(p0.x, p0.y, kAttributeSize, kAttributeSize, {1, 0, 0, 1}),
      window_vertex(p1.x, p1.y, kAttributeSize, kAttributeSize, {0, 1, 0, 0.5f}),
      window_vertex(p2.x, p2.y, kAttributeSize, kAttributeSize, {0, 0, 1, 0})};
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(plain_state(kAttributeSize, kAttributeSize), tri, canvas.target());
  int checked = 0;
  int worst = 0;
  for (int y = 0; y < kAttributeSize; ++y) {
    for (int x = 0; x < kAttributeSize; ++x) {
      const Barycentric l = barycentric({x + 0.5, y + 0.5}, p0, p1, p2);
      if (!well_inside(l)) {
        continue;
      }
      const Rgba8 p = canvas.pixel(x, y);
      worst = std::max({worst, std::abs(p.r - to_unorm8(l.a)), std::abs(p.g - to_unorm8(l.b)),
                        std::abs(p.b - to_unorm8(l.c)), std::abs(p.a - to_unorm8(l.a + 0.5 * l.b))});
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LE(worst, 1) << "largest channel error in 8-bit steps";
}

// A vertex on a pixel centre gives exactly its colour. Under the bottom-left fill rule a vertex's
// centre is covered where a left edge meets a bottom edge: the right angle of this triangle.
TEST(Attributes, ExactVertexColourAtAVertexOnAPixelCentre) {
  const glm::vec4 corner_color{0.2f, 0.6f, 1.0f, 0.4f};
  const std::vector<ClipVertex> tri = {
      window_vertex(3.5, 60.5, kAttributeSize, kAttributeSize, corner_color),
      window_vertex(60.5, 60.5, kAttributeSize, kAttributeSize, {1, 0, 0, 1}),
      window_vertex(3.5, 3.5, kAttributeSize, kAttributeSize, {0, 1, 0, 0})};
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(plain_state(kAttributeSize, kAttributeSize), tri, canvas.target());
  EXPECT_EQ(canvas.pixel(3, 60), (Rgba8{51, 153, 255, 102}));
}

// A triangle with w = 1, 4, 2: colour must follow perspective-correct interpolation,
// attr = Σ(λi·ai/wi) / Σ(λi/wi) with screen barycentrics λ, not the screen-linear blend.
TEST(Attributes, PerspectiveCorrectWithDifferentW) {
  const glm::dvec2 p0{2.0, 2.0}, p1{62.0, 6.0}, p2{8.0, 62.0};
  const double w[3] = {1.0, 4.0, 2.0};
  const std::vector<ClipVertex> tri = {
      window_vertex(p0.x, p0.y, kAttributeSize, kAttributeSize, {1, 0, 0, 1}, 0.0, w[0]),
      window_vertex(p1.x, p1.y, kAttributeSize, kAttributeSize, {0, 1, 0, 1}, 0.0, w[1]),
      window_vertex(p2.x, p2.y, kAttributeSize, kAttributeSize, {0, 0, 1, 1}, 0.0, w[2])};
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(plain_state(kAttributeSize, kAttributeSize), tri, canvas.target());
  int checked = 0;
  int worst = 0;
  double largest_linear_difference = 0.0;
  for (int y = 0; y < kAttributeSize; ++y) {
    for (int x = 0; x < kAttributeSize; ++x) {
      const Barycentric l = barycentric({x + 0.5, y + 0.5}, p0, p1, p2);
      if (!well_inside(l)) {
        continue;
      }
      const double q0 = l.a / w[0], q1 = l.b / w[1], q2 = l.c / w[2];
      const double sum = q0 + q1 + q2;
      const Rgba8 p = canvas.pixel(x, y);
      worst = std::max({worst, std::abs(p.r - to_unorm8(q0 / sum)), std::abs(p.g - to_unorm8(q1 / sum)),
                        std::abs(p.b - to_unorm8(q2 / sum))});
      largest_linear_difference = std::max(largest_linear_difference, std::abs(q1 / sum - l.b) * 255.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LE(worst, 1) << "largest channel error in 8-bit steps";
  ASSERT_GT(largest_linear_difference, 30.0) << "the case must distinguish perspective from screen-linear";
}

// Texture coordinates are interpolated the same way: s = 1 at one vertex, read back through a
// 256-texel ramp texture with nearest filtering.
TEST(Attributes, TextureCoordinatesArePerspectiveCorrect) {
  std::vector<Rgba8> ramp;
  for (int i = 0; i < 256; ++i) {
    ramp.push_back({static_cast<uint8_t>(i), 0, 0, 255});
  }
  const Texture texture(256, 1, ramp);
  const glm::dvec2 p0{2.0, 2.0}, p1{62.0, 6.0}, p2{8.0, 62.0};
  const double w[3] = {1.0, 4.0, 2.0};
  std::vector<ClipVertex> tri = {
      window_vertex(p0.x, p0.y, kAttributeSize, kAttributeSize, glm::vec4(1), 0.0, w[0]),
      window_vertex(p1.x, p1.y, kAttributeSize, kAttributeSize, glm::vec4(1), 0.0, w[1]),
      window_vertex(p2.x, p2.y, kAttributeSize, kAttributeSize, glm::vec4(1), 0.0, w[2])};
  tri[0].uv = {0.0f, 0.5f};
  tri[1].uv = {1.0f, 0.5f};
  tri[2].uv = {0.0f, 0.5f};
  RenderState state = plain_state(kAttributeSize, kAttributeSize);
  state.texture = &texture;
  state.tex_env = TexEnv::kReplace;
  state.sampler.wrap_s = TextureWrap::kClampToEdge;
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(state, tri, canvas.target());
  int worst = 0;
  for (int y = 0; y < kAttributeSize; ++y) {
    for (int x = 0; x < kAttributeSize; ++x) {
      const Barycentric l = barycentric({x + 0.5, y + 0.5}, p0, p1, p2);
      if (!well_inside(l)) {
        continue;
      }
      const double s = (l.b / w[1]) / (l.a / w[0] + l.b / w[1] + l.c / w[2]);
      const int texel = std::min(255, static_cast<int>(std::floor(s * 256.0)));
      worst = std::max(worst, std::abs(canvas.pixel(x, y).r - texel));
    }
  }
  EXPECT_LE(worst, 1) << "texel index error";
}

TEST(Attributes, ColoursOutsideZeroToOneAreClamped) {
  std::vector<ClipVertex> tri = {
      window_vertex(0, 0, kAttributeSize, kAttributeSize, {2.0f, -1.0f, 5.0f, 3.0f}),
      window_vertex(64, 0, kAttributeSize, kAttributeSize, {2.0f, -1.0f, 5.0f, 3.0f}),
      window_vertex(0, 64, kAttributeSize, kAttributeSize, {2.0f, -1.0f, 5.0f, 3.0f})};
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(plain_state(kAttributeSize, kAttributeSize), tri, canvas.target());
  EXPECT_EQ(canvas.pixel(10, 10), (Rgba8{255, 0, 255, 255}));
}

// A colour that is the same at every vertex reaches every covered pixel rounded to the nearest
// 8-bit step, whatever the vertices' w: the plane carries c · 255 + ½, truncated per pixel.
TEST(Attributes, ConstantColourRoundsToTheNearestEightBitStep) {
  for (double w : {1.0, 0.25, 7.0}) {
    for (int step = 0; step <= 255; step += 15) {
      for (double fraction : {0.3, 0.7}) {
        const float c = std::min(1.0f, static_cast<float>((step + fraction) / 255.0));
        const int expected = std::min(255, fraction < 0.5 ? step : step + 1);
        const glm::vec4 colour{c, c, c, 1.0f};
        std::vector<ClipVertex> tri = {
            window_vertex(0, 0, kAttributeSize, kAttributeSize, colour, 0.0, w),
            window_vertex(64, 0, kAttributeSize, kAttributeSize, colour, 0.0, w * 3.0),
            window_vertex(0, 64, kAttributeSize, kAttributeSize, colour, 0.0, w * 0.5)};
        for (FillPath path : {FillPath::kScalar, FillPath::kVector}) {
          Canvas canvas(kAttributeSize, kAttributeSize);
          RenderState state = plain_state(kAttributeSize, kAttributeSize);
          state.fill_path = path;
          draw_triangles(state, tri, canvas.target());
          for (int y = 0; y < 60; y += 7) {
            for (int x = 0; x + y < 60; x += 5) {
              ASSERT_EQ(canvas.pixel(x, y).r, expected)
                  << "step " << step << " + " << fraction << ", w " << w << " at " << x << "," << y;
            }
          }
        }
      }
    }
  }
}

TEST(Attributes, SecondaryColourIsAddedWhenEnabled) {
  std::vector<ClipVertex> tri = {
      window_vertex(0, 0, kAttributeSize, kAttributeSize, {0.5f, 0.2f, 0.9f, 0.6f}),
      window_vertex(64, 0, kAttributeSize, kAttributeSize, {0.5f, 0.2f, 0.9f, 0.6f}),
      window_vertex(0, 64, kAttributeSize, kAttributeSize, {0.5f, 0.2f, 0.9f, 0.6f})};
  for (ClipVertex& v : tri) {
    v.secondary = {0.25f, 0.9f, 0.3f};
  }
  RenderState state = plain_state(kAttributeSize, kAttributeSize);
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(state, tri, canvas.target());
  const Rgba8 primary_only = canvas.pixel(10, 10);
  EXPECT_NEAR(primary_only.r, 128, 1);
  EXPECT_NEAR(primary_only.g, 51, 1);
  EXPECT_NEAR(primary_only.b, 230, 1);
  EXPECT_NEAR(primary_only.a, 153, 1);

  state.secondary_color = true;
  draw_triangles(state, tri, canvas.target());
  const Rgba8 summed = canvas.pixel(10, 10);
  EXPECT_NEAR(summed.r, 191, 1) << "0.5 + 0.25";
  EXPECT_EQ(summed.g, 255) << "0.2 + 0.9 saturates";
  EXPECT_EQ(summed.b, 255) << "0.9 + 0.3 saturates";
  EXPECT_NEAR(summed.a, 153, 1) << "alpha is not changed by the secondary colour";
}

// The secondary colour is added after the texture environment (GL_SEPARATE_SPECULAR_COLOR): a
// black texture with MODULATE leaves exactly the secondary colour.
TEST(Attributes, SecondaryColourIsAddedAfterTexturing) {
  const Texture black(1, 1, {Rgba8{0, 0, 0, 255}});
  std::vector<ClipVertex> tri = {window_vertex(0, 0, kAttributeSize, kAttributeSize, {1, 1, 1, 1}),
                                 window_vertex(64, 0, kAttributeSize, kAttributeSize, {1, 1, 1, 1}),
                                 window_vertex(0, 64, kAttributeSize, kAttributeSize, {1, 1, 1, 1})};
  for (ClipVertex& v : tri) {
    v.secondary = {0.2f, 0.4f, 0.6f};
  }
  RenderState state = plain_state(kAttributeSize, kAttributeSize);
  state.texture = &black;
  state.tex_env = TexEnv::kModulate;
  state.secondary_color = true;
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(state, tri, canvas.target());
  const Rgba8 p = canvas.pixel(5, 5);
  EXPECT_NEAR(p.r, 51, 1);
  EXPECT_NEAR(p.g, 102, 1);
  EXPECT_NEAR(p.b, 153, 1);
}

// Clipping interpolates attributes linearly in clip space: a triangle with a vertex behind the eye
// (w < 0), cut by the near plane, must show at each pixel the colour of the clip-space point of the
// original triangle seen there. That point P = Σ μi·Vi solves P.x = x_ndc·P.w, P.y = y_ndc·P.w,
// Σ μi = 1, and its colour is Σ μi·ci.
TEST(Attributes, NearClippedTriangleInterpolatesLikeTheUnclippedOne) {
  const glm::dvec4 v[3] = {{-1.2, -0.6, 0.2, 1.5}, {1.4, -0.5, 1.0, 2.5}, {0.1, -0.4, -3.0, -1.0}};
  const glm::vec4 c[3] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
  std::vector<ClipVertex> tri(3);
  for (int i = 0; i < 3; ++i) {
    tri[i].clip = glm::vec4(v[i]);
    tri[i].color = c[i];
  }
  Canvas canvas(kAttributeSize, kAttributeSize);
  draw_triangles(plain_state(kAttributeSize, kAttributeSize), tri, canvas.target());
  int checked = 0;
  int worst = 0;
  for (int y = 0; y < kAttributeSize; ++y) {
    for (int x = 0; x < kAttributeSize; ++x) {
      const double xn = 2.0 * (x + 0.5) / kAttributeSize - 1.0;
      const double yn = 1.0 - 2.0 * (y + 0.5) / kAttributeSize;
      // Rows: (Vi.x − xn·Vi.w), (Vi.y − yn·Vi.w), 1; solved by Cramer's rule.
      double m[3][3];
      for (int i = 0; i < 3; ++i) {
        m[0][i] = v[i].x - xn * v[i].w;
        m[1][i] = v[i].y - yn * v[i].w;
        m[2][i] = 1.0;
      }
      const auto det3 = [](const double a[3][3]) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
               a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
      };
      const double det = det3(m);
      double mu[3];
      for (int i = 0; i < 3; ++i) {
        double mi[3][3];
        for (int r = 0; r < 3; ++r) {
          for (int k = 0; k < 3; ++k) {
            mi[r][k] = k == i ? (r == 2 ? 1.0 : 0.0) : m[r][k];
          }
        }
        mu[i] = det3(mi) / det;
      }
      const glm::dvec4 p = mu[0] * v[0] + mu[1] * v[1] + mu[2] * v[2];
      const bool inside =
          std::min({mu[0], mu[1], mu[2]}) > 0.01 && p.w > 0.0 && p.z > -p.w + 0.05 && p.z < p.w - 0.05;
      if (!inside) {
        continue;
      }
      const Rgba8 px = canvas.pixel(x, y);
      const int expected[3] = {to_unorm8(mu[0]), to_unorm8(mu[1]), to_unorm8(mu[2])};
      worst = std::max(
          {worst, std::abs(px.r - expected[0]), std::abs(px.g - expected[1]), std::abs(px.b - expected[2])});
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_LE(worst, 1) << "largest channel error in 8-bit steps";
}

}  // namespace
}  // namespace gazelight::raster::testing
