#include <gtest/gtest.h>

#include <filesystem>

#include "display_test_support.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/platform/image_io.hpp"
#include "image_compare.hpp"

namespace gazelight::platform {
namespace {

using display_test::sized;

TEST(PngSink, WritesEveryNthFrameWithItsContent) {
  const std::string dir = test::artefact_dir() + "/png-sink-every-2";
  std::filesystem::remove_all(dir);
  Result<std::unique_ptr<DisplayBackend>> display = open_display("png:" + dir + ",every=2", sized(48, 20));
  ASSERT_TRUE(display.ok()) << display.error().message;
  DisplayBackend& sink = **display;
  EXPECT_EQ(sink.info().vsync, VsyncSource::kNone);
  // A scan-out's format, so that eyes present into it by row copies (eye_format_for_display()).
  EXPECT_EQ(sink.info().format, raster::PixelFormat::kXrgb8888);
  EXPECT_EQ(sink.back_buffer().format, raster::PixelFormat::kXrgb8888);
  for (int frame = 0; frame < 5; ++frame) {
    const raster::ColorView back = sink.back_buffer();
    fill_rect(back, 0, 0, back.width, back.height, {0, 0, 0, 255});
    fill_rect(back, frame * 8, 0, 8, back.height, {static_cast<uint8_t>(50 * frame), 200, 0, 255});
    Result<PresentResult> shown = sink.present();
    ASSERT_TRUE(shown.ok()) << shown.error().message;
    EXPECT_EQ(shown->refresh_index, static_cast<uint64_t>(frame));
  }
  for (int frame = 0; frame < 5; ++frame) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%06d.png", frame);
    const bool written = frame % 2 == 0;
    ASSERT_EQ(std::filesystem::exists(dir + name), written) << name;
    if (!written) continue;
    Result<RgbaImage> image = load_image(dir + name);
    ASSERT_TRUE(image.ok()) << image.error().message;
    ASSERT_EQ(image->width, 48);
    ASSERT_EQ(image->height, 20);
    const auto at = [&](int x, int y) { return image->rgba[static_cast<size_t>(y * 48 + x) * 4]; };
    EXPECT_EQ(at(frame * 8 + 3, 10), 50 * frame) << name;
    EXPECT_EQ(image->rgba[static_cast<size_t>(10 * 48 + frame * 8) * 4 + 1], 200) << name;
    EXPECT_EQ(image->rgba[static_cast<size_t>(10 * 48 + frame * 8) * 4 + 2], 0)
        << name << ": R and B swapped";
    for (size_t alpha = 3; alpha < image->rgba.size(); alpha += 4) {
      ASSERT_EQ(image->rgba[alpha], 255) << name << ": the PNG of an XRGB8888 frame is opaque";
    }
    if (frame > 0) {
      EXPECT_EQ(image->rgba[static_cast<size_t>(10 * 48) * 4 + 1], 0) << name;
    }
  }
}

TEST(PngSink, UnwritableDirectoryIsAnError) {
  Result<std::unique_ptr<DisplayBackend>> display = open_display("png:/proc/gazelight-no", sized(8, 8));
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.error().message.find("/proc/gazelight-no"), std::string::npos) << display.error().message;
}

}  // namespace
}  // namespace gazelight::platform
