// HMD profiles (JSON, docs/hmd-setup.md), and what the CLI derives from a profile that parses:
// its description, the display request, the scan-out timing and the per-eye numbers.
#include "fuzz_target.hpp"
#include "gazelight/hmd/profile.hpp"

GAZELIGHT_FUZZ_TARGET(hmd_profile) {
  auto profile = gazelight::hmd::parse_profile_json(gazelight::fuzz::as_text(data, size), "fuzz.json");
  if (!profile) return 0;
  (void)gazelight::hmd::describe_profile(*profile);
  (void)gazelight::hmd::display_request(*profile);
  (void)gazelight::hmd::scanout_timing(*profile);
  (void)gazelight::hmd::per_eye_refresh_hz(*profile);
  (void)gazelight::hmd::pixels_per_degree(*profile);
  return 0;
}
