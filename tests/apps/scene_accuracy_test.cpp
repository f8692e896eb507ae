// Accuracy against Mesa: every shipped scene at V8 size, two frames of its head path, rendered by
// gazelight (`gazelight bench --image`, the stereo frame the bench measures) and by Mesa's llvmpipe
// (gazelight-bench-mesa, the program of the bench's Mesa rows: the same geometry, lights after the
// frame's controllers, materials, textures and render states). Each frame: at least 99% of pixels within
// 2/255 and PSNR >= 40 dB. Prints one table row per frame and writes a diff image for each.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>

#include "cli_run.hpp"
#include "gazelight/platform/image_io.hpp"
#include "image_compare.hpp"

namespace {

using gazelight::test::CliRun;

struct SceneFrame {
  const char* scene;
  int frame;
};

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
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, SceneAccuracy,
                         ::testing::Values(SceneFrame{"demo", 0}, SceneFrame{"lit-demo", 0},
                                           SceneFrame{"helicopter", 60}, SceneFrame{"helicopter", 180},
                                           SceneFrame{"tv-room", 60}, SceneFrame{"tv-room", 180}),
                         [](const ::testing::TestParamInfo<SceneFrame>& param_info) {
                           std::string n = std::string(param_info.param.scene) + "_frame" +
                                           std::to_string(param_info.param.frame);
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
