// In-band frame-sequential sync ("white line code"): the bottom row of each frame says which eye
// it carries, for emitters and shutter glasses that read the video signal. Left-eye frames have
// the left 25 % of the row white and the rest black, right-eye frames the left 75 % white.
#pragma once

#include <optional>

#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::hmd {

/// Width of the white run on the bottom row for `eye` (kCentre counts as left).
int sync_code_white_pixels(Eye eye, int row_width);

/// Overwrites the bottom row of `frame` with the code for `eye`.
void draw_sync_code(const raster::ColorView& frame, Eye eye);

/// Reads the code from row `row` of `frame` (the bottom row when negative): the eye when the
/// row is a white run from the left edge then black to the right edge, with the run's length
/// within 5 % of the row of 25 % or 75 %; nothing otherwise.
std::optional<Eye> read_sync_code(const raster::ColorView& frame, int row = -1);

}  // namespace gazelight::hmd
