// Coverage compared with Mesa's software GL (OSMesa, llvmpipe): flat-coloured scenes at 640×480,
// drawn by gazelight and by Mesa from the very same clip coordinates (Mesa gets them through
// glVertex4f with identity matrices, so both sides run the same clip → divide → viewport → snap).
// Every triangle has its own colour, so an identical pixel means the same triangle won it.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "image_compare.hpp"
#include "mesa_context.hpp"
#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr double kRequiredIdentical = 0.999;

struct Scene {
  std::vector<glm::vec4> clip;  // three per triangle
  std::vector<Rgba8> colors;    // one per triangle
  bool depth_test = true;
  CullMode cull = CullMode::kNone;
};

// A distinct colour per triangle: an odd multiplier scrambles the id over all 24 bits.
Rgba8 id_color(size_t id) {
  const auto v = static_cast<uint32_t>((id + 1) * 2654435761u) & 0xFFFFFFu;
  return {static_cast<uint8_t>(v >> 16), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v), 255};
}

void add_triangle(Scene& scene, glm::vec4 a, glm::vec4 b, glm::vec4 c) {
  scene.clip.insert(scene.clip.end(), {a, b, c});
  scene.colors.push_back(id_color(scene.colors.size()));
}

std::vector<uint8_t> render_gazelight(const Scene& scene, FillPath path) {
  ColorBuffer color(kWidth, kHeight, PixelFormat::kRgba8888);
  DepthBuffer depth(kWidth, kHeight);
  color.clear(Rgba8{0, 0, 0, 255});
  depth.clear(1.0);
  RenderState state = plain_state(kWidth, kHeight);
  state.depth_test = scene.depth_test;
  state.depth_write = scene.depth_test;
  state.depth_func = DepthFunc::kLess;
  state.cull = scene.cull;
  state.fill_path = path;
  std::vector<ClipVertex> vertices(scene.clip.size());
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Rgba8 c = scene.colors[i / 3];
    vertices[i].clip = scene.clip[i];
    vertices[i].color = glm::vec4(c.r, c.g, c.b, c.a) / 255.0f;
  }
  draw_triangles(state, vertices, RenderTarget{color.view(), depth.view()});
  return test::to_rgba(color);
}

std::vector<uint8_t> render_mesa(test::MesaContext& mesa, const Scene& scene) {
  glViewport(0, 0, kWidth, kHeight);
  glDepthRange(0.0, 1.0);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DITHER);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glShadeModel(GL_FLAT);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (scene.depth_test) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  if (scene.cull == CullMode::kNone) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(scene.cull == CullMode::kBack ? GL_BACK : GL_FRONT);
  }
  glBegin(GL_TRIANGLES);
  for (size_t i = 0; i < scene.clip.size(); ++i) {
    const Rgba8 c = scene.colors[i / 3];
    glColor4ub(c.r, c.g, c.b, c.a);
    glVertex4f(scene.clip[i].x, scene.clip[i].y, scene.clip[i].z, scene.clip[i].w);
  }
  glEnd();
  return mesa.read_rgba_top_down();
}

struct Comparison {
  double identical_fraction = 0.0;
  int64_t differing = 0;
  int64_t covered_only_by_gazelight = 0;
  int64_t covered_only_by_mesa = 0;
};

