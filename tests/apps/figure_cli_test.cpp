// `gazelight figure 3|5|lod` as a user runs it, checked by what the paper's figures show: in
// Figure 3 the lamp region amplified far above its standard-lighting brightness, in Figure 5 the
// room darkened by the negative head lamp while the TV screen stays as it is; the lod strips of
// the stated sizes with objects at several levels; a bad figure name refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/platform/image_io.hpp"

namespace {

using gazelight::test::CliRun;

gazelight::platform::RgbaImage load_panel(const std::filesystem::path& path) {
  gazelight::Result<gazelight::platform::RgbaImage> image = gazelight::platform::load_image(path.string());
  EXPECT_TRUE(image) << image.error().message;
  return image ? *image : gazelight::platform::RgbaImage{};
}

double luma_at(const gazelight::platform::RgbaImage& image, size_t pixel) {
  const uint8_t* p = image.rgba.data() + pixel * 4;
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

/// Mean luma of [x0, x1) × [y0, y1).
double mean_luma(const gazelight::platform::RgbaImage& image, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) sum += luma_at(image, static_cast<size_t>(y) * image.width + x);
  }
  return sum / ((x1 - x0) * (y1 - y0));
}

CliRun figure(const std::string& which, const std::filesystem::path& dir) {
  return gazelight::test::run_shell(
      std::string(GAZELIGHT_CLI) + " figure " + which + " --out '" + dir.string() + "'",
      gazelight::test::per_test_dir("figure-cli"));
}

TEST(FigureCli, Figure3AmplifiesTheLampItLooksAt) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("figure-cli") / "3";
  const CliRun run = figure("3", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The camera looks at the lamp: it is the centre of every panel (320 × 240).
  const double away = mean_luma(load_panel(dir / "figure3_away.png"), 140, 100, 180, 140);
  const double standard = mean_luma(load_panel(dir / "figure3_toward_standard.png"), 140, 100, 180, 140);
  const double amplified = mean_luma(load_panel(dir / "figure3_toward_amplified.png"), 140, 100, 180, 140);
  EXPECT_LT(away, standard) << "the lamp turned away is darker than the lamp on the viewer";
  EXPECT_GT(amplified, 3.0 * standard) << "amplified " << amplified << ", standard " << standard;
  const gazelight::platform::RgbaImage strip = load_panel(dir / "figure3.png");
  EXPECT_EQ(strip.width, 3 * 320);
}

TEST(FigureCli, Figure5DarkensTheRoomAndLeavesTheScreen) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("figure-cli") / "5";
  const CliRun run = figure("5", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const gazelight::platform::RgbaImage standard = load_panel(dir / "figure5_standard.png");
  const gazelight::platform::RgbaImage negative = load_panel(dir / "figure5_negative_light.png");
  ASSERT_EQ(standard.rgba.size(), negative.rgba.size());
  EXPECT_LT(mean_luma(negative, 0, 0, 320, 240), 0.7 * mean_luma(standard, 0, 0, 320, 240));
  // The screen: the brightest 2 % of the standard panel. It is a light source, drawn unlit: the
  // negative head lamp leaves it as it is.
  const size_t pixels = standard.rgba.size() / 4;
  std::vector<std::pair<double, size_t>> brightest;
  for (size_t i = 0; i < pixels; ++i) brightest.emplace_back(luma_at(standard, i), i);
  std::partial_sort(brightest.begin(), brightest.begin() + static_cast<std::ptrdiff_t>(pixels / 50),
                    brightest.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  double change = 0.0;
  for (size_t k = 0; k < pixels / 50; ++k)
    change += std::abs(luma_at(negative, brightest[k].second) - brightest[k].first);
  EXPECT_GT(brightest[pixels / 50 - 1].first, 150.0) << "the screen is bright";
  EXPECT_LT(change / static_cast<double>(pixels / 50), 1.0) << "mean change of the screen's pixels";
}

TEST(FigureCli, LodWritesTheLevelsAndTheFoveationStrips) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("figure-cli") / "out";
  const CliRun run =
      gazelight::test::run_shell(std::string(GAZELIGHT_CLI) + " figure lod --out '" + dir.string() + "'",
                                 gazelight::test::per_test_dir("figure-cli"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("levels panel 4"), std::string::npos) << run.out;
  gazelight::Result<gazelight::platform::RgbaImage> levels =
      gazelight::platform::load_image((dir / "figure_lod_levels.png").string());
  ASSERT_TRUE(levels) << levels.error().message;
  EXPECT_EQ(levels->width, 4 * 320);
  EXPECT_EQ(levels->height, 240);
  // Which level colours appear: full detail near the gaze and coarser levels away from it.
  std::set<int> seen;
  for (size_t i = 0; i + 3 < levels->rgba.size(); i += 4) {
    for (int level = 0; level < 4; ++level) {
      const glm::vec4& c = gazelight::engine::FrameLoop::level_colour(level);
      const auto channel = [](float v) { return static_cast<int>(v * 255.0f + 0.5f); };
      if (std::abs(levels->rgba[i] - channel(c.r)) <= 2 &&
          std::abs(levels->rgba[i + 1] - channel(c.g)) <= 2 &&
          std::abs(levels->rgba[i + 2] - channel(c.b)) <= 2) {
        seen.insert(level);
      }
    }
  }
  EXPECT_TRUE(seen.count(0) == 1 && seen.count(3) == 1) << "levels seen: " << seen.size();
  EXPECT_GE(seen.size(), 3u);
  gazelight::Result<gazelight::platform::RgbaImage> foveation =
      gazelight::platform::load_image((dir / "figure_lod_foveation.png").string());
  ASSERT_TRUE(foveation) << foveation.error().message;
  EXPECT_EQ(foveation->width, 2 * 320);
  EXPECT_EQ(foveation->height, 240);

  const CliRun bad =
      gazelight::test::run_shell(std::string(GAZELIGHT_CLI) + " figure 4 --out '" + dir.string() + "'",
                                 gazelight::test::per_test_dir("figure-cli"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("figure"), std::string::npos) << bad.err;
}

}  // namespace
