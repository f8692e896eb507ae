#include "gazelight/hmd/presenter.hpp"

#include <string>

#include "presenter_common.hpp"

namespace gazelight::hmd {

namespace detail {
Status missing_eye_error(const char* presenter, Eye eye) {
  const char* name = eye == Eye::kLeft ? "left" : (eye == Eye::kRight ? "right" : "centre");
  return Error{std::string(presenter) + " presenter: no image for the " + name + " eye"};
}
}  // namespace detail

Result<std::unique_ptr<Presenter>> make_presenter(const HmdProfile& profile,
                                                  platform::DisplayBackend& display,
                                                  PresenterOptions options) {
  const platform::DisplayInfo& info = display.info();
  const int width = profile.stereo == StereoMode::kMono ? profile.eye_width : scanout_width(profile);
  const int height = scanout_height(profile);
  if (info.width < width || info.height < height) {
    return Error{"HMD profile " + profile.name + " (" + std::string(stereo_mode_name(profile.stereo)) +
                 ") needs a " + std::to_string(width) + "x" + std::to_string(height) + " scan-out; " +
                 info.backend + " " + info.device + " shows " + std::to_string(info.width) + "x" +
                 std::to_string(info.height)};
  }
  if (display.head_count() == 2 && profile.stereo == StereoMode::kFrameSequential) {
    return Error{"HMD profile " + profile.name + " is frame-sequential (one input): " + info.backend + " " +
                 info.device + " has one head per eye; use one output"};
  }
  switch (profile.stereo) {
    case StereoMode::kSideBySide:
      return make_side_by_side_presenter(display, profile.eye_width, profile.eye_height);
    case StereoMode::kFrameSequential:
      return make_frame_sequential_presenter(display, profile.eye_width, profile.eye_height, options);
    case StereoMode::kMono:
      return make_mono_presenter(display, profile.eye_width, profile.eye_height);
  }
  return Error{"unknown stereo mode"};
}

}  // namespace gazelight::hmd
