// The gazelight USB tracker report: a 24-byte HID input report that any microcontroller with an
// IMU (or an optical tracker) can send so gazelight reads it without a device-specific driver.
// docs/tracking.md ("The gazelight USB report") is the normative byte table; this header mirrors it.
//
//   offset size  field
//   0      1     report id, 0x47 ('G')
//   1      1     flags: bit 0 position valid (6-DOF; clear: 3-DOF, position ignored),
//                       bit 1 device fault (the device doubts this sample); bits 2-7 zero
//   2      2     sequence counter, uint16 LE, +1 per report, wraps
//   4      4     device timestamp, microseconds, uint32 LE, wraps (informational)
//   8      8     orientation quaternion w, x, y, z: int16 LE each, Q14 (16384 = 1.0), body → tracker
//   16     6     position x, y, z: int16 LE each, millimetres in the tracker frame
//   22     1     sensor index (0 … 15)
//   23     1     reserved, zero
// Longer reports (padding to the endpoint's packet size) are accepted; the extra bytes are ignored.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "gazelight/hmd/tracking/usb_report_decoder.hpp"

namespace gazelight::hmd::tracking {

inline constexpr std::uint8_t kGazelightReportId = 0x47;
inline constexpr std::size_t kGazelightReportSize = 24;
inline constexpr std::uint8_t kGazelightFlagPosition = 0x01;
inline constexpr std::uint8_t kGazelightFlagDeviceFault = 0x02;
/// Quaternion components are fixed point with this many fraction bits.
inline constexpr int kGazelightQuaternionFractionBits = 14;

/// The report's fields in engineering units (what a device encodes).
struct GazelightReportFields {
  std::uint8_t flags = kGazelightFlagPosition;
  std::uint16_t sequence = 0;
  std::uint32_t device_time_us = 0;
  /// w, x, y, z; need not be exactly unit length (quantisation).
  std::array<double, 4> quaternion_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> position_mm{0.0, 0.0, 0.0};
  std::uint8_t sensor = 0;
};

/// Encodes a report (for test devices and for anyone building a tracker); values are rounded and
/// saturated to int16.
std::array<std::uint8_t, kGazelightReportSize> encode_gazelight_report(const GazelightReportFields& fields);

/// Decoder for the layout above. Rejects: reports shorter than 24 bytes, another report id,
/// reserved flag bits set, a sensor index ≥ 16, a quaternion whose length is not within 10 % of 1
/// (it is normalised otherwise).
class GazelightReportDecoder final : public UsbReportDecoder {
 public:
  std::string_view name() const override { return "gazelight"; }
  Result<DecodedReport> decode(std::span<const std::uint8_t> report, double arrival_s) override;
  void reset() override {}
};

}  // namespace gazelight::hmd::tracking
