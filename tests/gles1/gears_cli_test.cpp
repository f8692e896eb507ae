// gazelight-gears, a plain GL ES 1.1 program, through eglSwapBuffers onto the PNG display: both
// V8 eyes side by side with all three gears in each, the eyes seen from ±IPD/2; a display that
// cannot be opened or an unknown HMD is an error naming it, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "gazelight/platform/image_io.hpp"

namespace {

using gazelight::test::CliRun;

CliRun gears(const std::string& arguments, const std::filesystem::path& dir) {
  return gazelight::test::run_shell(std::string(GAZELIGHT_GEARS) + " " + arguments, dir);
}

TEST(GearsCli, DrawsBothV8EyesThroughEglSwapBuffers) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("gears-cli");
  const CliRun run = gears("--frames 2 --display png:" + (dir / "out").string(), dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("2 frames of 1280x480 (v8), GL error 0x0000"), std::string::npos) << run.out;
  gazelight::Result<gazelight::platform::RgbaImage> frame =
      gazelight::platform::load_image((dir / "out" / "frame-000001.png").string());
  ASSERT_TRUE(frame) << frame.error().message;
  ASSERT_EQ(frame->width, 1280);
  ASSERT_EQ(frame->height, 480);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "frame-000002.png"));
  // Each eye shows the red, green and blue gears; the eyes differ (parallax) but not by much.
  long differ = 0;
  for (int eye = 0; eye < 2; ++eye) {
    long red = 0, green = 0, blue = 0;
    for (int y = 0; y < 480; ++y) {
      for (int x = 0; x < 640; ++x) {
        const uint8_t* p = &frame->rgba[(static_cast<size_t>(y) * 1280 + eye * 640 + x) * 4];
        red += p[0] > 120 && p[1] < 60 && p[2] < 60 ? 1 : 0;
        green += p[1] > 120 && p[0] < 60 && p[2] < 100 ? 1 : 0;
        blue += p[2] > 120 && p[0] < 100 && p[1] < 100 ? 1 : 0;
        if (eye == 1) {
          const uint8_t* left = &frame->rgba[(static_cast<size_t>(y) * 1280 + x) * 4];
          differ += left[0] != p[0] || left[1] != p[1] || left[2] != p[2] ? 1 : 0;
        }
      }
    }
    EXPECT_GT(red, 5000) << "eye " << eye;
    EXPECT_GT(green, 1000) << "eye " << eye;
    EXPECT_GT(blue, 1000) << "eye " << eye;
  }
  EXPECT_GT(differ, 500);
  EXPECT_LT(differ, 640 * 480 / 4);
}

TEST(GearsCli, AnUnopenableDisplayOrUnknownHmdIsNamed) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("gears-cli");
  const CliRun no_device = gears("--frames 1 --display fbdev:/dev/no-such-fb", dir);
  EXPECT_EQ(no_device.exit_code, 2);
  EXPECT_NE(no_device.err.find("/dev/no-such-fb"), std::string::npos) << no_device.err;
  const CliRun no_hmd = gears("--frames 1 --hmd nonesuch --display png:" + (dir / "x").string(), dir);
  EXPECT_EQ(no_hmd.exit_code, 2);
  EXPECT_NE(no_hmd.err.find("unknown HMD profile 'nonesuch'"), std::string::npos) << no_hmd.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  const CliRun bad = gears("--frames 0", dir);
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
