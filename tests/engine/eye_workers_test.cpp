// Eye-parallel rendering: 1..4 threads give the same pixels as a single FrameLoop rendering each eye
// in turn on every shipped scene, also when the right eye's tiles are all stolen by the left eye's
// thread (the balance path) and in render_single(), the eyes' buffers share no page, and XRGB8888
// eyes (what `gazelight run` renders) have the RGB of RGBA8888 eyes on every shipped scene.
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

std::string thread_config_name(int threads, bool all_stolen) {
  return std::to_string(threads) + " threads" + (all_stolen ? ", right eye's tiles all stolen" : "");
}

void expect_threads_match_reference(const std::string& scene) {
  const std::string path = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + scene;
  auto reference = load_shipped(scene);
  ASSERT_NE(reference, nullptr);
  struct Config {
    int threads;
    bool all_stolen;  // the test hook: the left eye's thread fills every tile of the right eye
  };
  // 3 and 4 threads also fill each eye's tiles on two threads (3: the left eye's only).
  const Config configs[] = {{1, false}, {2, false}, {3, false}, {4, false}, {2, true}, {3, true}};
  std::vector<std::unique_ptr<EyeWorkers>> workers;
  for (const Config& config : configs) {
    Result<std::unique_ptr<EyeWorkers>> loaded = EyeWorkers::load(path, kWidth, kHeight, config.threads);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded.value()->threads(), config.threads);
    if (config.all_stolen) {
      ASSERT_TRUE(loaded.value()->set_right_eye_tiles_all_stolen(true).ok());
    }
    workers.push_back(std::move(loaded.value()));
  }
  EXPECT_EQ(workers[2]->loop(0).render_threads(), 2);
  EXPECT_EQ(workers[2]->loop(1).render_threads(), 1);
  EXPECT_EQ(workers[3]->loop(1).render_threads(), 2);
  EyeTarget expected(kWidth, kHeight, raster::PixelFormat::kXrgb8888);  // EyeWorkers' default
  const double step = reference->duration_s() / 8.0;
  size_t nonblank_frames = 0;
  for (int frame = 0; frame < 8; ++frame) {
    const double t = step * frame;
    const StereoCameras eyes = cameras_at(*reference, t);
    for (auto& w : workers) w->render(t, eyes.left, eyes.right);
    for (int eye = 0; eye < 2; ++eye) {
      reference->update(t);
      reference->render_eye(eye == 0 ? eyes.left : eyes.right, expected.target(), expected.viewport());
      const raster::ColorView want = expected.color.view();
      for (size_t c = 0; c < workers.size(); ++c) {
        EXPECT_TRUE(same_pixels(workers[c]->color(eye), want))
            << scene << " frame " << frame << " eye " << eye << ", "
            << thread_config_name(configs[c].threads, configs[c].all_stolen);
      }
      if (mean_luma(expected.color, 0, 0, kWidth, kHeight) > 1.0) ++nonblank_frames;
    }
  }
  EXPECT_GT(nonblank_frames, 8u) << "the comparison needs rendered content";
  // Each frame opens at least one flush of the eye's one tile (96×72 in kEyeTileSize = 128-pixel
  // tiles); all were stolen. (Several tiles shared by threads: TileBinning.*, TileRenderer.*.)
  static_assert(kWidth <= kEyeTileSize && kHeight <= kEyeTileSize);
  EXPECT_GE(workers[4]->tiles_stolen(1), 8u) << scene;
  EXPECT_GE(workers[5]->tiles_stolen(1), 8u) << scene;
  EXPECT_EQ(workers[0]->tiles_stolen(0) + workers[0]->tiles_stolen(1), 0u)
      << "one thread has no one to steal";

  // render_single(): the worker fills the right eye's tiles while the caller waits for them.
  const double t = reference->duration_s() / 3.0;
  const StereoCameras eyes = cameras_at(*reference, t);
  reference->update(t);
  reference->render_eye(eyes.right, expected.target(), expected.viewport());
  const uint64_t stolen_before = workers[4]->tiles_stolen(1);
  workers[4]->render_single(1, t, eyes.right);
  EXPECT_TRUE(same_pixels(workers[4]->color(1), expected.color.view())) << scene << ", render_single";
  EXPECT_GE(workers[4]->tiles_stolen(1) - stolen_before, 1u) << scene;
}

TEST(EyeWorkers, HelicopterOneToFourThreadsMatchTheSingleLoop) {
  expect_threads_match_reference("helicopter.json");
}

TEST(EyeWorkers, TvRoomOneToFourThreadsMatchTheSingleLoop) {
  expect_threads_match_reference("tv-room.json");
}

TEST(EyeWorkers, DemoOneToFourThreadsMatchTheSingleLoop) {
  expect_threads_match_reference("demo.json");
}

TEST(EyeWorkers, LitDemoOneToFourThreadsMatchTheSingleLoop) {
  expect_threads_match_reference("lit-demo.json");
}

TEST(EyeWorkers, StealingEveryTileNeedsASecondThread) {
  Result<std::unique_ptr<EyeWorkers>> workers =
      EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json", kWidth, kHeight, 1);
  ASSERT_TRUE(workers.ok());
  const Status status = workers.value()->set_right_eye_tiles_all_stolen(true);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("needs 2 threads"), std::string::npos) << status.error().message;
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

TEST(EyeWorkers, BothEyesShareOneParsedScene) {
  Result<std::unique_ptr<EyeWorkers>> workers =
      EyeWorkers::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/tv-room.json", kWidth, kHeight, 2);
  ASSERT_TRUE(workers.ok()) << workers.error().message;
  FrameLoop& left = workers.value()->loop(0);
  FrameLoop& right = workers.value()->loop(1);
  EXPECT_EQ(&left.scene(), &right.scene());
  ASSERT_FALSE(left.scene().textures.empty());
  // A live texture written through one eye's loop is the texture the other eye draws.
  raster::Texture& texture = left.texture_for_update(0);
  EXPECT_EQ(&texture, &right.texture_for_update(0));
  EXPECT_EQ(&texture, &right.scene().textures[0]);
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
