// Golden images: small scenes drawn directly with the raster API, compared exactly with
// tests/golden/<name>.png. On a mismatch check_golden() writes <build>/test-output/<name>-diff.png
// and -actual.png. Regenerate after an intended change with tools/update-golden.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat4x4.hpp>

#include "gazelight/platform/image_io.hpp"
#include "image_compare.hpp"
#include "raster_test_support.hpp"

namespace gazelight::raster::testing {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;

ClipVertex at(const glm::mat4& mvp, glm::vec3 p, glm::vec4 color, glm::vec2 uv = {0, 0}) {
  ClipVertex v;
  v.clip = mvp * glm::vec4(p, 1.0f);
  v.color = color;
  v.uv = uv;
  return v;
}

struct Frame {
  ColorBuffer color;
  DepthBuffer depth;
  Frame(int width, int height, PixelFormat format) : color(width, height, format), depth(width, height) {}
  RenderTarget target() { return RenderTarget{color.view(), depth.view()}; }
};

// Draws `scene` with both fill paths; the vector one must match the scalar one exactly, and the
// scalar one must match the golden file.
template <typename Scene>
void expect_golden(const std::string& name, PixelFormat format, Scene scene) {
  Frame scalar(kWidth, kHeight, format);
  Frame vector(kWidth, kHeight, format);
  scene(scalar, FillPath::kScalar);
  scene(vector, FillPath::kVector);
  const std::vector<uint8_t> image = test::to_rgba(scalar.color);
  ASSERT_EQ(image, test::to_rgba(vector.color))
      << name << ": the vector fill path differs from the scalar one";
  const std::string message = test::check_golden(name, image, kWidth, kHeight);
  EXPECT_TRUE(message.empty()) << message;
}

// Overlapping Gouraud triangles resolved by the depth buffer, one of them piercing another.
void gouraud_scene(Frame& frame, FillPath path) {
  frame.color.clear(Rgba8{20, 24, 32, 255});
  frame.depth.clear(1.0);
  RenderState state = plain_state(kWidth, kHeight);
  state.fill_path = path;
  state.depth_test = true;
  state.depth_write = true;
  state.cull = CullMode::kBack;
  const std::vector<ClipVertex> vertices = {
      // Big RGB triangle, tilted in depth.
      {{-0.9f, -0.8f, 0.5f, 1}, {1, 0, 0, 1}},
      {{0.7f, -0.9f, -0.2f, 1}, {0, 1, 0, 1}},
      {{-0.2f, 0.9f, 0.1f, 1}, {0, 0, 1, 1}},
      // Yellow-magenta triangle piercing it.
      {{-0.3f, -0.5f, -0.6f, 1}, {1, 1, 0, 1}},
      {{0.95f, 0.1f, 0.9f, 1}, {1, 0, 1, 1}},
      {{0.2f, 0.85f, -0.3f, 1}, {0, 1, 1, 1}},
      // A thin sliver and a small triangle in front.
      {{-0.95f, 0.7f, -0.9f, 1}, {1, 1, 1, 1}},
      {{0.9f, 0.6f, -0.9f, 1}, {0.5f, 0.5f, 0.5f, 1}},
      {{0.9f, 0.63f, -0.9f, 1}, {1, 1, 1, 1}},
      {{-0.6f, -0.2f, -0.95f, 1}, {1, 0.5f, 0, 1}},
      {{-0.35f, -0.25f, -0.95f, 1}, {1, 0.5f, 0, 1}},
      {{-0.5f, 0.05f, -0.95f, 1}, {1, 1, 0.5f, 1}},
      // Clockwise (back-facing): culled, must not appear.
      {{-0.9f, -0.9f, -1.0f, 1}, {1, 1, 1, 1}},
      {{-0.9f, 0.9f, -1.0f, 1}, {1, 1, 1, 1}},
      {{0.9f, -0.9f, -1.0f, 1}, {1, 1, 1, 1}},
  };
  draw_triangles(state, vertices, frame.target());
}

// A procedural checker: 8 × 8 texels of two colours, with a gradient in one corner.
Texture checker_texture() {
  std::vector<Rgba8> texels;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool dark = ((x / 2) + (y / 2)) % 2 == 0;
      Rgba8 c = dark ? Rgba8{40, 60, 120, 255} : Rgba8{240, 230, 200, 255};
      if (x == 7 && y == 0) {
        c = Rgba8{255, 0, 0, 255};  // marks texel (7, 0): s near 1, t near 0
      }
      texels.push_back(c);
    }
  }
  return Texture(8, 8, texels);
}

