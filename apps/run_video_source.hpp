// The live video textures of `gazelight run` (docs/video.md, "Live textures in a scene"): one V4L2
// capture per device, each feeding its scene texture and the brightness of the luminous objects
// that show it.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/video_texture.hpp"
#include "gazelight/platform/v4l2_capture.hpp"

namespace gazelight::apps {

/// Which scene texture `--video DEVICE` feeds when the scene has no "v4l2:" texture: the texture of
/// the first luminous object that is a screen (textured and opaque, `blend` off — a window drawn
/// with alpha is not one). Returns −1 when there is none.
int first_luminous_screen_texture(const engine::FrameLoop& frames);

class RunVideoSources {
 public:
  /// Opens the video devices of the scene (loaded into every loop of `loops`, one per eye):
  ///  - without `override_device`, each "v4l2:" texture's own device;
  ///  - with it, that device feeds every "v4l2:" texture of the scene, or, when the scene has none,
  ///    the first luminous screen (first_luminous_screen_texture(); capture size 640x480).
  /// A device that cannot be opened (missing, not a capture node, no format gazelight converts) and
  /// --video on a scene without a luminous screen are errors naming the device. Nothing is opened
  /// when the scene has no video texture and there is no override.
  static Result<std::unique_ptr<RunVideoSources>> open(std::span<engine::FrameLoop* const> loops,
                                                       const std::string& override_device);

  /// Per frame, before the eyes render: each texture takes its device's newest frame (never waits).
  /// Allocates nothing. Returns how many textures showed a new frame.
  size_t update();

  bool empty() const { return textures_.empty(); }
  /// The devices in the order opened, for measurements (`gazelight bench --video`): texture `i`
  /// shows capture `i`.
  size_t size() const { return textures_.size(); }
  const engine::VideoTexture& texture(size_t i) const { return *textures_[i]; }
  const platform::V4l2Capture& capture(size_t i) const { return *captures_[i]; }
  /// One line per device: frames shown, brightness, capture faults and recoveries.
  std::string summary() const;

 private:
  RunVideoSources() = default;
  std::vector<std::unique_ptr<platform::V4l2Capture>> captures_;
  std::vector<std::unique_ptr<engine::VideoTexture>> textures_;
};

}  // namespace gazelight::apps
