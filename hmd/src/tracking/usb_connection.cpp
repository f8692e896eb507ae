#include "usb_connection.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include <libusb.h>

namespace gazelight::hmd::tracking {
namespace {

// After this many failed transfers in a row the link is treated as gone and re-established.
constexpr int kMaxConsecutiveErrors = 8;
// Cancelled transfers normally return at once; a device that never returns them is abandoned
// (leaked, never freed while the kernel may still write into it) after this long.
constexpr std::chrono::milliseconds kCancelWait{2000};

void LIBUSB_CALL on_transfer_done(libusb_transfer* transfer) {
  static_cast<UsbConnection*>(transfer->user_data)->complete(transfer);
}

int LIBUSB_CALL on_hotplug(libusb_context* /*context*/, libusb_device* device, libusb_hotplug_event /*event*/,
                           void* user) {
  static_cast<UsbConnection*>(user)->device_left(device);
  return 0;  // stay registered
}

std::string hex4(std::uint16_t value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value);
  return text;
}

// "BUS-PORT.PORT…" as sysfs names the device; "BUS-0" for a root hub.
std::string bus_path_of(libusb_device* device) {
  std::uint8_t ports[8];
  const int depth = libusb_get_port_numbers(device, ports, sizeof ports);
  std::string path = std::to_string(libusb_get_bus_number(device)) + "-";
  if (depth <= 0) return path + "0";
  for (int i = 0; i < depth; ++i) {
    if (i > 0) path += '.';
    path += std::to_string(ports[i]);
  }
  return path;
}

// The kernel driver bound to an interface, from sysfs (empty when none or unknown).
std::string kernel_driver_name(const std::string& bus_path, int configuration, int interface_number) {
  const std::string link = "/sys/bus/usb/devices/" + bus_path + ":" + std::to_string(configuration) + "." +
                           std::to_string(interface_number) + "/driver";
  std::error_code error;
  const auto target = std::filesystem::read_symlink(link, error);
  return error ? std::string{} : target.filename().string();
}

const char* transfer_status_name(int status) {
  switch (status) {
    case LIBUSB_TRANSFER_ERROR:
      return "transfer error";
    case LIBUSB_TRANSFER_TIMED_OUT:
      return "transfer timed out";
    case LIBUSB_TRANSFER_STALL:
      return "endpoint stalled";
    case LIBUSB_TRANSFER_OVERFLOW:
      return "report longer than the endpoint's packet size (overflow)";
    default:
      return "transfer failed";
  }
}

}  // namespace

Result<std::unique_ptr<UsbConnection>> UsbConnection::open(const UsbTrackerConfig& config,
                                                           UsbTracker& tracker) {
  const std::string source = config.source();
  auto connection = std::make_unique<UsbConnection>(tracker);
  if (const int r = libusb_init(&connection->context_); r != 0) {
    connection->context_ = nullptr;
    return Error{source + ": cannot initialise libusb: " + libusb_error_name(r)};
  }
  libusb_device** list = nullptr;
  const ssize_t count = libusb_get_device_list(connection->context_, &list);
  if (count < 0) {
    return Error{source + ": cannot list USB devices: " + libusb_error_name(static_cast<int>(count))};
  }
  libusb_device* match = nullptr;
  std::string seen;
  for (ssize_t i = 0; i < count; ++i) {
    libusb_device_descriptor descriptor{};
    if (libusb_get_device_descriptor(list[i], &descriptor) != 0) continue;
    const std::string path = bus_path_of(list[i]);
    const bool matches = config.bus_path.empty() ? descriptor.idVendor == config.vendor_id &&
                                                       descriptor.idProduct == config.product_id
                                                 : path == config.bus_path;
    if (matches && match == nullptr) match = list[i];
    if (i < 8) {
      seen += (seen.empty() ? "" : ", ") + hex4(descriptor.idVendor) + ":" + hex4(descriptor.idProduct) +
              " at " + path;
    }
  }
  if (match != nullptr) connection->device_ = libusb_ref_device(match);
  libusb_free_device_list(list, 1);
  if (connection->device_ == nullptr) {
    return Error{source + ": no such USB device (present: " + (seen.empty() ? "none" : seen) + ")"};
  }
  if (Status s = connection->claim(config, connection->device_); !s) return s.error();
  return connection;
}

