// The USB report decoders' shared drive: the input cut into reports as the interrupt endpoint
// delivers them, decoded one after another into one decoder (whose state carries over).
#pragma once

#include <algorithm>
#include <span>

#include "gazelight/hmd/tracking/usb_report_decoder.hpp"

namespace gazelight::fuzz {

/// The first byte is the time between reports in milliseconds (0 included); then the whole rest
/// as one report, then the rest cut into reports of `report_size` bytes (the last may be short),
/// with a reset() where a report's first byte is 0xFF, as after a re-plug.
inline void decode_reports(hmd::tracking::UsbReportDecoder& decoder, size_t report_size, const uint8_t* data,
                           size_t size) {
  if (size == 0) return;
  const double step_s = data[0] / 1000.0;
  const std::span<const uint8_t> rest(data + 1, size - 1);
  double arrival_s = 1.0;
  (void)decoder.decode(rest, arrival_s);
  for (size_t offset = 0; offset < rest.size(); offset += report_size) {
    const std::span<const uint8_t> report = rest.subspan(offset, std::min(report_size, rest.size() - offset));
    if (report.front() == 0xFF) decoder.reset();
    arrival_s += step_s;
    (void)decoder.decode(report, arrival_s);
  }
}

}  // namespace gazelight::fuzz
