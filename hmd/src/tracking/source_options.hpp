// The `,key=value` options after the device of a tracker source string ("fob:/dev/ttyUSB0,baud=38400",
// "usb:1209:0001,decoder=wrap920", "replay:FILE,speed=max"), split the same way for every source.
#pragma once

#include <string>
#include <string_view>

#include "gazelight/core/result.hpp"

namespace gazelight::hmd::tracking {

/// A source string split at its first comma: the device (or file) and the options after it.
/// Devices and files containing commas are not supported.
struct SourceSpec {
  std::string_view device;
  std::string_view options;
};
SourceSpec split_source_spec(std::string_view spec);

/// One option: all of it (`text`), and its key and value around the first '=' (value empty without).
struct SourceOption {
  std::string_view text;
  std::string_view key;
  std::string_view value;
};

/// Takes the next comma-separated option off the front of `options`; false when none is left.
bool take_source_option(std::string_view& options, SourceOption& option);

/// The error for an option whose value is not allowed: "WHERE: key=value is not valid (ALLOWED)".
Error invalid_source_option(const std::string& where, const SourceOption& option, const char* allowed);

/// A whole decimal int (no sign other than '-', no trailing characters).
bool parse_source_int(std::string_view text, int& out);

}  // namespace gazelight::hmd::tracking