Status UsbConnection::claim(const UsbTrackerConfig& config, libusb_device* device) {
  const std::string source = config.source();
  const std::string path = bus_path_of(device);
  libusb_device_descriptor descriptor{};
  (void)libusb_get_device_descriptor(device, &descriptor);
  const std::string who = source + " (" + hex4(descriptor.idVendor) + ":" + hex4(descriptor.idProduct) +
                          " at bus path " + path + ")";

  libusb_config_descriptor* configuration = nullptr;
  if (const int r = libusb_get_active_config_descriptor(device, &configuration); r != 0) {
    return Error{who + ": cannot read the configuration descriptor: " + libusb_error_name(r)};
  }
  int endpoint = -1;
  int packet_size = 0;
  for (int i = 0; i < configuration->bNumInterfaces && endpoint < 0; ++i) {
    if (configuration->interface[i].num_altsetting < 1) continue;
    const libusb_interface_descriptor& setting = configuration->interface[i].altsetting[0];
    if (config.interface_number >= 0 && setting.bInterfaceNumber != config.interface_number) continue;
    for (int e = 0; e < setting.bNumEndpoints; ++e) {
      const libusb_endpoint_descriptor& ep = setting.endpoint[e];
      const bool in = (ep.bEndpointAddress & LIBUSB_ENDPOINT_DIR_MASK) == LIBUSB_ENDPOINT_IN;
      const bool interrupt = (ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) == LIBUSB_TRANSFER_TYPE_INTERRUPT;
      if (in && interrupt) {
        endpoint = ep.bEndpointAddress;
        packet_size = ep.wMaxPacketSize & 0x7FF;  // bits 11-12 are the high-speed multiplier
        interface_number_ = setting.bInterfaceNumber;
        break;
      }
    }
  }
  const int configuration_value = configuration->bConfigurationValue;
  libusb_free_config_descriptor(configuration);
  if (endpoint < 0 || packet_size <= 0) {
    return Error{
        who + ": no interrupt-IN endpoint" +
        (config.interface_number >= 0 ? " on interface " + std::to_string(config.interface_number) : "") +
        ": not a tracker this driver can read"};
  }

  if (const int r = libusb_open(device, &handle_); r != 0) {
    handle_ = nullptr;
    if (r == LIBUSB_ERROR_ACCESS) {
      return Error{who +
                   ": permission denied opening the device: run as root or add a udev rule giving "
                   "your user access (docs/tracking.md)"};
    }
    return Error{who + ": cannot open: " + libusb_error_name(r)};
  }
  const std::string driver = kernel_driver_name(path, configuration_value, interface_number_);
  // libusb detaches the kernel driver on claim and re-attaches it on release.
  (void)libusb_set_auto_detach_kernel_driver(handle_, 1);
  if (const int r = libusb_claim_interface(handle_, interface_number_); r != 0) {
    return Error{who + ": cannot claim interface " + std::to_string(interface_number_) + ": " +
                 libusb_error_name(r) + (r == LIBUSB_ERROR_BUSY ? " (another program has claimed it)" : "")};
  }
  interface_claimed_ = true;

  if (libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) != 0) {
    hotplug_registered_ =
        libusb_hotplug_register_callback(context_, LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT, 0, descriptor.idVendor,
                                         descriptor.idProduct, LIBUSB_HOTPLUG_MATCH_ANY, on_hotplug, this,
                                         &hotplug_handle_) == LIBUSB_SUCCESS;
  }

  const int transfers = std::max(1, config.transfers_in_flight);
  buffers_.assign(static_cast<std::size_t>(transfers),
                  std::vector<std::uint8_t>(static_cast<std::size_t>(packet_size)));
  for (int i = 0; i < transfers; ++i) {
    libusb_transfer* transfer = libusb_alloc_transfer(0);
    if (transfer == nullptr) return Error{who + ": out of memory for USB transfers"};
    transfers_.push_back(transfer);
    // One packet per transfer: a report fills it, and the zero-length packet f_hid sends after a
    // full-size report arrives as its own (skipped) transfer instead of merging two reports.
    libusb_fill_interrupt_transfer(transfer, handle_, static_cast<unsigned char>(endpoint),
                                   buffers_[static_cast<std::size_t>(i)].data(), packet_size,
                                   on_transfer_done, this, 0);
    if (const int r = libusb_submit_transfer(transfer); r != 0) {
      return Error{who + ": cannot start reading endpoint: " + libusb_error_name(r)};
    }
    ++in_flight_;
  }

  char endpoint_text[8];
  std::snprintf(endpoint_text, sizeof endpoint_text, "0x%02x", endpoint);
  description_ = hex4(descriptor.idVendor) + ":" + hex4(descriptor.idProduct) + " at bus path " + path +
                 ", interface " + std::to_string(interface_number_) + ", endpoint " + endpoint_text + ", " +
                 std::to_string(packet_size) + "-byte packets, " +
                 (driver.empty() ? std::string("no kernel driver was bound") : driver + " detached");
  return {};
}

