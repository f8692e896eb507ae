#include "gazelight/hmd/tracking/usb_gazelight_report.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "usb_report_bytes.hpp"

namespace gazelight::hmd::tracking {
namespace {

constexpr double kQuaternionScale = 1 << kGazelightQuaternionFractionBits;
constexpr double kMillimetre = 0.001;
constexpr std::uint8_t kKnownFlags = kGazelightFlagPosition | kGazelightFlagDeviceFault;
// Quantisation to Q14 moves the length by < 1e-3; anything beyond 10 % is not a rotation.
constexpr double kQuaternionLengthTolerance = 0.1;

std::int16_t saturate_int16(double value) {
  const double rounded = std::nearbyint(value);
  return static_cast<std::int16_t>(std::clamp(rounded, -32768.0, 32767.0));
}

}  // namespace

std::array<std::uint8_t, kGazelightReportSize> encode_gazelight_report(const GazelightReportFields& fields) {
  std::array<std::uint8_t, kGazelightReportSize> report{};
  report[0] = kGazelightReportId;
  report[1] = fields.flags;
  put_u16_le(report, 2, fields.sequence);
  put_u32_le(report, 4, fields.device_time_us);
  for (std::size_t i = 0; i < 4; ++i) {
    put_i16_le(report, 8 + 2 * i, saturate_int16(fields.quaternion_wxyz[i] * kQuaternionScale));
  }
  for (std::size_t i = 0; i < 3; ++i) put_i16_le(report, 16 + 2 * i, saturate_int16(fields.position_mm[i]));
  report[22] = fields.sensor;
  report[23] = 0;
  return report;
}

Result<DecodedReport> GazelightReportDecoder::decode(std::span<const std::uint8_t> report, double arrival_s) {
  if (report.size() < kGazelightReportSize) {
    return Error{"short gazelight report: " + std::to_string(report.size()) + " bytes, expected " +
                 std::to_string(kGazelightReportSize)};
  }
  if (report[0] != kGazelightReportId) {
    return Error{"report id " + std::to_string(report[0]) + " is not the gazelight report id " +
                 std::to_string(kGazelightReportId)};
  }
  const std::uint8_t flags = report[1];
  if ((flags & ~kKnownFlags) != 0) {
    return Error{"gazelight report has reserved flag bits set (flags " + std::to_string(flags) + ")"};
  }
  const std::uint8_t sensor = report[22];
  if (sensor >= 16)
    return Error{"gazelight report names sensor " + std::to_string(sensor) + " (0 to 15 allowed)"};

  glm::dquat q(get_i16_le(report, 8) / kQuaternionScale, get_i16_le(report, 10) / kQuaternionScale,
               get_i16_le(report, 12) / kQuaternionScale, get_i16_le(report, 14) / kQuaternionScale);
  const double length = glm::length(q);
  if (!(std::abs(length - 1.0) <= kQuaternionLengthTolerance)) {
    return Error{"gazelight report quaternion has length " + std::to_string(length) + ", not 1"};
  }
  DecodedReport decoded;
  decoded.pose.time_s = arrival_s;
  decoded.pose.orientation = q / length;
  if ((flags & kGazelightFlagPosition) != 0) {
    decoded.pose.position_m =
        glm::dvec3(get_i16_le(report, 16), get_i16_le(report, 18), get_i16_le(report, 20)) * kMillimetre;
  }
  decoded.pose.sensor = sensor;
  decoded.sequence = get_u16_le(report, 2);
  decoded.sequence_modulus = 1U << 16U;
  decoded.device_time_us = get_u32_le(report, 4);
  decoded.device_fault = (flags & kGazelightFlagDeviceFault) != 0;
  return decoded;
}

}  // namespace gazelight::hmd::tracking
