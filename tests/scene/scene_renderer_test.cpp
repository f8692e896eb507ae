// The scene renderer: what lands in the target (colours, culling, depth, blending, textures,
// viewports) and the draw order (opaque first, blended back to front).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "gazelight/platform/image_io.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"
#include "scene_test_support.hpp"

namespace gazelight::scene {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

Scene parse(const std::string& text, const std::string& path = "test.json") {
  Result<Scene> scene = parse_scene(text, path);
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene.ok() ? std::move(scene).value() : Scene{};
}

/// A scene text: camera at (0, 0, 5) looking at the origin, black background, the given objects.
std::string scene_text(const std::string& objects, const std::string& camera_position = "[0, 0, 5]") {
  return R"({"camera": {"position": )" + camera_position + R"(, "target": [0, 0, 0], "fov_y_deg": 60},
             "background": [0, 0, 1], "objects": [)" +
         objects + "]}";
}

struct Frame {
  raster::ColorBuffer color{kWidth, kHeight, raster::PixelFormat::kRgba8888};
  raster::DepthBuffer depth{kWidth, kHeight};
  raster::DrawStats stats;

  void render(const Scene& scene, SceneRenderer& renderer) {
    const raster::RenderTarget target{color.view(), depth.view()};
    renderer.render(scene.camera.camera(static_cast<float>(kWidth) / kHeight), target, &stats);
  }
  raster::Rgba8 centre() const { return color.pixel(kWidth / 2, kHeight / 2); }
  raster::Rgba8 corner() const { return color.pixel(0, 0); }
};

Frame render(const Scene& scene) {
  Frame frame;
  SceneRenderer renderer(scene);
  frame.render(scene, renderer);
  return frame;
}

constexpr raster::Rgba8 kRed{255, 0, 0, 255};
constexpr raster::Rgba8 kGreen{0, 255, 0, 255};
constexpr raster::Rgba8 kBlue{0, 0, 255, 255};

TEST(SceneRenderer, DrawsObjectsOverTheBackground) {
  const Scene scene = parse(scene_text(R"({"primitive": {"type": "box"}, "color": [1, 0, 0]})"));
  const Frame frame = render(scene);
  EXPECT_EQ(frame.centre(), kRed);
  EXPECT_EQ(frame.corner(), kBlue);
  EXPECT_EQ(frame.stats.triangles_submitted, 12u);
  // From straight ahead only the front face is visible; back-face culling drops the far side.
  EXPECT_GE(frame.stats.triangles_culled, 6u);
}

TEST(SceneRenderer, CullModesFollowTheObject) {
  // A floor grid seen from below shows its back.
  const std::string below = "[0, -5, 0.01]";
  for (const auto& [cull, drawn] :
       {std::pair{"back", false}, std::pair{"front", true}, std::pair{"none", true}}) {
    const Scene scene = parse(scene_text(R"({"primitive": {"type": "grid", "size": 2}, "color": [1, 0, 0],
                                            "render": {"cull": ")" +
                                             std::string(cull) + R"("}})",
                                         below));
    EXPECT_EQ(render(scene).centre(), drawn ? kRed : kBlue) << "cull " << cull;
  }
}

TEST(SceneRenderer, NearerObjectsHideFartherOnesWhateverTheFileOrder) {
  const std::string near_green = R"({"primitive": {"type": "box"}, "color": [0, 1, 0],
                                     "transform": {"translate": [0, 0, 1]}})";
  const std::string far_red = R"({"primitive": {"type": "box", "size": 2}, "color": [1, 0, 0],
                                  "transform": {"translate": [0, 0, -2]}})";
  EXPECT_EQ(render(parse(scene_text(near_green + "," + far_red))).centre(), kGreen);
  EXPECT_EQ(render(parse(scene_text(far_red + "," + near_green))).centre(), kGreen);
  // depth_func always: the later one wins.
  const std::string far_red_always = R"({"primitive": {"type": "box", "size": 2}, "color": [1, 0, 0],
                                         "transform": {"translate": [0, 0, -2]}, "render": {"depth_func": "always"}})";
  EXPECT_EQ(render(parse(scene_text(near_green + "," + far_red_always))).centre(), kRed);
}

