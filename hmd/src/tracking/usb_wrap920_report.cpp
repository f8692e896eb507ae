#include "gazelight/hmd/tracking/usb_wrap920_report.hpp"

#include <numbers>
#include <string>

#include "usb_report_bytes.hpp"

namespace gazelight::hmd::tracking {
namespace {

constexpr std::size_t kMagOffset = 2;
constexpr std::size_t kAccelOffset = 8;
constexpr std::size_t kGyroOffset = 14;
constexpr std::size_t kGyroLowOffset = 20;

std::array<std::int16_t, 3> get_vector(std::span<const std::uint8_t> report, std::size_t at) {
  return {get_i16_le(report, at), get_i16_le(report, at + 2), get_i16_le(report, at + 4)};
}

void put_vector(std::span<std::uint8_t> report, std::size_t at, const std::array<std::int16_t, 3>& v) {
  for (std::size_t i = 0; i < 3; ++i) put_i16_le(report, at + 2 * i, v[i]);
}

glm::dvec3 to_dvec3(const std::array<std::int16_t, 3>& v) {
  return {v[0], v[1], v[2]};
}

bool all_zero(const std::array<std::int16_t, 3>& v) {
  return v[0] == 0 && v[1] == 0 && v[2] == 0;
}

}  // namespace

std::array<std::uint8_t, kWrap920ReportSize> encode_wrap920_report(const Wrap920Counts& counts) {
  std::array<std::uint8_t, kWrap920ReportSize> report{};
  put_vector(report, kMagOffset, counts.mag);
  put_vector(report, kAccelOffset, counts.accel);
  put_vector(report, kGyroOffset, counts.gyro);
  put_vector(report, kGyroLowOffset, counts.gyro_low);
  return report;
}

Result<DecodedReport> Wrap920ReportDecoder::decode(std::span<const std::uint8_t> report, double arrival_s) {
  if (report.size() < kWrap920ReportSize) {
    return Error{"short Wrap 920 report: " + std::to_string(report.size()) + " bytes, expected " +
                 std::to_string(kWrap920ReportSize)};
  }
  Wrap920Counts counts;
  counts.mag = get_vector(report, kMagOffset);
  counts.accel = get_vector(report, kAccelOffset);
  counts.gyro = get_vector(report, kGyroOffset);
  counts.gyro_low = get_vector(report, kGyroLowOffset);
  if (all_zero(counts.mag) && all_zero(counts.accel)) {
    return Error{"Wrap 920 report with zero accelerometer and magnetometer (the device is not measuring)"};
  }
  last_counts_ = counts;
  const double rad_per_count = options_.gyro_full_scale_dps / 32768.0 * std::numbers::pi / 180.0;
  ImuReading reading;
  reading.gyro_rad_s = to_dvec3(counts.gyro) * rad_per_count;
  reading.accel = to_dvec3(counts.accel);
  reading.mag = to_dvec3(counts.mag);
  DecodedReport decoded;
  decoded.pose.time_s = arrival_s;
  decoded.pose.orientation = filter_.update(reading, arrival_s);
  return decoded;
}

}  // namespace gazelight::hmd::tracking
