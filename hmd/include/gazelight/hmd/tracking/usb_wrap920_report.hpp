// A Wrap-920-style IMU report (the Vuzix Wrap 920 tracker's layout as the facts page describes it):
// 2 bytes the decoder skips, then twelve int16 LE values. The facts page gives the gyro offsets
// (12–17 high bandwidth, 18–23 low bandwidth) counted after the two skipped bytes, so in the
// report:
//
//   offset size  field
//   0      2     skipped (header)
//   2      6     magnetometer x, y, z  (int16 LE; units do not matter, only the direction)
//   8      6     accelerometer x, y, z (int16 LE; idem)
//   14     6     gyro x, y, z, high bandwidth (int16 LE; scale: gyro_full_scale_dps / 32768 °/s)
//   20     6     gyro x, y, z, low bandwidth (ignored)
//
// The sensor axes are taken to be gazelight's body axes (x right, y up, z backwards); a device
// mounted otherwise needs its axes mapped before this decoder. Orientation comes from
// ImuComplementaryFilter; the position is always the origin (3-DOF).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "gazelight/hmd/tracking/imu_complementary_filter.hpp"
#include "gazelight/hmd/tracking/usb_report_decoder.hpp"

namespace gazelight::hmd::tracking {

inline constexpr std::size_t kWrap920ReportSize = 26;

/// Raw sensor counts of one report.
struct Wrap920Counts {
  std::array<std::int16_t, 3> mag{};
  std::array<std::int16_t, 3> accel{};
  std::array<std::int16_t, 3> gyro{};      ///< high bandwidth
  std::array<std::int16_t, 3> gyro_low{};  ///< low bandwidth
};

/// Encodes counts into a report (test devices); the two header bytes are zero.
std::array<std::uint8_t, kWrap920ReportSize> encode_wrap920_report(const Wrap920Counts& counts);

struct Wrap920Options {
  /// Gyro full scale: ±this many degrees per second at ±32768 counts.
  double gyro_full_scale_dps = 2000.0;
  ImuFilterGains gains;
};

class Wrap920ReportDecoder final : public UsbReportDecoder {
 public:
  explicit Wrap920ReportDecoder(Wrap920Options options = {}) : options_(options), filter_(options.gains) {}

  std::string_view name() const override { return "wrap920"; }
  /// Rejects reports shorter than 26 bytes and reports whose accelerometer and magnetometer are both
  /// all zero (a device that is not measuring).
  Result<DecodedReport> decode(std::span<const std::uint8_t> report, double arrival_s) override;
  void reset() override { filter_.reset(); }

  /// The counts of the last accepted report.
  const Wrap920Counts& last_counts() const { return last_counts_; }

 private:
  Wrap920Options options_;
  ImuComplementaryFilter filter_;
  Wrap920Counts last_counts_;
};

}  // namespace gazelight::hmd::tracking