TEST(SceneRenderer, AlphaBlendingMixesWithWhatIsBehind) {
  const Scene scene = parse(scene_text(
      R"({"primitive": {"type": "box"}, "color": [1, 1, 1, 0.5], "render": {"blend": "alpha", "depth_write": false}})"));
  const raster::Rgba8 c = render(scene).centre();
  // Half white over blue.
  EXPECT_NEAR(c.r, 128, 1);
  EXPECT_NEAR(c.g, 128, 1);
  EXPECT_EQ(c.b, 255);
}

TEST(SceneRenderer, AdditiveBlendingAdds) {
  const Scene scene = parse(scene_text(
      R"({"primitive": {"type": "box"}, "color": [0.5, 0.25, 0], "render": {"blend": "additive", "depth_write": false}})"));
  const raster::Rgba8 c = render(scene).centre();
  EXPECT_NEAR(c.r, 128, 1);
  EXPECT_NEAR(c.g, 64, 1);
  EXPECT_EQ(c.b, 255);
}

TEST(SceneRenderer, BlendedObjectsAreDrawnAfterOpaqueOnesBackToFront) {
  // Objects 1, 3 and 4 are blended, at z = 0, -4 and +2; 0 and 2 are opaque.
  const std::string objects = R"(
      {"primitive": {"type": "box"}, "transform": {"translate": [-3, 0, 0]}},
      {"primitive": {"type": "box"}, "render": {"blend": "alpha"}},
      {"primitive": {"type": "box"}, "transform": {"translate": [3, 0, 0]}},
      {"primitive": {"type": "box"}, "transform": {"translate": [0, 0, -4]}, "render": {"blend": "additive"}},
      {"primitive": {"type": "box"}, "transform": {"translate": [0, 0, 2]}, "render": {"blend": "alpha"}})";
  auto order_from = [&](const std::string& camera) {
    const Scene scene = parse(scene_text(objects, camera));
    SceneRenderer renderer(scene);
    Frame frame;
    frame.render(scene, renderer);
    std::vector<uint32_t> order;
    for (const DrawItem& item : renderer.last_draw_order()) {
      order.push_back(item.object);
    }
    return order;
  };
  EXPECT_EQ(order_from("[0, 0, 10]"), (std::vector<uint32_t>{0, 2, 3, 1, 4}));
  EXPECT_EQ(order_from("[0, 0, -10]"), (std::vector<uint32_t>{0, 2, 4, 1, 3}));
}