// A floor quad in perspective, textured with repeat and bilinear filtering, colour-modulated.
void textured_scene(Frame& frame, FillPath path, TextureFilter filter) {
  static const Texture texture = checker_texture();
  frame.color.clear(Rgba8{90, 140, 200, 255});
  frame.depth.clear(1.0);
  const glm::mat4 projection = glm::perspective(glm::radians(60.0f), 4.0f / 3.0f, 0.5f, 40.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 1.5f, 2.0f), glm::vec3(0, 0, -6), glm::vec3(0, 1, 0));
  const glm::mat4 mvp = projection * view;
  RenderState state = plain_state(kWidth, kHeight);
  state.fill_path = path;
  state.depth_test = true;
  state.depth_write = true;
  state.texture = &texture;
  state.sampler.filter = filter;
  state.tex_env = TexEnv::kModulate;
  // The floor reaches behind the camera: near clipping cuts it.
  const float e = 20.0f;
  const std::vector<ClipVertex> vertices = {
      at(mvp, {-e, 0, 5}, {1, 1, 1, 1}, {0, 0}),        at(mvp, {e, 0, 5}, {1, 0.8f, 0.8f, 1}, {8, 0}),
      at(mvp, {e, 0, -35}, {0.6f, 0.6f, 1, 1}, {8, 8}), at(mvp, {-e, 0, 5}, {1, 1, 1, 1}, {0, 0}),
      at(mvp, {e, 0, -35}, {0.6f, 0.6f, 1, 1}, {8, 8}), at(mvp, {-e, 0, -35}, {1, 1, 1, 1}, {0, 8})};
  draw_triangles(state, vertices, frame.target());
  // A clamped, DECAL-textured upright square.
  state.sampler.wrap_s = TextureWrap::kClampToEdge;
  state.sampler.wrap_t = TextureWrap::kClampToEdge;
  state.tex_env = TexEnv::kDecal;
  const std::vector<ClipVertex> square = {at(mvp, {-1.5f, 0.1f, -4}, {0, 1, 0, 1}, {-0.25f, 1.25f}),
                                          at(mvp, {0.5f, 0.1f, -4}, {0, 1, 0, 1}, {1.25f, 1.25f}),
                                          at(mvp, {0.5f, 2.1f, -4}, {0, 1, 0, 1}, {1.25f, -0.25f}),
                                          at(mvp, {-1.5f, 0.1f, -4}, {0, 1, 0, 1}, {-0.25f, 1.25f}),
                                          at(mvp, {0.5f, 2.1f, -4}, {0, 1, 0, 1}, {1.25f, -0.25f}),
                                          at(mvp, {-1.5f, 2.1f, -4}, {0, 1, 0, 1}, {-0.25f, -0.25f})};
  draw_triangles(state, square, frame.target());
}

// Alpha-blended and additive triangles over an opaque background, with depth writes off.
void blended_scene(Frame& frame, FillPath path) {
  frame.color.clear(Rgba8{0, 0, 0, 255});
  frame.depth.clear(1.0);
  RenderState state = plain_state(kWidth, kHeight);
  state.fill_path = path;
  state.depth_test = true;
  state.depth_write = true;
  // Opaque back wall with a gradient.
  const std::vector<ClipVertex> wall = {
      {{-1, -1, 0.5f, 1}, {0.2f, 0.2f, 0.2f, 1}}, {{1, -1, 0.5f, 1}, {0.2f, 0.2f, 0.6f, 1}},
      {{1, 1, 0.5f, 1}, {0.6f, 0.6f, 0.6f, 1}},   {{-1, -1, 0.5f, 1}, {0.2f, 0.2f, 0.2f, 1}},
      {{1, 1, 0.5f, 1}, {0.6f, 0.6f, 0.6f, 1}},   {{-1, 1, 0.5f, 1}, {0.6f, 0.2f, 0.2f, 1}}};
  draw_triangles(state, wall, frame.target());
  state.depth_write = false;
  state.blend = BlendMode::kAlpha;
  const std::vector<ClipVertex> glass = {{{-0.8f, -0.7f, 0, 1}, {1, 0, 0, 0.5f}},
                                         {{0.4f, -0.7f, 0, 1}, {1, 0, 0, 0.5f}},
                                         {{-0.2f, 0.6f, 0, 1}, {1, 0, 0, 0.1f}},
                                         {{-0.4f, -0.4f, 0, 1}, {0, 1, 0, 0.75f}},
                                         {{0.8f, -0.3f, 0, 1}, {0, 1, 0, 0.25f}},
                                         {{0.3f, 0.8f, 0, 1}, {0, 1, 0, 0.5f}},
                                         // Behind the wall: depth test rejects it.
                                         {{-1, -1, 0.8f, 1}, {1, 1, 1, 1}},
                                         {{1, -1, 0.8f, 1}, {1, 1, 1, 1}},
                                         {{0, 1, 0.8f, 1}, {1, 1, 1, 1}}};
  draw_triangles(state, glass, frame.target());
  state.blend = BlendMode::kAdditive;
  // A beam-like additive cone (fan) that saturates where it overlaps itself twice.
  std::vector<ClipVertex> beam;
  for (int i = 0; i < 6; ++i) {
    const float a0 = static_cast<float>(i) * 0.25f - 0.6f;
    const float a1 = a0 + 0.4f;
    beam.push_back({{0.0f, 0.95f, -0.5f, 1}, {0.6f, 0.5f, 0.1f, 1}});
    beam.push_back({{std::sin(a0), -0.9f, -0.5f, 1}, {0.05f, 0.05f, 0.0f, 1}});
    beam.push_back({{std::sin(a1), -0.9f, -0.5f, 1}, {0.05f, 0.05f, 0.0f, 1}});
  }
  draw_triangles(state, beam, frame.target());
}