Comparison compare(const std::string& name, const Scene& scene) {
  // Keep llvmpipe on one thread: the machine is shared, and the result does not depend on it.
  setenv("LP_NUM_THREADS", "1", 0);
  Result<std::unique_ptr<test::MesaContext>> mesa = test::MesaContext::create(kWidth, kHeight);
  EXPECT_TRUE(mesa.ok()) << (mesa.ok() ? "" : mesa.error().message);
  if (!mesa.ok()) {
    return {};
  }
  const std::vector<uint8_t> ours = render_gazelight(scene, FillPath::kScalar);
  EXPECT_EQ(ours, render_gazelight(scene, FillPath::kVector)) << name << ": fill paths differ";
  const std::vector<uint8_t> theirs = render_mesa(**mesa, scene);
  const test::ImageDifference d = test::compare_rgba(ours, theirs, kWidth, kHeight);
  Comparison c;
  c.differing = d.differing_pixels;
  c.identical_fraction = 1.0 - static_cast<double>(d.differing_pixels) / (kWidth * kHeight);
  for (size_t i = 0; i < ours.size(); i += 4) {
    const bool ours_empty = ours[i] == 0 && ours[i + 1] == 0 && ours[i + 2] == 0;
    const bool theirs_empty = theirs[i] == 0 && theirs[i + 1] == 0 && theirs[i + 2] == 0;
    c.covered_only_by_gazelight += !ours_empty && theirs_empty ? 1 : 0;
    c.covered_only_by_mesa += ours_empty && !theirs_empty ? 1 : 0;
  }
  std::printf(
      "mesa-compare %-22s identical %.5f%% (%lld of %d pixels differ; covered only by gazelight %lld, "
      "only by Mesa %lld)\n",
      name.c_str(), 100.0 * c.identical_fraction, static_cast<long long>(c.differing), kWidth * kHeight,
      static_cast<long long>(c.covered_only_by_gazelight), static_cast<long long>(c.covered_only_by_mesa));
  ::testing::Test::RecordProperty("identical_fraction_" + name, std::to_string(c.identical_fraction));
  int listed = 0;
  for (size_t i = 0; i < ours.size() && listed < 8; i += 4) {
    if (ours[i] != theirs[i] || ours[i + 1] != theirs[i + 1] || ours[i + 2] != theirs[i + 2]) {
      std::printf("  differs at (%zu, %zu): gazelight %02x%02x%02x, Mesa %02x%02x%02x\n", (i / 4) % kWidth,
                  (i / 4) / kWidth, ours[i], ours[i + 1], ours[i + 2], theirs[i], theirs[i + 1],
                  theirs[i + 2]);
      ++listed;
    }
  }
  if (c.differing > 0) {
    const std::string diff = test::write_diff_png("mesa-" + name, ours, theirs, kWidth, kHeight);
    std::printf("  diff image: %s\n", diff.c_str());
  }
  return c;
}

glm::vec4 ndc(float x, float y, float z) {
  return {x, y, z, 1.0f};
}

TEST(MesaCoverage, RandomTriangles) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Scene scene;
  for (int t = 0; t < 400; ++t) {
    const float size = t % 20 == 0 ? 1.5f : (t % 3 == 0 ? 0.05f : 0.3f);
    const float cx = unit(rng) * 2.2f - 1.1f;
    const float cy = unit(rng) * 2.2f - 1.1f;
    const float z = unit(rng) * 1.8f - 0.9f;  // one depth per triangle: no interpenetration
    const auto corner = [&] {
      return ndc(cx + (unit(rng) - 0.5f) * size, cy + (unit(rng) - 0.5f) * size, z);
    };
    add_triangle(scene, corner(), corner(), corner());
  }
  const Comparison c = compare("random_triangles", scene);
  EXPECT_GE(c.identical_fraction, kRequiredIdentical);
}

// A UV sphere in perspective with back faces culled and per-vertex depth.
TEST(MesaCoverage, TessellatedSphere) {
  const glm::mat4 projection = glm::perspective(glm::radians(50.0f), 4.0f / 3.0f, 0.5f, 20.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0.3f, 0.8f, 3.2f), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 mvp = projection * view;
  constexpr int kSlices = 48;
  constexpr int kStacks = 24;
  const auto point = [&](int slice, int stack) {
    const double theta = 2.0 * std::numbers::pi * slice / kSlices;
    const double phi = std::numbers::pi * stack / kStacks;
    const glm::vec3 p(static_cast<float>(std::sin(phi) * std::cos(theta)), static_cast<float>(std::cos(phi)),
                      static_cast<float>(-std::sin(phi) * std::sin(theta)));
    return mvp * glm::vec4(p, 1.0f);
  };
  Scene scene;
  scene.cull = CullMode::kBack;
  for (int stack = 0; stack < kStacks; ++stack) {
    for (int slice = 0; slice < kSlices; ++slice) {
      const glm::vec4 a = point(slice, stack), b = point(slice, stack + 1), c = point(slice + 1, stack + 1),
                      d = point(slice + 1, stack);
      // Outward-facing CCW order.
      if (stack != 0) add_triangle(scene, a, b, d);
      if (stack != kStacks - 1) add_triangle(scene, d, b, c);
    }
  }
  const Comparison c = compare("sphere", scene);
  EXPECT_GE(c.identical_fraction, kRequiredIdentical);
  // Front-face culling shows the inside of the far hemisphere instead; both sides must agree on it too.
  Scene front_culled = scene;
  front_culled.cull = CullMode::kFront;
  const Comparison f = compare("sphere_front_culled", front_culled);
  EXPECT_GE(f.identical_fraction, kRequiredIdentical);
}

