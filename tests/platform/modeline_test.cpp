#include <gtest/gtest.h>

#include "display_test_support.hpp"
#include "gazelight/platform/display.hpp"

namespace gazelight::platform {
namespace {

using display_test::sized;

TEST(Modeline, ParsesDmtAndPrintsItBack) {
  Result<DisplayTiming> t = parse_modeline("108.000 1280 1328 1440 1688 1024 1025 1028 1066 +hsync +vsync");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->pixel_clock_khz, 108000);
  EXPECT_EQ(t->htotal, 1688);
  EXPECT_EQ(t->vsync_end, 1028);
  EXPECT_TRUE(t->hsync_positive);
  EXPECT_NEAR(t->refresh_hz(), 60.02, 0.01);
  Result<DisplayTiming> again = parse_modeline(t->modeline());
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, *t);
}

TEST(Modeline, SyncFlagsDefaultToNegative) {
  Result<DisplayTiming> t = parse_modeline("40 800 840 968 1056 600 601 605 628");
  ASSERT_TRUE(t.ok());
  EXPECT_FALSE(t->hsync_positive);
  EXPECT_FALSE(t->vsync_positive);
}

TEST(Modeline, RejectsBadInputWithReason) {
  for (const char* text :
       {"", "25.175 640 656 752", "x 640 656 752 800 480 490 492 525",
        "25.175 640 600 752 800 480 490 492 525", "25.175 640 656 752 800 480 490 492 525 +h -v"}) {
    Result<DisplayTiming> t = parse_modeline(text);
    ASSERT_FALSE(t.ok()) << text;
    EXPECT_NE(t.error().message.find("modeline"), std::string::npos);
  }
}

TEST(DisplaySpec, UnknownKindAndOptionsAreRejected) {
  const DisplayRequest request = sized(64, 32);
  for (const char* spec : {"vga", "png:", "png:/tmp/x,every=0", "fbdev:/dev/fb0,fast", "kms,connector="}) {
    Result<std::unique_ptr<DisplayBackend>> display = open_display(spec, request);
    ASSERT_FALSE(display.ok()) << spec;
    EXPECT_NE(display.error().message.find(spec), std::string::npos) << display.error().message;
  }
}

TEST(DisplaySpec, MissingDevicesSayWhatExists) {
  const DisplayRequest request = sized(64, 32);
  Result<std::unique_ptr<DisplayBackend>> fb = open_display("fbdev:/dev/gazelight-no-fb", request);
  ASSERT_FALSE(fb.ok());
  EXPECT_NE(fb.error().message.find("framebuffers present:"), std::string::npos) << fb.error().message;
  Result<std::unique_ptr<DisplayBackend>> kms = open_display("kms:/dev/dri/gazelight-no-card", request);
  ASSERT_FALSE(kms.ok());
  EXPECT_NE(kms.error().message.find("DRM devices present:"), std::string::npos) << kms.error().message;
}

TEST(DisplaySpec, TwoKmsHeadsNameTheEyeThatFailed) {
  const DisplayRequest request = sized(128, 32);
  Result<std::unique_ptr<DisplayBackend>> left =
      open_display("kms:/dev/dri/gazelight-no-left+/dev/dri/gazelight-no-right", request);
  ASSERT_FALSE(left.ok());
  EXPECT_EQ(left.error().message.rfind("left eye: cannot open /dev/dri/gazelight-no-left", 0), 0u)
      << left.error().message;
  for (const char* spec : {"kms:/dev/dri/card0+", "kms:+/dev/dri/card1", "kms:/dev/dri/card0+a+b",
                           "kms,connector=HDMI-A-1+HDMI-A-2+DP-1"}) {
    Result<std::unique_ptr<DisplayBackend>> display = open_display(spec, request);
    ASSERT_FALSE(display.ok()) << spec;
    EXPECT_NE(display.error().message.find("two heads are LEFT+RIGHT"), std::string::npos)
        << display.error().message;
  }
  Result<std::unique_ptr<DisplayBackend>> fbdev = open_display("fbdev:/dev/fb0+/dev/fb1", request);
  ASSERT_FALSE(fbdev.ok());
  EXPECT_NE(fbdev.error().message.find("use kms:CARD+CARD"), std::string::npos) << fbdev.error().message;
  Result<std::unique_ptr<DisplayBackend>> odd = open_display("kms:/dev/dri/a+/dev/dri/b", sized(127, 32));
  ASSERT_FALSE(odd.ok());
  EXPECT_NE(odd.error().message.find("even width"), std::string::npos) << odd.error().message;
}

}  // namespace
}  // namespace gazelight::platform
