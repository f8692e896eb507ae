// V4L2 entry points given things that are not capture/output devices: clear errors that name the
// path, never a crash or a hang. (The real devices are tested in the HIL guest, tests/hil.)
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include "gazelight/platform/display.hpp"
#include "gazelight/platform/v4l2_capture.hpp"
#include "gazelight/platform/v4l2_device.hpp"

namespace gazelight::platform {
namespace {

void expect_error_mentions(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(V4l2Errors, MissingNodeAndNonV4l2NodeAreNamed) {
  Result<V4l2DeviceInfo> missing = probe_v4l2("/dev/no-such-video9");
  ASSERT_FALSE(missing.ok());
  expect_error_mentions(missing.error().message, "/dev/no-such-video9: cannot open");
  Result<V4l2DeviceInfo> not_v4l2 = probe_v4l2("/dev/null");
  ASSERT_FALSE(not_v4l2.ok());
  expect_error_mentions(not_v4l2.error().message, "/dev/null: not a V4L2 device");
}

TEST(V4l2Errors, CaptureOpenFailsCleanly) {
  CaptureRequest request;
  request.device = "/dev/null";
  Result<std::unique_ptr<V4l2Capture>> capture = V4l2Capture::open(request);
  ASSERT_FALSE(capture.ok());
  expect_error_mentions(capture.error().message, "/dev/null: not a V4L2 device");
  request.width = 0;
  capture = V4l2Capture::open(request);
  ASSERT_FALSE(capture.ok());
  expect_error_mentions(capture.error().message, "outside");
  request.width = 640;
  request.formats = {V4L2_PIX_FMT_NV12};
  capture = V4l2Capture::open(request);
  ASSERT_FALSE(capture.ok());
  expect_error_mentions(capture.error().message, "cannot convert capture format NV12");
}

TEST(V4l2Errors, OutputDisplaySpecErrors) {
  DisplayRequest request;
  request.width = 64;
  request.height = 48;
  Result<std::unique_ptr<DisplayBackend>> display = open_display("v4l2out:/dev/null", request);
  ASSERT_FALSE(display.ok());
  expect_error_mentions(display.error().message, "/dev/null: not a V4L2 device");
  display = open_display("v4l2out:/dev/video1,speed=3", request);
  ASSERT_FALSE(display.ok());
  expect_error_mentions(display.error().message, "unknown or bad option 'speed=3'");
  display = open_display("v4l2out:/dev/video1,format=TOOLONG", request);
  ASSERT_FALSE(display.ok());
  expect_error_mentions(display.error().message, "format=TOOLONG");
}

TEST(V4l2Errors, FourccNames) {
  EXPECT_EQ(fourcc_name(V4L2_PIX_FMT_YUYV), "YUYV");
  EXPECT_EQ(fourcc_name(V4L2_PIX_FMT_MJPEG), "MJPG");
  EXPECT_EQ(parse_fourcc("RGB3"), V4L2_PIX_FMT_RGB24);
  EXPECT_FALSE(parse_fourcc("RGB").has_value());
  const std::vector<std::string> names = capability_names(V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING);
  EXPECT_EQ(names, (std::vector<std::string>{"video-capture", "streaming"}));
}

}  // namespace
}  // namespace gazelight::platform
