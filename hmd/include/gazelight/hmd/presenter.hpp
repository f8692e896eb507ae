// Presenters: put already-rendered eye images on an HMD through a display backend.
//
//  - side-by-side: both eyes into one 2W×H scan-out, left eye in the left half, or, on a display
//    with two heads (DisplayBackend::head_count()), each eye on its own output, both flipped together;
//  - frame-sequential: one eye per refresh, the eye chosen by the parity of the refresh the frame
//    will go out at (from the backend's flip/vsync counter), with an optional sync code;
//  - mono: one centred eye.
//
// The frame loop asks next_eyes(), samples a pose and renders each of those eyes (for
// frame-sequential, one eye with a pose sampled just before it), then calls present().
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::hmd {

/// One eye's finished image (any pixel format; eye_width × eye_height of the profile).
struct EyeImage {
  Eye eye = Eye::kLeft;
  raster::ColorView pixels;
};

struct PresenterStats {
  uint64_t frames_presented = 0;
  /// Frames whose refresh was not the one their eye was chosen for (a missed refresh): the eye
  /// shown was the other eye's slot; the sync code still tells the glasses the truth.
  uint64_t parity_slips = 0;
  uint64_t last_refresh_index = 0;
};

class Presenter {
 public:
  virtual ~Presenter() = default;
  /// Eyes to render for the next present(), in rendering order.
  virtual std::span<const Eye> next_eyes() const = 0;
  /// Copies (and converts) the images into the back buffer and presents it. `images` must hold
  /// each eye next_eyes() returned; an eye image smaller than the eye size is placed top-left.
  virtual Status present(std::span<const EyeImage> images) = 0;
  virtual const PresenterStats& stats() const = 0;
};

struct PresenterOptions {
  /// Frame-sequential only: draw the white-line sync code on the bottom row.
  bool sync_code = false;
};

/// Side-by-side into one scan-out of at least 2W×H, or one eye per head of a two-head display.
std::unique_ptr<Presenter> make_side_by_side_presenter(platform::DisplayBackend& display, int eye_width,
                                                       int eye_height);
/// Alternate eyes per refresh; eye = left on even refresh indices.
std::unique_ptr<Presenter> make_frame_sequential_presenter(platform::DisplayBackend& display, int eye_width,
                                                           int eye_height, PresenterOptions options = {});
/// The centre eye only.
std::unique_ptr<Presenter> make_mono_presenter(platform::DisplayBackend& display, int eye_width,
                                               int eye_height);

/// The presenter the profile's stereo mode calls for. Fails when the display is smaller than
/// the scan-out the profile needs, or has two heads and the profile is frame-sequential.
Result<std::unique_ptr<Presenter>> make_presenter(const HmdProfile& profile,
                                                  platform::DisplayBackend& display,
                                                  PresenterOptions options = {});

/// The eye a frame-sequential frame at `refresh_index` carries.
constexpr Eye eye_for_refresh(uint64_t refresh_index) {
  return refresh_index % 2 == 0 ? Eye::kLeft : Eye::kRight;
}

}  // namespace gazelight::hmd