TEST(SceneRenderer, OpaqueObjectsAreDrawnFrontToBackWhenTheirOrderCannotMatter) {
  // Three opaque boxes at z = -4, +2 and 0, depth tested with LESS and written: nearest first.
  const std::string boxes = R"(
      {"primitive": {"type": "box"}, "transform": {"translate": [0, 0, -4]}},
      {"primitive": {"type": "box"}, "transform": {"translate": [0, 0, 2]}},
      {"primitive": {"type": "box"}, "transform": {"translate": [0, 0, 0]}%s})";
  auto order_from = [&](const std::string& camera, const std::string& last_render) {
    char text[1024];
    std::snprintf(text, sizeof text, boxes.c_str(), last_render.c_str());
    const Scene scene = parse(scene_text(text, camera));
    SceneRenderer renderer(scene);
    Frame frame;
    frame.render(scene, renderer);
    std::vector<uint32_t> order;
    for (const DrawItem& item : renderer.last_draw_order()) order.push_back(item.object);
    return order;
  };
  EXPECT_EQ(order_from("[0, 0, 10]", ""), (std::vector<uint32_t>{1, 2, 0}));
  EXPECT_EQ(order_from("[0, 0, -10]", ""), (std::vector<uint32_t>{0, 2, 1}));
  // One object whose pixels depend on the order (depth func ALWAYS): file order for all of them.
  EXPECT_EQ(order_from("[0, 0, 10]", R"(, "render": {"depth_func": "always"})"),
            (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(order_from("[0, 0, 10]", R"(, "render": {"depth_write": false})"),
            (std::vector<uint32_t>{0, 1, 2}));
}

TEST(SceneRenderer, SortFrontToBackBreaksTiesByObjectIndex) {
  std::vector<DrawItem> items = {{5, 1.0f}, {2, 4.0f}, {3, 1.0f}, {1, 4.0f}, {0, 9.0f}};
  sort_front_to_back(items);
  std::vector<uint32_t> order;
  for (const DrawItem& item : items) order.push_back(item.object);
  EXPECT_EQ(order, (std::vector<uint32_t>{3, 5, 1, 2, 0}));
}

TEST(SceneRenderer, SortBackToFrontBreaksTiesByObjectIndex) {
  std::vector<DrawItem> items = {{5, 1.0f}, {2, 4.0f}, {3, 1.0f}, {1, 4.0f}, {0, 9.0f}};
  sort_back_to_front(items);
  std::vector<uint32_t> order;
  for (const DrawItem& item : items) {
    order.push_back(item.object);
  }
  EXPECT_EQ(order, (std::vector<uint32_t>{0, 1, 2, 3, 5}));
}

TEST(SceneRenderer, TexturesAppearUprightWithTheImageTopAtTheTop) {
  const test::TempDir dir;
  // Top row red, green; bottom row blue, white.
  const std::vector<uint8_t> rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  ASSERT_TRUE(platform::write_png(dir.file("quad.png"), 2, 2, rgba).ok());
  // A grid stood up to face the camera (+z); it fills the view.
  const std::string path =
      dir.write("s.json", R"({"camera": {"position": [0, 0, 1], "target": [0, 0, 0], "fov_y_deg": 90},
      "objects": [{"primitive": {"type": "grid", "size": 4}, "transform": {"rotate_deg": [90, 0, 0]},
                   "texture": {"image": "quad.png", "filter": "nearest", "env": "replace"}}]})");
  Result<Scene> scene = load_scene(path);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const Frame frame = render(*scene);
  EXPECT_EQ(frame.color.pixel(kWidth / 4, kHeight / 4), kRed);
  EXPECT_EQ(frame.color.pixel(3 * kWidth / 4, kHeight / 4), kGreen);
  EXPECT_EQ(frame.color.pixel(kWidth / 4, 3 * kHeight / 4), kBlue);
  EXPECT_EQ(frame.color.pixel(3 * kWidth / 4, 3 * kHeight / 4), (raster::Rgba8{255, 255, 255, 255}));
}

TEST(SceneRenderer, VertexColorsAreInterpolated) {
  const Scene scene = parse(scene_text(R"({"primitive": {"type": "box", "size": [3, 4, 0.1]},
      "vertex_colors": {"axis": "y", "from": [0, 0, 0], "to": [1, 0, 0]}})"));
  const Frame frame = render(scene);
  // Red rises from the bottom of the box to its top.
  const int column = kWidth / 2;
  int previous = -1;
  for (int y = 36; y >= 12; y -= 4) {  // the box spans rows 8 to 40
    const int red = frame.color.pixel(column, y).r;
    EXPECT_GT(red, previous) << "row " << y;
    previous = red;
  }
}

TEST(SceneRenderer, DrawsOnlyInsideTheViewport) {
  const Scene scene = parse(scene_text(R"({"primitive": {"type": "grid", "size": 100},
                                           "transform": {"rotate_deg": [90, 0, 0]}, "color": [1, 0, 0]})"));
  raster::ColorBuffer color(kWidth, kHeight, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(kWidth, kHeight);
  const raster::Rgba8 marker{1, 2, 3, 4};
  color.clear(marker);
  depth.clear(0.25);
  SceneRenderer renderer(scene);
  const raster::PixelRect right_half{kWidth / 2, 0, kWidth / 2, kHeight};
  renderer.render(scene.camera.camera(0.5f * kWidth / kHeight), {color.view(), depth.view()}, right_half);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (x < kWidth / 2) {
        ASSERT_EQ(color.pixel(x, y), marker) << x << "," << y;
        ASSERT_EQ(depth.value(x, y), raster::depth_to_fixed(0.25)) << x << "," << y;
      } else {
        ASSERT_EQ(color.pixel(x, y), kRed) << x << "," << y;
      }
    }
  }
}

TEST(SceneRenderer, RendersTheDemoScene) {
  Result<Scene> scene = load_scene(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/demo.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const Frame frame = render(*scene);
  EXPECT_GT(frame.stats.triangles_rasterized, 100u);
  EXPECT_GT(frame.stats.fragments_written, static_cast<uint64_t>(kWidth * kHeight));
}

}  // namespace
}  // namespace gazelight::scene
