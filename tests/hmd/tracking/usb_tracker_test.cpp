// `usb:` source strings, and what the driver and the CLI say when the device is not there (this
// machine has no USB tracker; the driver is exercised against a real gadget in tests/hil).
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "cli_run.hpp"
#include "gazelight/hmd/tracking/usb_tracker.hpp"

namespace {

using gazelight::hmd::tracking::parse_usb_tracker_spec;
using gazelight::hmd::tracking::UsbDecoderKind;

TEST(UsbTrackerSpec, VendorAndProductInHex) {
  auto config = parse_usb_tracker_spec("1209:00Ff");
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_EQ(config->vendor_id, 0x1209);
  EXPECT_EQ(config->product_id, 0x00ff);
  EXPECT_TRUE(config->bus_path.empty());
  EXPECT_EQ(config->decoder, UsbDecoderKind::gazelight);
  EXPECT_EQ(config->source(), "usb:1209:00ff");
}

TEST(UsbTrackerSpec, BusPathAndOptions) {
  auto config = parse_usb_tracker_spec("3-1.4.2,decoder=wrap920,interface=4,stall_ms=500,gyro_dps=500");
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_EQ(config->bus_path, "3-1.4.2");
  EXPECT_FALSE(config->vendor_id.has_value());
  EXPECT_EQ(config->decoder, UsbDecoderKind::wrap920);
  EXPECT_EQ(config->interface_number, 4);
  EXPECT_EQ(config->stall_timeout, std::chrono::milliseconds(500));
  EXPECT_EQ(config->wrap920.gyro_full_scale_dps, 500.0);
  EXPECT_EQ(config->source(), "usb:3-1.4.2");
  auto decoder = gazelight::hmd::tracking::make_usb_report_decoder(*config);
  EXPECT_EQ(decoder->name(), "wrap920");
}

TEST(UsbTrackerSpec, BadSpecsNameTheProblem) {
  const struct {
    const char* spec;
    const char* message_part;
  } cases[] = {
      {"", "expected VID:PID"},
      {"tracker", "expected VID:PID"},
      {"1209:xyz", "not VID:PID in hex"},
      {"12345:0001", "not VID:PID in hex"},
      {"1-", "expected VID:PID"},
      {"1-1..2", "expected VID:PID"},
      {"1209:0001,decoder=vr920", "decoder=vr920 is not valid (gazelight or wrap920)"},
      {"1209:0001,interface=x", "interface=x is not valid"},
      {"1209:0001,stall_ms=1", "stall_ms=1 is not valid"},
      {"1209:0001,speed=2", "unknown option \"speed=2\""},
  };
  for (const auto& c : cases) {
    auto config = parse_usb_tracker_spec(c.spec);
    ASSERT_FALSE(config) << c.spec;
    EXPECT_NE(config.error().message.find(c.message_part), std::string::npos)
        << c.spec << ": " << config.error().message;
    EXPECT_EQ(config.error().message.rfind("usb:", 0), 0U) << config.error().message;
  }
}

TEST(UsbTracker, AbsentDeviceIsAClearErrorNotAHang) {
  auto config = parse_usb_tracker_spec("dead:beef");
  ASSERT_TRUE(config);
  // A hang here would trip the ctest timeout; how long it takes is not asserted.
  auto tracker = gazelight::hmd::tracking::UsbTracker::open(*config);
  ASSERT_FALSE(tracker);
  const std::string& message = tracker.error().message;
  EXPECT_EQ(message.rfind("usb:dead:beef: ", 0), 0U) << message;
  // Either libusb found no such device, or (a container without USB) could not start at all.
  EXPECT_TRUE(message.find("no such USB device") != std::string::npos ||
              message.find("libusb") != std::string::npos)
      << message;
}

// `gazelight track show SOURCE`, killed after 30 s so that a hang fails instead of stalling.
gazelight::test::CliRun run_track_show(const std::string& source) {
  return gazelight::test::run_shell(std::string("timeout 30 ") + GAZELIGHT_CLI + " track show " + source,
                                    gazelight::test::per_test_dir("usb-tracker-cli"));
}

TEST(UsbTracker, TrackShowReportsAMissingDevice) {
  const gazelight::test::CliRun run = run_track_show("usb:dead:beef --count 1");
  EXPECT_EQ(run.exit_code, 1) << run.err;  // kExitFailure: the device, not the command line
  EXPECT_NE(run.err.find("gazelight track show: usb:dead:beef: "), std::string::npos) << run.err;
}

TEST(UsbTracker, TrackShowRejectsABadSpec) {
  const gazelight::test::CliRun run = run_track_show("usb:nonsense");
  EXPECT_EQ(run.exit_code, 2) << run.err;  // kExitBadInput
  EXPECT_NE(run.err.find("expected VID:PID"), std::string::npos) << run.err;
}

}  // namespace