// Two eyes side by side in one XRGB8888 target: the same cube seen from two eye positions, each
// eye limited by its viewport and scissor, plus secondary colour highlights.
void two_eye_scene(Frame& frame, FillPath path) {
  frame.color.clear(Rgba8{10, 10, 10, 255});
  frame.depth.clear(1.0);
  const int eye_width = kWidth / 2;
  const glm::mat4 projection =
      glm::perspective(glm::radians(70.0f), static_cast<float>(eye_width) / kHeight, 0.1f, 20.0f);
  // Cube faces as quads, each with its colour; CCW seen from outside.
  const glm::vec3 corners[8] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6},
                           {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
  const glm::vec4 colors[6] = {{1, 0.3f, 0.3f, 1}, {0.3f, 1, 0.3f, 1}, {0.3f, 0.3f, 1, 1},
                               {1, 1, 0.3f, 1},    {0.3f, 1, 1, 1},    {1, 0.3f, 1, 1}};
  for (int eye = 0; eye < 2; ++eye) {
    const float offset = eye == 0 ? -0.3f : 0.3f;
    const glm::mat4 view = glm::lookAt(glm::vec3(offset, 1.8f, 3.6f), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
    const glm::mat4 model = glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(0, 1, 0));
    const glm::mat4 mvp = projection * view * model;
    RenderState state = plain_state(kWidth, kHeight);
    state.fill_path = path;
    state.viewport = PixelRect{eye * eye_width, 0, eye_width, kHeight};
    state.scissor_enabled = true;
    state.scissor = PixelRect{eye * eye_width + 2, 2, eye_width - 4, kHeight - 4};
    state.depth_test = true;
    state.depth_write = true;
    state.cull = CullMode::kBack;
    state.secondary_color = true;
    std::vector<ClipVertex> vertices;
    for (int f = 0; f < 6; ++f) {
      const int order[6] = {0, 1, 2, 0, 2, 3};
      for (int k : order) {
        ClipVertex v = at(mvp, corners[faces[f][k]], colors[f]);
        v.secondary = k == 2 ? glm::vec3(0.5f) : glm::vec3(0.0f);  // a highlight in one corner
        vertices.push_back(v);
      }
    }
    draw_triangles(state, vertices, frame.target());
  }
}

TEST(Golden, GouraudTriangles) {
  expect_golden("gouraud_triangles", PixelFormat::kRgba8888, gouraud_scene);
}

TEST(Golden, TexturedPerspectiveQuadBilinear) {
  expect_golden("textured_quad_bilinear", PixelFormat::kRgba8888,
                [](Frame& f, FillPath p) { textured_scene(f, p, TextureFilter::kBilinear); });
}

TEST(Golden, TexturedPerspectiveQuadNearest) {
  expect_golden("textured_quad_nearest", PixelFormat::kRgba8888,
                [](Frame& f, FillPath p) { textured_scene(f, p, TextureFilter::kNearest); });
}

TEST(Golden, BlendedTriangles) {
  expect_golden("blended_triangles", PixelFormat::kRgba8888, blended_scene);
}

TEST(Golden, GouraudTrianglesRgb565) {
  expect_golden("gouraud_triangles_rgb565", PixelFormat::kRgb565, gouraud_scene);
}

TEST(Golden, TwoEyesSideBySideXrgb8888) {
  expect_golden("two_eyes_xrgb8888", PixelFormat::kXrgb8888, two_eye_scene);
}

// The blended golden holds the alpha the render wrote (not all 255), and a render whose alpha
// alone differs from it differs in the comparison golden checks use.
TEST(Golden, AlphaIsPartOfTheComparison) {
  Frame frame(kWidth, kHeight, PixelFormat::kRgba8888);
  blended_scene(frame, FillPath::kScalar);
  std::vector<uint8_t> image = test::to_rgba(frame.color);
  ASSERT_TRUE(test::check_golden("blended_triangles", image, kWidth, kHeight).empty());
  size_t translucent = 0;
  for (size_t i = 3; i < image.size(); i += 4) translucent += image[i] != 255 ? 1 : 0;
  EXPECT_GT(translucent, 100u) << "the scene writes alpha below 1";
  image[(static_cast<size_t>(kHeight / 2) * kWidth + kWidth / 2) * 4 + 3] ^= 0x10;
  const Result<platform::RgbaImage> golden =
      platform::load_image(std::string(GAZELIGHT_SOURCE_DIR) + "/tests/golden/blended_triangles.png");
  ASSERT_TRUE(golden) << golden.error().message;
  const test::ImageDifference with_alpha = test::compare_rgba(image, golden->rgba, kWidth, kHeight, 0, true);
  EXPECT_EQ(with_alpha.differing_pixels, 1);
  EXPECT_EQ(with_alpha.max_alpha_difference, 16);
  EXPECT_EQ(test::compare_rgba(image, golden->rgba, kWidth, kHeight).differing_pixels, 0) << "RGB alone";
}

}  // namespace
}  // namespace gazelight::raster::testing
