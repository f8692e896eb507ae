// The two USB report decoders, byte for byte: the gazelight report (docs/tracking.md) and the
// Wrap-920-style IMU report; malformed reports are rejected with a reason.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "gazelight/hmd/tracking/usb_gazelight_report.hpp"
#include "gazelight/hmd/tracking/usb_wrap920_report.hpp"

namespace {

using gazelight::hmd::tracking::GazelightReportDecoder;
using gazelight::hmd::tracking::GazelightReportFields;
using gazelight::hmd::tracking::Wrap920Counts;
using gazelight::hmd::tracking::Wrap920Options;
using gazelight::hmd::tracking::Wrap920ReportDecoder;

// A 6-DOF report written out by hand from the table in docs/tracking.md: sequence 0x1234, device
// time 0x89abcdef µs, a 90° turn about +y (w = y = 11585/16384), position (1000, −2, 32767) mm,
// sensor 3.
constexpr std::array<std::uint8_t, 24> kHandWritten{
    0x47, 0x01, 0x34, 0x12, 0xef, 0xcd, 0xab, 0x89,  // id, flags, sequence, time
    0x41, 0x2d, 0x00, 0x00, 0x41, 0x2d, 0x00, 0x00,  // w, x, y, z
    0xe8, 0x03, 0xfe, 0xff, 0xff, 0x7f, 0x03, 0x00,  // position mm, sensor, reserved
};

TEST(GazelightReport, EncodesTheDocumentedBytes) {
  GazelightReportFields fields;
  fields.sequence = 0x1234;
  fields.device_time_us = 0x89abcdefU;
  fields.quaternion_wxyz = {std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0};
  fields.position_mm = {1000.0, -2.0, 40000.0};  // saturates to 32767
  fields.sensor = 3;
  EXPECT_EQ(gazelight::hmd::tracking::encode_gazelight_report(fields), kHandWritten);
}

TEST(GazelightReport, DecodesTheDocumentedBytes) {
  GazelightReportDecoder decoder;
  auto decoded = decoder.decode(kHandWritten, 12.5);
  ASSERT_TRUE(decoded) << decoded.error().message;
  EXPECT_EQ(decoded->pose.time_s, 12.5);
  EXPECT_EQ(decoded->sequence, 0x1234U);
  EXPECT_EQ(decoded->sequence_modulus, 65536U);
  EXPECT_EQ(decoded->device_time_us, 0x89abcdefU);
  EXPECT_FALSE(decoded->device_fault);
  EXPECT_EQ(decoded->pose.sensor, 3);
  EXPECT_DOUBLE_EQ(decoded->pose.position_m.x, 1.0);
  EXPECT_DOUBLE_EQ(decoded->pose.position_m.y, -0.002);
  EXPECT_DOUBLE_EQ(decoded->pose.position_m.z, 32.767);
  // Normalised: exactly w = y after quantisation, unit length.
  EXPECT_DOUBLE_EQ(decoded->pose.orientation.w, decoded->pose.orientation.y);
  EXPECT_NEAR(glm::length(decoded->pose.orientation), 1.0, 1e-12);
  const glm::dvec3 forward = decoded->pose.orientation * glm::dvec3(0.0, 0.0, -1.0);
  EXPECT_NEAR(forward.x, -1.0, 1e-9);  // a left turn by 90° about +y looks along −x
}

TEST(GazelightReport, ThreeDofIgnoresThePositionBytes) {
  auto report = kHandWritten;
  report[1] = 0x00;
  GazelightReportDecoder decoder;
  auto decoded = decoder.decode(report, 0.0);
  ASSERT_TRUE(decoded) << decoded.error().message;
  EXPECT_EQ(decoded->pose.position_m, glm::dvec3(0.0));
}

TEST(GazelightReport, DeviceFaultFlagIsPassedOn) {
  auto report = kHandWritten;
  report[1] = 0x03;
  GazelightReportDecoder decoder;
  auto decoded = decoder.decode(report, 0.0);
  ASSERT_TRUE(decoded);
  EXPECT_TRUE(decoded->device_fault);
}

TEST(GazelightReport, PaddingBeyondTwentyFourBytesIsIgnored) {
  std::vector<std::uint8_t> padded(kHandWritten.begin(), kHandWritten.end());
  padded.resize(64, 0xAA);
  GazelightReportDecoder decoder;
  auto decoded = decoder.decode(padded, 0.0);
  ASSERT_TRUE(decoded) << decoded.error().message;
  EXPECT_EQ(decoded->sequence, 0x1234U);
}

struct Malformed {
  const char* what;
  std::vector<std::uint8_t> report;
  const char* message_part;
};

TEST(GazelightReport, MalformedReportsAreRejectedWithAReason) {
  const std::vector<std::uint8_t> good(kHandWritten.begin(), kHandWritten.end());
  auto with = [&](std::size_t at, std::uint8_t value) {
    auto copy = good;
    copy[at] = value;
    return copy;
  };
  auto zero_quaternion = good;
  std::fill(zero_quaternion.begin() + 8, zero_quaternion.begin() + 16, 0);
  const std::vector<Malformed> cases{
      {"empty", {}, "short"},
      {"23 bytes", std::vector<std::uint8_t>(good.begin(), good.end() - 1), "short"},
      {"wrong id", with(0, 0x01), "report id"},
      {"reserved flags", with(1, 0x81), "reserved"},
      {"sensor 16", with(22, 16), "sensor 16"},
      {"zero quaternion", zero_quaternion, "quaternion"},
  };
  GazelightReportDecoder decoder;
  for (const auto& c : cases) {
    auto decoded = decoder.decode(c.report, 0.0);
    ASSERT_FALSE(decoded) << c.what;
    EXPECT_NE(decoded.error().message.find(c.message_part), std::string::npos)
        << c.what << ": " << decoded.error().message;
  }
}

TEST(Wrap920Report, FieldsSitAtTheDocumentedOffsets) {
  Wrap920Counts counts;
  counts.mag = {0x0102, -2, 3};
  counts.accel = {4, 0x7fff, -32768};
  counts.gyro = {7, 8, 9};
  counts.gyro_low = {10, 11, 12};
  const auto report = gazelight::hmd::tracking::encode_wrap920_report(counts);
  const std::array<std::uint8_t, 26> expected{
      0x00, 0x00,                          // skipped header
      0x02, 0x01, 0xfe, 0xff, 0x03, 0x00,  // magnetometer
      0x04, 0x00, 0xff, 0x7f, 0x00, 0x80,  // accelerometer
      0x07, 0x00, 0x08, 0x00, 0x09, 0x00,  // gyro, high bandwidth
      0x0a, 0x00, 0x0b, 0x00, 0x0c, 0x00,  // gyro, low bandwidth
  };
  EXPECT_EQ(report, expected);
  Wrap920ReportDecoder decoder;
  auto decoded = decoder.decode(report, 1.0);
  ASSERT_TRUE(decoded) << decoded.error().message;
  EXPECT_EQ(decoder.last_counts().mag, counts.mag);
  EXPECT_EQ(decoder.last_counts().accel, counts.accel);
  EXPECT_EQ(decoder.last_counts().gyro, counts.gyro);
  EXPECT_EQ(decoder.last_counts().gyro_low, counts.gyro_low);
  EXPECT_FALSE(decoded->sequence.has_value());
  EXPECT_EQ(decoded->pose.position_m, glm::dvec3(0.0));
}

TEST(Wrap920Report, ShortAndEmptyReportsAreRejected) {
  Wrap920ReportDecoder decoder;
  const std::vector<std::uint8_t> short_report(25, 1);
  auto decoded = decoder.decode(short_report, 0.0);
  ASSERT_FALSE(decoded);
  EXPECT_NE(decoded.error().message.find("short Wrap 920 report: 25 bytes"), std::string::npos);
  const std::vector<std::uint8_t> zeros(26, 0);
  decoded = decoder.decode(zeros, 0.0);
  ASSERT_FALSE(decoded);
  EXPECT_NE(decoded.error().message.find("not measuring"), std::string::npos);
}

// Sensor counts a motionless device at `orientation` would report (field dipping 60° downwards
// towards magnetic north, −z).
Wrap920Counts static_counts(const glm::dquat& orientation) {
  const glm::dquat body_from_world = glm::conjugate(orientation);
  const glm::dvec3 up = body_from_world * glm::dvec3(0.0, 1.0, 0.0) * 4000.0;
  const glm::dvec3 field = body_from_world *
                           glm::dvec3(0.0, -std::sin(glm::radians(60.0)), -std::cos(glm::radians(60.0))) *
                           3000.0;
  const auto count = [](double v) { return static_cast<std::int16_t>(std::lround(v)); };
  Wrap920Counts counts;
  counts.accel = {count(up.x), count(up.y), count(up.z)};
  counts.mag = {count(field.x), count(field.y), count(field.z)};
  return counts;
}

TEST(Wrap920Report, StaticDeviceGivesItsOrientation) {
  const glm::dquat truth = gazelight::hmd::tracking::orientation_from_euler({35.0, -20.0, 10.0});
  const auto report = gazelight::hmd::tracking::encode_wrap920_report(static_counts(truth));
  Wrap920ReportDecoder decoder;
  glm::dquat last{1.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 100; ++i) {
    auto decoded = decoder.decode(report, i * 0.01);
    ASSERT_TRUE(decoded);
    last = decoded->pose.orientation;
  }
  // Count quantisation (1 in 3000–4000) bounds the error to a few hundredths of a degree.
  EXPECT_LT(gazelight::hmd::tracking::angle_between_deg(last, truth), 0.1);
}

TEST(Wrap920Report, GyroCountsAreIntegratedAtTheConfiguredScale) {
  Wrap920Options options;
  options.gyro_full_scale_dps = 2000.0;
  options.gains.gravity_per_s = 0.0;
  options.gains.heading_per_s = 0.0;
  Wrap920ReportDecoder decoder(options);
  Wrap920Counts counts = static_counts(glm::dquat(1.0, 0.0, 0.0, 0.0));
  counts.gyro = {0, 819, 0};  // 819 × 2000/32768 = 49.99 °/s about +y (a left turn)
  const double rate_dps = 819.0 * 2000.0 / 32768.0;
  const auto report = gazelight::hmd::tracking::encode_wrap920_report(counts);
  glm::dquat last{1.0, 0.0, 0.0, 0.0};
  for (int i = 0; i <= 100; ++i) {
    auto decoded = decoder.decode(report, i * 0.01);
    ASSERT_TRUE(decoded);
    last = decoded->pose.orientation;
  }
  const auto euler = gazelight::hmd::tracking::euler_from_orientation(last);
  EXPECT_NEAR(euler.azimuth, -rate_dps, 1e-6);  // azimuth > 0 is a right turn
  EXPECT_NEAR(euler.elevation, 0.0, 1e-6);
}

}  // namespace
