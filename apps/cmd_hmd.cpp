// `gazelight hmd`: the HMD profiles (list, show) and a wiring check that shows a test pattern per
// eye on a display (test-pattern). See docs/hmd-setup.md.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cmd_hmd.hpp"
#include "gazelight/hmd/presenter.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/platform/display_restore.hpp"

namespace gazelight::apps {

int run_hmd_list() {
  std::printf("%-10s %-11s %-17s %-17s %s\n", "name", "eye pixels", "FOV H x V", "stereo", "input refresh");
  for (const hmd::HmdProfile& p : hmd::builtin_profiles()) {
    char pixels[24];
    char fov[32];
    std::snprintf(pixels, sizeof pixels, "%dx%d", p.eye_width, p.eye_height);
    std::snprintf(fov, sizeof fov, "%.1f x %.1f deg", p.fov.horizontal_deg, p.fov.vertical_deg);
    std::printf("%-10s %-11s %-17s %-17s %.2f Hz\n", p.name.c_str(), pixels, fov,
                std::string(hmd::stereo_mode_name(p.stereo)).c_str(), p.input_refresh_hz);
  }
  std::printf("(a user profile is a JSON file: gazelight hmd show FILE.json; see docs/hmd-setup.md)\n");
  return kExitOk;
}

int run_hmd_show(const HmdShowOptions& options) {
  Result<hmd::HmdProfile> profile = hmd::find_profile(options.name);
  if (!profile) {
    std::fprintf(stderr, "gazelight hmd show: %s\n", profile.error().message.c_str());
    return kExitBadInput;
  }
  std::cout << hmd::describe_profile(*profile);
  return kExitOk;
}

namespace {

/// A per-eye card: the eye's colour, a white frame and a large letter-like bar pattern (one bar
/// for left, two for right) so crossed cables are obvious.
raster::ColorBuffer eye_card(int width, int height, hmd::Eye eye) {
  raster::ColorBuffer card(width, height, raster::PixelFormat::kRgba8888);
  const bool left = eye != hmd::Eye::kRight;
  card.clear(left ? raster::Rgba8{160, 30, 30, 255} : raster::Rgba8{30, 50, 170, 255});
  const raster::ColorView view = card.view();
  const raster::Rgba8 white{255, 255, 255, 255};
  platform::fill_rect(view, 0, 0, width, 2, white);
  platform::fill_rect(view, 0, height - 2, width, 2, white);
  platform::fill_rect(view, 0, 0, 2, height, white);
  platform::fill_rect(view, width - 2, 0, 2, height, white);
  platform::fill_rect(view, width / 2 - 1, height / 2 - 20, 2, 40, white);  // centre cross
  platform::fill_rect(view, width / 2 - 20, height / 2 - 1, 40, 2, white);
  const int bars = left ? 1 : 2;
  for (int i = 0; i < bars; ++i)
    platform::fill_rect(view, width / 8 + i * width / 10, height / 8, width / 20, height / 4, white);
  return card;
}

}  // namespace

int run_hmd_test_pattern(const HmdTestPatternOptions& options) {
  const std::string& profile_name = options.hmd;
  const std::string& display_spec = options.display;
  const int frames = options.frames;
  const bool sync_code = options.sync_code;
  Result<hmd::HmdProfile> profile = hmd::find_profile(profile_name);
  if (!profile) {
    std::fprintf(stderr, "gazelight hmd test-pattern: %s\n", profile.error().message.c_str());
    return kExitBadInput;
  }
  platform::install_display_signal_handlers(/*graceful=*/true);
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_display(display_spec, hmd::display_request(*profile));
  if (!display) {
    std::fprintf(stderr, "gazelight hmd test-pattern: %s\n", display.error().message.c_str());
    return kExitFailure;
  }
  std::cerr << platform::describe((*display)->info()) << "\n";
  Result<std::unique_ptr<hmd::Presenter>> presenter =
      hmd::make_presenter(*profile, **display, hmd::PresenterOptions{.sync_code = sync_code});
  if (!presenter) {
    std::fprintf(stderr, "gazelight hmd test-pattern: %s\n", presenter.error().message.c_str());
    return kExitFailure;
  }
  raster::ColorBuffer left = eye_card(profile->eye_width, profile->eye_height, hmd::Eye::kLeft);
  raster::ColorBuffer right = eye_card(profile->eye_width, profile->eye_height, hmd::Eye::kRight);
  const hmd::EyeImage images[] = {
      {hmd::Eye::kLeft, left.view()}, {hmd::Eye::kRight, right.view()}, {hmd::Eye::kCentre, left.view()}};
  for (int frame = 0; frame < frames && !platform::stop_requested(); ++frame) {
    if (Status shown = (*presenter)->present(images); !shown) {
      std::fprintf(stderr, "gazelight hmd test-pattern: %s\n", shown.error().message.c_str());
      return kExitFailure;
    }
  }
  const hmd::PresenterStats& stats = (*presenter)->stats();
  std::fprintf(stderr, "presented %llu frames (%llu parity slips)\n",
               static_cast<unsigned long long>(stats.frames_presented),
               static_cast<unsigned long long>(stats.parity_slips));
  return kExitOk;
}

}  // namespace gazelight::apps
