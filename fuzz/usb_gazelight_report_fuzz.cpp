// The gazelight USB tracker report (usb_gazelight_report.hpp): 24-byte interrupt-IN reports.
#include "fuzz_target.hpp"
#include "gazelight/hmd/tracking/usb_gazelight_report.hpp"
#include "usb_report_fuzz.hpp"

GAZELIGHT_FUZZ_TARGET(usb_gazelight_report) {
  gazelight::hmd::tracking::GazelightReportDecoder decoder;
  gazelight::fuzz::decode_reports(decoder, gazelight::hmd::tracking::kGazelightReportSize, data, size);
  return 0;
}
