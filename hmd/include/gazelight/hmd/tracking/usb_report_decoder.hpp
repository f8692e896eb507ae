// Turning a USB tracker's interrupt-IN reports into poses: one small interface, one implementation
// per report layout (usb_gazelight_report.hpp, usb_wrap920_report.hpp). The USB driver
// (usb_tracker.hpp) owns a decoder and calls it from its reader thread for every non-empty report.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/pose.hpp"

namespace gazelight::hmd::tracking {

/// One decoded report.
struct DecodedReport {
  /// The pose; time_s is the host arrival time given to decode().
  PoseSample pose;
  /// The device's report counter when the layout has one (gaps mean lost reports).
  std::optional<std::uint32_t> sequence;
  /// How many distinct values `sequence` takes before it wraps (e.g. 65536 for 16 bits).
  std::uint32_t sequence_modulus = 0;
  /// The device's own timestamp in microseconds, when the layout has one (informational).
  std::optional<std::uint32_t> device_time_us;
  /// The device flagged its own measurement as faulty (the pose is still the device's best guess).
  bool device_fault = false;
};

class UsbReportDecoder {
 public:
  virtual ~UsbReportDecoder() = default;
  UsbReportDecoder() = default;
  UsbReportDecoder(const UsbReportDecoder&) = delete;
  UsbReportDecoder& operator=(const UsbReportDecoder&) = delete;

  /// Short name as used in `usb:...,decoder=NAME`.
  virtual std::string_view name() const = 0;
  /// Decodes one report that arrived at `arrival_s` (monotonic seconds). A malformed report
  /// (wrong length, wrong report id, impossible values) is an Error saying what was wrong; it
  /// changes no decoder state. Never allocates on success.
  virtual Result<DecodedReport> decode(std::span<const std::uint8_t> report, double arrival_s) = 0;
  /// Forgets state carried between reports (filters, last time): called after a re-plug.
  virtual void reset() = 0;
};

}  // namespace gazelight::hmd::tracking
