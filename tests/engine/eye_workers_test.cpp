// Eye-parallel rendering: one and two threads give the same pixels as a single FrameLoop rendering
// each eye in turn, the eyes' buffers share no page, and XRGB8888 eyes (what `gazelight run` renders)
// have the RGB of RGBA8888 eyes on every shipped scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

#include "engine_test_support.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

constexpr int kWidth = 96;
constexpr int kHeight = 72;

struct StereoCameras {
  hmd::Camera left, right;
};

StereoCameras cameras_at(const FrameLoop& loop, double t) {
  const hmd::Camera centre = head_camera(loop.head_path().pose(t), loop.scene().camera,
                                         static_cast<float>(kWidth) / static_cast<float>(kHeight));
  const glm::vec3 right = centre.orientation * glm::vec3(1.0f, 0.0f, 0.0f);
  StereoCameras eyes{centre, centre};
  eyes.left.position -= right * 0.032f;
  eyes.right.position += right * 0.032f;
  return eyes;
}

bool same_pixels(const raster::ColorView& a, const raster::ColorView& b) {
  for (int y = 0; y < a.height; ++y) {
    if (std::memcmp(a.row(y), b.row(y), static_cast<size_t>(a.width) * 4) != 0) return false;
  }
  return true;
}

void expect_threads_match_reference(const std::string& scene) {
  const std::string path = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + scene;
  auto reference = load_shipped(scene);
  ASSERT_NE(reference, nullptr);
  Result<std::unique_ptr<EyeWorkers>> one = EyeWorkers::load(path, kWidth, kHeight, 1);
  Result<std::unique_ptr<EyeWorkers>> two = EyeWorkers::load(path, kWidth, kHeight, 2);
  // Eyes in parallel, and the left eye's tiles on two threads.
  Result<std::unique_ptr<EyeWorkers>> three = EyeWorkers::load(path, kWidth, kHeight, 3);
  ASSERT_TRUE(one.ok() && two.ok() && three.ok());
  EXPECT_EQ(one.value()->threads(), 1);
  EXPECT_EQ(two.value()->threads(), 2);
  EXPECT_EQ(three.value()->threads(), 3);
  EXPECT_EQ(three.value()->loop(0).render_threads(), 2);
  EXPECT_EQ(three.value()->loop(1).render_threads(), 1);
  EyeTarget expected(kWidth, kHeight, raster::PixelFormat::kXrgb8888);  // EyeWorkers' default
  const double step = reference->duration_s() / 8.0;
  size_t nonblank_frames = 0;
  for (int frame = 0; frame < 8; ++frame) {
    const double t = step * frame;
    const StereoCameras eyes = cameras_at(*reference, t);
    one.value()->render(t, eyes.left, eyes.right);
    two.value()->render(t, eyes.left, eyes.right);
    three.value()->render(t, eyes.left, eyes.right);
    for (int eye = 0; eye < 2; ++eye) {
      reference->update(t);
      reference->render_eye(eye == 0 ? eyes.left : eyes.right, expected.target(), expected.viewport());
      const raster::ColorView want = expected.color.view();
      EXPECT_TRUE(same_pixels(one.value()->color(eye), want))
          << scene << " frame " << frame << " eye " << eye << ", one thread";
      EXPECT_TRUE(same_pixels(two.value()->color(eye), want))
          << scene << " frame " << frame << " eye " << eye << ", two threads";
      EXPECT_TRUE(same_pixels(three.value()->color(eye), want))
          << scene << " frame " << frame << " eye " << eye << ", three threads";
      if (mean_luma(expected.color, 0, 0, kWidth, kHeight) > 1.0) ++nonblank_frames;
    }
  }
  EXPECT_GT(nonblank_frames, 8u) << "the comparison needs rendered content";
}

TEST(EyeWorkers, HelicopterOneAndTwoThreadsMatchTheSingleLoop) {
  expect_threads_match_reference("helicopter.json");
}

TEST(EyeWorkers, TvRoomOneAndTwoThreadsMatchTheSingleLoop) {
  expect_threads_match_reference("tv-room.json");
}

/// Every scene file shipped in scenes/.
std::vector<std::string> shipped_scenes() {
  std::vector<std::string> scenes;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes")) {
    if (entry.is_regular_file() && entry.path().extension() == ".json")
      scenes.push_back(entry.path().string());
  }
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

