// What every renderer in `gazelight bench` draws: the scene over its head path at 60 Hz, both eyes
// of the HMD (half the profile's IPD to each side of the head), at the profile's per-eye size.
#pragma once

#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::apps {

/// The bench presents into an XRGB8888 side-by-side scan-out (KMS, fbdev, SDL and the PNG sink are
/// XRGB8888), so its eyes render in the format `gazelight run` renders for such a display.
inline constexpr raster::PixelFormat kBenchEyeFormat =
    engine::eye_format_for_display(raster::PixelFormat::kXrgb8888);

struct StereoCameras {
  hmd::Camera left;
  hmd::Camera right;
};

/// Scene time of frame `index` (warm-up frames first, then measured ones): 60 frames per second
/// along the head path, wrapping at the loop's duration.
double bench_frame_time(const engine::FrameLoop& loop, int index);

/// The two eyes at scene time t, with the scene camera's lens and the eye's aspect ratio.
StereoCameras bench_eye_cameras(const engine::FrameLoop& loop, double t, const hmd::HmdProfile& profile);

}  // namespace gazelight::apps
