// Live video textures for `gazelight bench --video DEVICE`: DEVICE is bound to the scene's
// screen texture exactly as `gazelight run --video` binds it (apps/run_video_source.hpp), then
// stereo frames are paced at the HMD's refresh rate, each taking the newest camera frame into the
// texture before the eyes render, as `gazelight run` does. Per frame: the time of
// RunVideoSources::update() (take the frame from the capture's exchange, convert it into the
// texture, mean luminance) beside the other stages, and the age of the video frame shown: the
// driver's capture stamp (V4L2 buffer timestamp, CLOCK_MONOTONIC) → present returned.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "bench_report.hpp"
#include "gazelight/core/result.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/raster/render_target.hpp"
#include "run_video_source.hpp"

namespace gazelight::apps {

/// What the video section measures.
struct VideoBenchRequest {
  /// The capture node (`--video`), fed to the scene's "v4l2:" textures or its first luminous screen.
  std::string device;
  /// Paced frames before the measured ones; warm-up also lasts until kVideoWarmupFrames new video
  /// frames were shown, so that every slot of the capture's triple buffer has been written once.
  int warmup_frames = 30;
  int frames = 200;
  /// How long to wait for the device's first frame (and the warm-up's new frames) before the
  /// section fails, naming the device.
  double first_frame_timeout_s = 3.0;
};

/// New video frames the warm-up shows at least (the capture's three exchange slots).
inline constexpr uint64_t kVideoWarmupFrames = 3;

/// The section's own eye workers (a second copy of the scene, so the other sections render the
/// scene's own texture) with the video device bound, and the measurement.
class VideoTextureBench {
 public:
  /// Loads `scene_path` for both eyes at the profile's per-eye size on `threads` render threads and
  /// opens `device` as `gazelight run --video` does. A device that cannot be opened, or a scene
  /// without a "v4l2:" texture or a luminous screen, is an error naming the device (bad input).
  static Result<std::unique_ptr<VideoTextureBench>> open(const std::string& scene_path,
                                                         const std::string& device,
                                                         const hmd::HmdProfile& profile, int threads);

  /// Waits for the first video frame, warms up, then measures `request.frames` stereo frames, one
  /// per refresh. A device that delivers no frame in time gives a row with `failure` set, naming it.
  VideoTextureRow measure(const VideoBenchRequest& request);

 private:
  VideoTextureBench(std::unique_ptr<engine::EyeWorkers> workers, const hmd::HmdProfile& profile);

  // Declared before the sources, which refer to its loops: destroyed after them.
  std::unique_ptr<engine::EyeWorkers> workers_;
  hmd::HmdProfile profile_;
  raster::ColorBuffer scanout_;
  std::unique_ptr<RunVideoSources> sources_;
};

}  // namespace gazelight::apps
