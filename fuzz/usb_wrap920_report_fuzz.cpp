// The Vuzix Wrap 920 tracker report (usb_wrap920_report.hpp): raw IMU counts through the
// complementary filter, whose state carries from report to report.
#include "fuzz_target.hpp"
#include "gazelight/hmd/tracking/usb_wrap920_report.hpp"
#include "usb_report_fuzz.hpp"

GAZELIGHT_FUZZ_TARGET(usb_wrap920_report) {
  gazelight::hmd::tracking::Wrap920ReportDecoder decoder;
  gazelight::fuzz::decode_reports(decoder, gazelight::hmd::tracking::kWrap920ReportSize, data, size);
  return 0;
}
