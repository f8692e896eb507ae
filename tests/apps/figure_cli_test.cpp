// `gazelight figure lod` as a user runs it: two PNG strips of the stated sizes, the levels strip
// showing objects at several levels (each drawn in its level's colour), and a bad figure name
// refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "cli_run.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/platform/image_io.hpp"

namespace {

using gazelight::test::CliRun;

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
