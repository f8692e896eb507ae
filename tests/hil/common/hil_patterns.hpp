// Test images shown on the devices inside the HIL guest, and the scan-out each screendump must
// equal. The guest and the host checker build them from the same code, so a dump can be compared
// exactly with what was rendered.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::hil {

/// A test card: colour bars, a few rasterized triangles and a 1-pixel white frame, RGBA. `seed`
/// changes colours and triangle positions so different frames cannot be confused.
raster::ColorBuffer test_card(int width, int height, int seed);

/// The image rendered for one eye in the presenter tests.
raster::ColorBuffer eye_image(int width, int height, hmd::Eye eye);

/// What a side-by-side scan-out shows: left eye_image beside the right one (2W×H).
raster::ColorBuffer side_by_side_frame(int eye_width, int eye_height);
/// What a frame-sequential scan-out shows for `eye`: its eye_image with the sync code.
raster::ColorBuffer frame_sequential_frame(int width, int height, hmd::Eye eye);

/// Screendumps the display guest takes. Names: kms-mode-WxH, kms-sbs-v8, kms-fs-5dt-I-EYE,
/// fbdev-sbs-v8, fbdev-fs-5dt-I-EYE (I = frame number, EYE = left or right), kms-2head-I-HEAD (the
/// left or right card of the two-head display; frame 1 shows the eyes swapped).
inline constexpr int kFrameSequentialDumps = 4;
std::string kms_mode_dump(int width, int height);
std::string frame_sequential_dump(const std::string& backend, int frame, hmd::Eye eye);

/// The image a dump named `name` must show at its top left (the rest of the scan-out black), or
/// nothing when the name is not one of the above.
std::optional<raster::ColorBuffer> expected_dump(const std::string& name);

/// The KMS modes the guest sets (640x480, 800x600, 1280x480, 1600x600).
struct ModeCase {
  int width;
  int height;
};
const std::vector<ModeCase>& kms_mode_cases();

}  // namespace gazelight::hil
