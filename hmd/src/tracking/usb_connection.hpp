// One claimed USB tracker device (private to usb_tracker.cpp): the libusb context, the open handle,
// the claimed interface and the queued interrupt-IN transfers. Created and used only by the
// tracker's reader thread; destroying it cancels the transfers, releases the interface (libusb
// re-attaches the kernel driver it detached) and closes everything.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/usb_tracker.hpp"

struct libusb_context;
struct libusb_device;
struct libusb_device_handle;
struct libusb_transfer;

namespace gazelight::hmd::tracking {

class UsbConnection {
 public:
  /// Finds the device `config` names, claims its interface and submits the transfers; reports
  /// go to `tracker`. Errors start with the source.
  static Result<std::unique_ptr<UsbConnection>> open(const UsbTrackerConfig& config, UsbTracker& tracker);
  ~UsbConnection();
  UsbConnection(const UsbConnection&) = delete;
  UsbConnection& operator=(const UsbConnection&) = delete;

  /// Runs libusb's event loop for up to `timeout`; completed transfers call back into the tracker.
  void handle_events(std::chrono::milliseconds timeout);
  /// The device went away (or failed for good); the reason is in gone_reason().
  bool gone() const { return gone_; }
  const std::string& gone_reason() const { return gone_reason_; }
  /// E.g. "bus 1 port 1 (1209:0001), interface 0, endpoint 0x81, 24-byte packets, usbhid detached".
  const std::string& description() const { return description_; }

  explicit UsbConnection(UsbTracker& tracker) : tracker_(tracker) {}

  // libusb callbacks (event loop, reader thread).
  void complete(libusb_transfer* transfer);
  void device_left(libusb_device* device);

 private:
  Status claim(const UsbTrackerConfig& config, libusb_device* device);
  void resubmit(libusb_transfer* transfer);
  void mark_gone(const std::string& reason);
  void cancel_all();

  UsbTracker& tracker_;
  libusb_context* context_ = nullptr;
  libusb_device* device_ = nullptr;  // referenced while open
  libusb_device_handle* handle_ = nullptr;
  int interface_number_ = -1;
  bool interface_claimed_ = false;
  int hotplug_handle_ = 0;
  bool hotplug_registered_ = false;
  std::vector<libusb_transfer*> transfers_;
  std::vector<std::vector<std::uint8_t>> buffers_;
  int in_flight_ = 0;
  int consecutive_errors_ = 0;
  bool cancelling_ = false;
  bool gone_ = false;
  std::string gone_reason_;
  std::string description_;
};

}  // namespace gazelight::hmd::tracking
