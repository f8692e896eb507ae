// `usb:` source strings and the decoder they select.
#include <charconv>
#include <cstdio>

#include "gazelight/hmd/tracking/usb_gazelight_report.hpp"
#include "gazelight/hmd/tracking/usb_tracker.hpp"
#include "source_options.hpp"

namespace gazelight::hmd::tracking {
namespace {

bool parse_hex16(std::string_view text, std::uint16_t& out) {
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) text.remove_prefix(2);
  if (text.empty() || text.size() > 4) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out, 16);
  return ec == std::errc{} && ptr == text.data() + text.size();
}

// BUS-PORT[.PORT…]: decimal numbers, as sysfs names USB devices.
bool is_bus_path(std::string_view text) {
  const std::size_t dash = text.find('-');
  if (dash == 0 || dash == std::string_view::npos || dash + 1 == text.size()) return false;
  bool digit_before = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c >= '0' && c <= '9') {
      digit_before = true;
    } else if ((c == '.' && i > dash) || i == dash) {
      if (!digit_before) return false;
      digit_before = false;
    } else {
      return false;
    }
  }
  return digit_before;
}

}  // namespace

std::string UsbTrackerConfig::source() const {
  if (!bus_path.empty()) return "usb:" + bus_path;
  char text[16];
  std::snprintf(text, sizeof text, "%04x:%04x", vendor_id.value_or(0), product_id.value_or(0));
  return std::string("usb:") + text;
}

Result<UsbTrackerConfig> parse_usb_tracker_spec(std::string_view spec) {
  UsbTrackerConfig config;
  const std::string where = "usb:" + std::string(spec);
  SourceSpec parts = split_source_spec(spec);
  const std::string_view device = parts.device;
  if (const std::size_t colon = device.find(':'); colon != std::string_view::npos) {
    std::uint16_t vendor = 0;
    std::uint16_t product = 0;
    if (!parse_hex16(device.substr(0, colon), vendor) || !parse_hex16(device.substr(colon + 1), product)) {
      return Error{where + ": \"" + std::string(device) + "\" is not VID:PID in hex (e.g. usb:1209:0001)"};
    }
    config.vendor_id = vendor;
    config.product_id = product;
  } else if (is_bus_path(device)) {
    config.bus_path = std::string(device);
  } else {
    return Error{where +
                 ": expected VID:PID in hex (usb:1209:0001) or a bus path BUS-PORT[.PORT…] (usb:1-1.2)"};
  }
  SourceOption option;
  while (take_source_option(parts.options, option)) {
    const std::string_view key = option.key;
    const std::string_view value = option.value;
    const auto bad = [&](const char* allowed) { return invalid_source_option(where, option, allowed); };
    int number = 0;
    if (key == "decoder") {
      if (value == "gazelight") {
        config.decoder = UsbDecoderKind::gazelight;
      } else if (value == "wrap920") {
        config.decoder = UsbDecoderKind::wrap920;
      } else {
        return bad("gazelight or wrap920");
      }
    } else if (key == "interface") {
      if (!parse_source_int(value, number) || number < 0 || number > 255)
        return bad("an interface number 0 to 255");
      config.interface_number = number;
    } else if (key == "stall_ms") {
      if (!parse_source_int(value, number) || number < 10 || number > 60000)
        return bad("10 to 60000 milliseconds");
      config.stall_timeout = std::chrono::milliseconds(number);
    } else if (key == "gyro_dps") {
      if (!parse_source_int(value, number) || number < 1 || number > 10000)
        return bad("a gyro full scale of 1 to 10000 °/s");
      config.wrap920.gyro_full_scale_dps = number;
    } else {
      return Error{where + ": unknown option \"" + std::string(option.text) +
                   "\" (known: decoder, interface, stall_ms, gyro_dps)"};
    }
  }
  return config;
}

std::unique_ptr<UsbReportDecoder> make_usb_report_decoder(const UsbTrackerConfig& config) {
  switch (config.decoder) {
    case UsbDecoderKind::wrap920:
      return std::make_unique<Wrap920ReportDecoder>(config.wrap920);
    case UsbDecoderKind::gazelight:
      break;
  }
  return std::make_unique<GazelightReportDecoder>();
}

}  // namespace gazelight::hmd::tracking