UsbConnection::~UsbConnection() {
  cancel_all();
  if (in_flight_ > 0) {
    // The kernel still owns buffers: leaking the context is safer than freeing them.
    std::fprintf(stderr, "gazelight: %d USB transfers did not return after cancelling; leaving them\n",
                 in_flight_);
    return;
  }
  for (libusb_transfer* transfer : transfers_) libusb_free_transfer(transfer);
  if (interface_claimed_)
    (void)libusb_release_interface(handle_, interface_number_);  // re-attaches the driver
  if (hotplug_registered_) libusb_hotplug_deregister_callback(context_, hotplug_handle_);
  if (handle_ != nullptr) libusb_close(handle_);
  if (device_ != nullptr) libusb_unref_device(device_);
  if (context_ != nullptr) libusb_exit(context_);
}

void UsbConnection::cancel_all() {
  cancelling_ = true;
  for (libusb_transfer* transfer : transfers_) (void)libusb_cancel_transfer(transfer);
  const auto deadline = std::chrono::steady_clock::now() + kCancelWait;
  while (in_flight_ > 0 && std::chrono::steady_clock::now() < deadline) {
    handle_events(std::chrono::milliseconds(50));
  }
}

void UsbConnection::handle_events(std::chrono::milliseconds timeout) {
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout.count() / 1000);
  tv.tv_usec = static_cast<suseconds_t>((timeout.count() % 1000) * 1000);
  if (const int r = libusb_handle_events_timeout_completed(context_, &tv, nullptr);
      r != 0 && r != LIBUSB_ERROR_INTERRUPTED && r != LIBUSB_ERROR_TIMEOUT) {
    mark_gone(std::string("libusb event loop failed: ") + libusb_error_name(r));
  }
}

void UsbConnection::complete(libusb_transfer* transfer) {
  const double arrival_s = monotonic_seconds();
  switch (transfer->status) {
    case LIBUSB_TRANSFER_COMPLETED:
      consecutive_errors_ = 0;
      if (transfer->actual_length == 0) {
        tracker_.on_zero_length_transfer();
      } else {
        tracker_.on_report(std::span<const std::uint8_t>(transfer->buffer,
                                                         static_cast<std::size_t>(transfer->actual_length)),
                           arrival_s);
      }
      resubmit(transfer);
      return;
    case LIBUSB_TRANSFER_CANCELLED:
      --in_flight_;
      return;
    case LIBUSB_TRANSFER_NO_DEVICE:
      --in_flight_;
      mark_gone("the device was unplugged (no device)");
      return;
    default:
      tracker_.on_transfer_error(transfer_status_name(transfer->status));
      if (++consecutive_errors_ > kMaxConsecutiveErrors) {
        --in_flight_;
        // What an unplug mid-transfer usually looks like before the kernel reports the device gone.
        mark_gone("the device stopped responding (" + std::to_string(consecutive_errors_) +
                  " failed transfers in a row, last: " + transfer_status_name(transfer->status) +
                  "): unplugged, reset or failing");
        return;
      }
      resubmit(transfer);
      return;
  }
}

void UsbConnection::resubmit(libusb_transfer* transfer) {
  if (cancelling_ || gone_) {
    --in_flight_;
    return;
  }
  if (const int r = libusb_submit_transfer(transfer); r != 0) {
    --in_flight_;
    mark_gone(r == LIBUSB_ERROR_NO_DEVICE ? std::string("the device was unplugged (no device)")
                                          : std::string("cannot queue a transfer: ") + libusb_error_name(r));
  }
}

void UsbConnection::device_left(libusb_device* device) {
  if (device == device_) mark_gone("the device was unplugged (hotplug event)");
}

void UsbConnection::mark_gone(const std::string& reason) {
  if (gone_) return;
  gone_ = true;
  gone_reason_ = reason;
}

}  // namespace gazelight::hmd::tracking