// A grid plane in perspective, tilted, and a second grid on top of it.
TEST(MesaCoverage, PerspectiveGrid) {
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 0.5f, 50.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0.4f, 2.0f, 4.0f), glm::vec3(0, 0, -4), glm::vec3(0, 1, 0));
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 1, 0));
  const glm::mat4 mvp = projection * view * model;
  Scene scene;
  constexpr int kCells = 32;
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const auto p = [&](int x, int z) {
        return mvp * glm::vec4(-8.0f + 16.0f * static_cast<float>(x) / kCells, 0.0f,
                               2.0f - 24.0f * static_cast<float>(z) / kCells, 1.0f);
      };
      add_triangle(scene, p(i, j), p(i + 1, j), p(i + 1, j + 1));
      add_triangle(scene, p(i, j), p(i + 1, j + 1), p(i, j + 1));
    }
  }
  const Comparison c = compare("perspective_grid", scene);
  EXPECT_GE(c.identical_fraction, kRequiredIdentical);
}

// Many tiny triangles (about 1 to 20 pixels) with depth test and random per-vertex depth.
TEST(MesaCoverage, ManySmallTriangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Scene scene;
  for (int t = 0; t < 20000; ++t) {
    const float cx = unit(rng) * 2.0f - 1.0f;
    const float cy = unit(rng) * 2.0f - 1.0f;
    const float size = 0.005f + unit(rng) * 0.02f;
    const auto corner = [&] {
      return ndc(cx + (unit(rng) - 0.5f) * size, cy + (unit(rng) - 0.5f) * size, unit(rng) * 1.8f - 0.9f);
    };
    add_triangle(scene, corner(), corner(), corner());
  }
  const Comparison c = compare("many_small_triangles", scene);
  EXPECT_GE(c.identical_fraction, kRequiredIdentical);
}

// Axis-aligned grid whose edges run exactly through pixel centres: every horizontal and vertical
// edge decides pixel ownership by the fill rule alone, so this measures whether gazelight's rule
// is Mesa's. Cells are 20 × 16 pixels; edges at x = 10.5 + 20i and y = 8.5 + 16j (window pixels).
TEST(MesaCoverage, GridWithEdgesThroughPixelCentresMatchesMesaFillRule) {
  Scene scene;
  scene.depth_test = false;
  const auto window = [](double x, double y) { return clip_from_window(x, y, kWidth, kHeight); };
  for (int j = 0; j < 29; ++j) {
    for (int i = 0; i < 31; ++i) {
      const double x0 = 10.5 + 20.0 * i, x1 = x0 + 20.0;
      const double y0 = 8.5 + 16.0 * j, y1 = y0 + 16.0;
      if ((i + j) % 2 == 0) {
        add_triangle(scene, window(x0, y0), window(x0, y1), window(x1, y1));
        add_triangle(scene, window(x0, y0), window(x1, y1), window(x1, y0));
      } else {
        add_triangle(scene, window(x0, y0), window(x0, y1), window(x1, y0));
        add_triangle(scene, window(x1, y0), window(x0, y1), window(x1, y1));
      }
    }
  }
  const Comparison c = compare("pixel_centre_grid", scene);
  EXPECT_EQ(c.differing, 0) << "the fill rule differs from Mesa's on edges through pixel centres";
}

}  // namespace
}  // namespace gazelight::raster::testing