/// "" when `xrgb` has the RGB of `rgba` at every pixel, else the first pixel that differs.
std::string rgb_difference(const raster::ColorView& rgba, const raster::ColorView& xrgb) {
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      const raster::Rgba8 a = raster::load_pixel(rgba.format, rgba.row(y) + static_cast<ptrdiff_t>(x) * 4);
      const raster::Rgba8 b = raster::load_pixel(xrgb.format, xrgb.row(y) + static_cast<ptrdiff_t>(x) * 4);
      if (a.r != b.r || a.g != b.g || a.b != b.b) {
        return "first differing pixel " + std::to_string(x) + "," + std::to_string(y) + ": rgba8888 " +
               std::to_string(a.r) + "," + std::to_string(a.g) + "," + std::to_string(a.b) + " vs xrgb8888 " +
               std::to_string(b.r) + "," + std::to_string(b.g) + "," + std::to_string(b.b);
      }
    }
  }
  return "";
}

// Why the eyes may render in XRGB8888 for RGBA8888 displays and the PNG sink: blending reads only the
// source alpha, so dropping the destination alpha changes no RGB bit. Both eyes, frames across each
// scene's duration, the tiled path `gazelight run` uses.
TEST(EyeWorkers, XrgbEyesHaveTheRgbOfRgbaEyesOnEveryScene) {
  const std::vector<std::string> scenes = shipped_scenes();
  ASSERT_GE(scenes.size(), 4u) << "scenes/ should hold the demo, lit-demo, helicopter and tv-room scenes";
  size_t translucent_pixels = 0;
  for (const std::string& path : scenes) {
    Result<std::unique_ptr<EyeWorkers>> rgba =
        EyeWorkers::load(path, kWidth, kHeight, 1, raster::PixelFormat::kRgba8888);
    Result<std::unique_ptr<EyeWorkers>> xrgb =
        EyeWorkers::load(path, kWidth, kHeight, 1, raster::PixelFormat::kXrgb8888);
    ASSERT_TRUE(rgba.ok()) << rgba.error().message;
    ASSERT_TRUE(xrgb.ok()) << xrgb.error().message;
    ASSERT_EQ(xrgb.value()->color(0).format, raster::PixelFormat::kXrgb8888);
    const FrameLoop& reference = xrgb.value()->loop(0);
    for (int frame = 0; frame < 4; ++frame) {
      const double t = reference.duration_s() * frame / 4.0;
      const StereoCameras eyes = cameras_at(reference, t);
      rgba.value()->render(t, eyes.left, eyes.right);
      xrgb.value()->render(t, eyes.left, eyes.right);
      for (int eye = 0; eye < 2; ++eye) {
        const raster::ColorView& a = rgba.value()->color(eye);
        EXPECT_EQ(rgb_difference(a, xrgb.value()->color(eye)), "")
            << path << " frame " << frame << " eye " << eye;
        for (int y = 0; y < a.height; ++y) {
          for (int x = 0; x < a.width; ++x) translucent_pixels += a.row(y)[x * 4 + 3] != 255 ? 1 : 0;
        }
      }
    }
  }
  // The RGBA renders carry alpha other than 255 somewhere, i.e. the alpha work XRGB8888 drops was real.
  EXPECT_GT(translucent_pixels, 0u);
}

TEST(EyeWorkers, EyeBuffersShareNoPage) {
  Result<std::unique_ptr<EyeWorkers>> workers =
      EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json", kWidth, kHeight, 2);
  ASSERT_TRUE(workers.ok());
  const auto page_of = [](const void* p) { return reinterpret_cast<uintptr_t>(p) / 4096; };
  const raster::ColorView& left = workers.value()->color(0);
  const raster::ColorView& right = workers.value()->color(1);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(left.pixels) % 4096, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(right.pixels) % 4096, 0u);
  const uintptr_t left_last = page_of(left.row(left.height - 1) + left.width * 4 - 1);
  const uintptr_t right_last = page_of(right.row(right.height - 1) + right.width * 4 - 1);
  EXPECT_TRUE(left_last < page_of(right.pixels) || right_last < page_of(left.pixels));
}

TEST(EyeWorkers, RejectsThreadCountsOutOfRange) {
  for (int threads : {0, 2 * raster::kMaxRenderThreads + 1}) {
    Result<std::unique_ptr<EyeWorkers>> workers = EyeWorkers::load(
        std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json", kWidth, kHeight, threads);
    ASSERT_FALSE(workers.ok());
    EXPECT_NE(workers.error().message.find(std::to_string(threads) + " threads"), std::string::npos)
        << workers.error().message;
  }
}

TEST(EyeWorkers, MissingSceneIsAnErrorNamingTheFile) {
  Result<std::unique_ptr<EyeWorkers>> workers =
      EyeWorkers::load("/nonexistent/scene.json", kWidth, kHeight, 2);
  ASSERT_FALSE(workers.ok());
  EXPECT_NE(workers.error().message.find("/nonexistent/scene.json"), std::string::npos)
      << workers.error().message;
}

}  // namespace
}  // namespace gazelight::engine::test
