// Accuracy against Mesa: every shipped scene at V8 size, two frames of its head path, rendered by
// gazelight (`gazelight bench --image`, the stereo frame the bench measures) and by Mesa's llvmpipe
// (gazelight-bench-mesa, the program of the bench's Mesa rows: the same geometry, lights after the
// frame's controllers, materials, textures and render states). Each frame: at least 99% of pixels within
// 2/255 and PSNR >= 40 dB. Prints one table row per frame and writes a diff image for each.
//
// The view-dependent region on its own: gazelight renders the frame again with standard GL lighting
// (every controller intensity 1, no head lamp); the pixels this changes by more than
// kRegionThreshold are where view-dependent lighting shows (the amplified lamps, the beam's glare,
// the darkened room around a luminous screen). There gazelight's frame is held against Mesa's,
// drawn with GL lighting at the controllers' intensities — an independent model of the same
// lighting — pixel by pixel, so that a wrong region cannot hide in the whole frame's 1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "gazelight/platform/image_io.hpp"
#include "image_compare.hpp"

namespace {

using gazelight::test::CliRun;

struct SceneFrame {
  const char* scene;
  int frame;
  /// Pixels view-dependent lighting must change in this frame (0: the scene has none).
  int64_t min_region_pixels = 0;
};

/// A channel difference beyond this between the view-dependent and the standard frame puts a pixel
/// in the view-dependent region.
constexpr int kRegionThreshold = 8;

struct RegionComparison {
  int64_t pixels = 0;  // in the region
  int64_t within = 0;  // of those, gazelight within 2/255 of Mesa
  int largest = 0;     // largest channel difference there
};

RegionComparison compare_region(const std::vector<uint8_t>& ours, const std::vector<uint8_t>& standard,
                                const std::vector<uint8_t>& mesa) {
  RegionComparison r;
  for (size_t i = 0; i + 3 < ours.size(); i += 4) {
    int changed = 0;
    int difference = 0;
    for (size_t c = 0; c < 3; ++c) {
      changed = std::max(changed, std::abs(int{ours[i + c]} - int{standard[i + c]}));
      difference = std::max(difference, std::abs(int{ours[i + c]} - int{mesa[i + c]}));
    }
    if (changed <= kRegionThreshold) continue;
    ++r.pixels;
    if (difference <= 2) ++r.within;
    r.largest = std::max(r.largest, difference);
  }
  return r;
}

// How ctest lists a case: by its values, not its bytes (which would change with every build).
void PrintTo(const SceneFrame& c, std::ostream* out) {
  *out << c.scene << " frame " << c.frame;
}

class SceneAccuracy : public ::testing::TestWithParam<SceneFrame> {};

std::string scene_path(const char* name) {
  return std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + name + ".json";
}

TEST_P(SceneAccuracy, MatchesLlvmpipe) {
  const SceneFrame c = GetParam();
  const std::string dir = gazelight::test::per_test_dir("scene-accuracy").string();
  const std::string name = std::string(c.scene) + "-frame" + std::to_string(c.frame);
  const std::string ours_path = dir + "/" + name + "-gazelight.png";
  const std::string mesa_path = dir + "/" + name + "-llvmpipe.png";
  const std::string common = " bench --scene " + scene_path(c.scene) +
                             " --hmd v8 --frames 1 --rounds 1 --warmup " + std::to_string(c.frame);
  const CliRun ours = gazelight::test::run_shell(
      std::string(GAZELIGHT_CLI) + common + " --no-mesa --image " + ours_path, dir);
  ASSERT_EQ(ours.exit_code, 0) << ours.err;
  const CliRun mesa = gazelight::test::run_shell(
      "GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 " + std::string(GAZELIGHT_BENCH_MESA) + " --scene " +
          scene_path(c.scene) + " --hmd v8 --frames 1 --warmup " + std::to_string(c.frame) +
          " --first-frame " + std::to_string(c.frame) + " --driver llvmpipe --image " + mesa_path,
      dir);
  ASSERT_EQ(mesa.exit_code, 0) << mesa.err;

  auto a = gazelight::platform::load_image(ours_path);
  auto b = gazelight::platform::load_image(mesa_path);
  ASSERT_TRUE(a.ok()) << a.error().message;
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_EQ(a->width, b->width);
  ASSERT_EQ(a->height, b->height);
  ASSERT_EQ(a->width, 2 * 640) << "both eyes of the V8 side by side";
  const gazelight::test::ImageDifference d =
      gazelight::test::compare_rgba(a->rgba, b->rgba, a->width, a->height, 2);
  const std::string diff =
      gazelight::test::write_diff_png("accuracy-" + name, a->rgba, b->rgba, a->width, a->height);
  const double within = 100.0 * d.fraction_within_tolerance();
  std::printf("| %s | %d | %.3f %% | %lld | %d | %.2f dB |\n", c.scene, c.frame, within,
              static_cast<long long>(d.differing_pixels), d.max_channel_difference, d.psnr_db);
  EXPECT_GE(within, 99.0) << "diff image: " << diff;
  EXPECT_GE(d.psnr_db, 40.0) << "diff image: " << diff;

  const std::string standard_path = dir + "/" + name + "-gazelight-standard.png";
  const CliRun standard = gazelight::test::run_shell(
      std::string(GAZELIGHT_CLI) + common + " --no-mesa --standard-lighting --image " + standard_path, dir);
  ASSERT_EQ(standard.exit_code, 0) << standard.err;
  auto s = gazelight::platform::load_image(standard_path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->rgba.size(), a->rgba.size());
  const RegionComparison region = compare_region(a->rgba, s->rgba, b->rgba);
  std::printf(
      "view-dependent region of %s frame %d: %lld pixels, %lld within 2/255 of Mesa, largest %d/255\n",
      c.scene, c.frame, static_cast<long long>(region.pixels), static_cast<long long>(region.within),
      region.largest);
  if (c.min_region_pixels == 0) {
    EXPECT_EQ(region.pixels, 0) << "standard and view-dependent lighting differ in a scene without it";
    return;
  }
  EXPECT_GE(region.pixels, c.min_region_pixels) << "view-dependent lighting changes too little to test";
  // Measured: 1 or 2 pixels of 100,000–560,000 beyond 2/255 (triangle edges, where the two
  // rasterizers' coverage may differ); held to 1 in 10,000.
  EXPECT_LE(region.pixels - region.within, region.pixels / 10000)
      << "pixels of the view-dependent region beyond 2/255 of Mesa";
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenes, SceneAccuracy,
    ::testing::Values(SceneFrame{"demo", 0}, SceneFrame{"lit-demo", 0},
                      // Regions measured: 100,153 and 118,551; 561,313 (the room
                      // around the screen).
                      SceneFrame{"helicopter", 60, 50000}, SceneFrame{"helicopter", 180, 60000},
                      SceneFrame{"tv-room", 60, 400000}, SceneFrame{"tv-room", 180, 400000}),
    [](const ::testing::TestParamInfo<SceneFrame>& param_info) {
      std::string n = std::string(param_info.param.scene) + "_frame" + std::to_string(param_info.param.frame);
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

}  // namespace
