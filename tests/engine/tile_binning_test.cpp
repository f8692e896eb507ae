// Every scene in scenes/ through FrameLoop: binned on 1, 2, 3 and 4 threads gives the frame the
// immediate draw calls give, bit for bit (colour and depth), with the eye's viewport not aligned to
// the tiles (the right half of a side-by-side target). A failure names the scene, the frame, the
// thread count, both hashes and the first differing pixel.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>

#include "engine_test_support.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine::test {
namespace {

constexpr int kEyeWidth = 150;
constexpr int kEyeHeight = 110;

uint64_t hash_of(const EyeTarget& eye) {
  uint64_t hash = 14695981039346656037ull;
  auto add = [&](uint8_t byte) { hash = (hash ^ byte) * 1099511628211ull; };
  for (uint8_t byte : eye.color.bytes()) add(byte);
  for (int y = 0; y < eye.color.height(); ++y) {
    for (int x = 0; x < eye.color.width(); ++x) {
      const uint32_t depth = eye.depth.value(x, y);
      for (int shift = 0; shift < 32; shift += 8) add(static_cast<uint8_t>(depth >> shift));
    }
  }
  return hash;
}

// Empty when identical, else the hashes and the first differing pixel.
std::string difference(const EyeTarget& reference, const EyeTarget& candidate) {
  std::ostringstream out;
  out << "hash " << std::hex << hash_of(reference) << " (immediate) vs " << hash_of(candidate) << std::dec
      << " (binned); ";
  for (int y = 0; y < reference.color.height(); ++y) {
    for (int x = 0; x < reference.color.width(); ++x) {
      const raster::Rgba8 a = reference.color.pixel(x, y);
      const raster::Rgba8 b = candidate.color.pixel(x, y);
      if (std::memcmp(&a, &b, sizeof(a)) != 0) {
        out << "colour differs first at (" << x << ", " << y << "): " << int{a.r} << "," << int{a.g} << ","
            << int{a.b} << "," << int{a.a} << " vs " << int{b.r} << "," << int{b.g} << "," << int{b.b} << ","
            << int{b.a};
        return out.str();
      }
      if (reference.depth.value(x, y) != candidate.depth.value(x, y)) {
        out << "depth differs first at (" << x << ", " << y << "): " << reference.depth.value(x, y) << " vs "
            << candidate.depth.value(x, y);
        return out.str();
      }
    }
  }
  return {};
}

TEST(TileBinning, EveryShippedSceneOnOneToFourThreadsMatchesImmediate) {
  const std::filesystem::path directory = std::filesystem::path(GAZELIGHT_SOURCE_DIR) / "scenes";
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().filename().string();
    Result<std::unique_ptr<FrameLoop>> loaded = FrameLoop::load(entry.path().string());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    FrameLoop& loop = *loaded.value();
    EXPECT_TRUE(loop.tile_binning()) << "binning is the default";
    const raster::PixelRect viewport{kEyeWidth, 0, kEyeWidth, kEyeHeight};
    const float aspect = static_cast<float>(kEyeWidth) / static_cast<float>(kEyeHeight);
    for (int frame = 0; frame < 3; ++frame) {
      const double t = loop.duration_s() * frame / 3.0;
      loop.update(t);
      const hmd::Camera camera = head_camera(loop.head_path().pose(t), loop.scene().camera, aspect);
      EyeTarget reference(2 * kEyeWidth, kEyeHeight);
      loop.set_tile_binning(false);
      raster::DrawStats reference_stats;
      loop.render_eye(camera, reference.target(), viewport, nullptr, &reference_stats);
      EXPECT_GT(reference_stats.fragments_written, 1000u) << name << " must actually draw";
      loop.set_tile_binning(true);
      for (int threads = 1; threads <= 4; ++threads) {
        ASSERT_TRUE(loop.set_render_threads(threads).ok());
        EXPECT_EQ(loop.render_threads(), threads);
        EyeTarget binned(2 * kEyeWidth, kEyeHeight);
        raster::DrawStats stats;
        loop.render_eye(camera, binned.target(), viewport, nullptr, &stats);
        const std::string diff = difference(reference, binned);
        EXPECT_TRUE(diff.empty()) << name << " frame " << frame << ", " << threads << " threads: " << diff;
        EXPECT_EQ(stats.fragments_written, reference_stats.fragments_written) << name << ", " << threads;
        EXPECT_EQ(stats.triangles_rasterized, reference_stats.triangles_rasterized)
            << name << ", " << threads;
      }
    }
    ++scenes;
  }
  EXPECT_GE(scenes, 4) << "scenes/ should hold the shipped scenes";
}

TEST(TileBinning, RenderThreadsOutOfRangeFailAndKeepTheSetting) {
  auto loop = load_shipped("tv-room.json");
  ASSERT_NE(loop, nullptr);
  ASSERT_TRUE(loop->set_render_threads(2).ok());
  const Status zero = loop->set_render_threads(0);
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().message.find("threads = 0"), std::string::npos) << zero.error().message;
  EXPECT_FALSE(loop->set_render_threads(raster::kMaxRenderThreads + 1).ok());
  EXPECT_EQ(loop->render_threads(), 2);
}

}  // namespace
}  // namespace gazelight::engine::test
