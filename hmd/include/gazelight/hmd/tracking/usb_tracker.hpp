// USB head trackers through libusb-1.0 as a hmd::tracking::Tracker (`usb:` sources).
//
// Opening finds the device by VID:PID or by bus path (bus-port.port…, as in sysfs), picks the
// first interface with an interrupt-IN endpoint (or the one named), claims it — detaching a bound
// kernel driver such as usbhid, which libusb re-attaches when the interface is released — and
// queues several asynchronous interrupt transfers of one packet each. A dedicated reader thread
// runs libusb's event loop: every non-empty report goes through the decoder (usb_report_decoder.hpp)
// and is published through a SampleChannel; zero-length transfers (f_hid sends one after each
// report) are skipped and counted.
//
// Unplug (transfers end with "no device", nine fail in a row, or libusb's hotplug callback reports
// the device left):
// health `reconnecting` with last_problem() saying so; the thread then looks for the device again every
// `reconnect_interval` with a fresh libusb context — polling, because libusb's udev backend only
// learns of arrivals through udevd, which boards running busybox/mdev (and the HIL guest) lack.
// When it is back the driver claims it again and health returns to `ok`.
// No sample for `stall_timeout` while connected → `stalled` (counted; recovers by itself).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/sample_channel.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"
#include "gazelight/hmd/tracking/usb_report_decoder.hpp"
#include "gazelight/hmd/tracking/usb_wrap920_report.hpp"

namespace gazelight::hmd::tracking {

enum class UsbDecoderKind : std::uint8_t { gazelight, wrap920 };

struct UsbTrackerConfig {
  /// VID:PID match (both set), or …
  std::optional<std::uint16_t> vendor_id;
  std::optional<std::uint16_t> product_id;
  /// … the bus path "BUS-PORT[.PORT…]" (sysfs naming, e.g. "1-1.2").
  std::string bus_path;
  UsbDecoderKind decoder = UsbDecoderKind::gazelight;
  /// Interface number to claim; −1: the first with an interrupt-IN endpoint.
  int interface_number = -1;
  Wrap920Options wrap920;

  std::chrono::milliseconds stall_timeout{250};       ///< no sample for this long → stalled
  std::chrono::milliseconds reconnect_interval{100};  ///< how often an unplugged device is looked for
  std::chrono::milliseconds poll_slice{20};           ///< longest wait in the event loop
  int transfers_in_flight = 4;                        ///< queued interrupt transfers

  /// The source as written, e.g. "usb:1209:0001" (for messages).
  std::string source() const;
};

/// Parses the part of a source after "usb:": VID:PID (hex) or BUS-PORT[.PORT…], then options
/// [,decoder=gazelight|wrap920][,interface=N][,stall_ms=N][,gyro_dps=N]. Errors name the option and
/// the allowed values.
Result<UsbTrackerConfig> parse_usb_tracker_spec(std::string_view spec);

/// The decoder a configuration asks for.
std::unique_ptr<UsbReportDecoder> make_usb_report_decoder(const UsbTrackerConfig& config);

/// USB-specific counts, beside the common TrackerCounters (where malformed reports are
/// rejected_records, failed transfers io_errors, sequence gaps framing_faults, unplugs disconnects
/// and claims after a re-plug reconnects).
struct UsbTrackerCounters {
  std::uint64_t zero_length_transfers = 0;  ///< empty transfers skipped
  std::uint64_t lost_reports = 0;           ///< reports missing according to the sequence counter
  std::uint64_t device_faults = 0;          ///< reports the device itself flagged as faulty
};

class UsbConnection;

class UsbTracker final : public Tracker {
 public:
  /// Finds, opens and claims the device and starts the reader thread. Fails with a message naming
  /// the source when there is no such device, it has no interrupt-IN endpoint, or it cannot be
  /// opened or claimed (permissions, another program holds it).
  static Result<std::unique_ptr<UsbTracker>> open(const UsbTrackerConfig& config);
  ~UsbTracker() override;

  const std::string& source() const override { return source_; }
  /// 1, or more once reports have named higher sensor indices (the gazelight report has 0 … 15).
  int sensor_count() const override { return sensor_count_.load(); }
  std::optional<PoseSample> latest(int sensor) const override;
  NextResult next(PoseSample& out, std::chrono::milliseconds timeout) override;
  TrackerHealth health() const override;
  TrackerCounters counters() const override;
  std::string last_problem() const override;

  UsbTrackerCounters usb_counters() const;
  /// Which device, interface and endpoint are in use (or were last), e.g. "bus 1 port 1 (1209:0001),
  /// interface 0, endpoint 0x81, 24-byte packets, usbhid detached".
  std::string device_description() const;

  UsbTracker(const UsbTrackerConfig& config, std::unique_ptr<UsbReportDecoder> decoder);

  // Called by the connection from the reader thread (libusb's event loop).
  void on_report(std::span<const std::uint8_t> report, double arrival_s);
  void on_zero_length_transfer();
  void on_transfer_error(const char* what);

 private:
  Status connect();
  void reader_loop();

  UsbTrackerConfig config_;
  std::string source_;
  std::unique_ptr<UsbReportDecoder> decoder_;
  std::unique_ptr<UsbConnection> connection_;  // reader thread only, after open()
  SampleChannel channel_;
  std::optional<std::uint32_t> last_sequence_;  // reader thread only

  mutable std::mutex state_mutex_;  // guards the members below
  TrackerCounters counters_;
  UsbTrackerCounters usb_counters_;
  TrackerHealth health_ = TrackerHealth::starting;
  std::string last_problem_;
  std::string description_;

  std::atomic<int> sensor_count_{1};
  std::atomic<bool> stop_{false};
  std::thread reader_;
};

}  // namespace gazelight::hmd::tracking
