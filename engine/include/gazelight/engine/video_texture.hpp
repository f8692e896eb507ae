// A live video texture: once per frame, before the eyes render, the newest frame of a video source
// (a V4L2 capture, platform/v4l2_capture.hpp) is converted into a scene texture in place, and its
// mean luminance becomes the brightness of the luminous objects that show it, so the negative head
// lamp follows the picture (docs/video.md, "Live textures in a scene").
//
// The frame loop never waits for the camera: without a new frame (none arrived yet, or the device
// was lost and the capture is retrying) the texture keeps the last good frame and the brightness
// stays. After create() nothing allocates.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/platform/video_frame.hpp"
#include "gazelight/raster/texture.hpp"

namespace gazelight::engine {

/// The BT.601 luminance (0..1) of a grey RGB texel, the brightness before the first frame.
float placeholder_brightness();

class VideoTexture {
 public:
  /// Binds `source` to the scene textures `textures` of every loop in `loops` (one FrameLoop per eye
  /// has its own copy of the scene): the first loop's first texture gets the conversion, the others
  /// a copy. Each texture becomes a mid-grey (scene::kVideoPlaceholderTexel) width × height image —
  /// the capture's negotiated size — until the first frame, and the luminous objects drawn with one
  /// get placeholder_brightness(). `report` receives the one message about frames of the wrong size
  /// (stderr when empty). Fails on no loops or textures, a texture index the scene does not have,
  /// or a size outside 2..8192.
  static Result<std::unique_ptr<VideoTexture>> create(platform::VideoFrameSource& source,
                                                      std::span<FrameLoop* const> loops,
                                                      std::span<const uint32_t> textures, int width,
                                                      int height,
                                                      std::function<void(const std::string&)> report = {});

  /// Per frame, before rendering: takes the newest frame without blocking; when there is one of the
  /// texture's size, converts it into the texture (the frame's top row at t = 1), copies it into the
  /// other loops' textures and sets brightness() = video_frame_mean_luminance(frame) on the luminous
  /// objects. Returns true when a new frame is shown. Never blocks, allocates nothing.
  bool update();

  /// The luminous objects' current brightness (the shown frame's mean luminance).
  float brightness() const { return brightness_; }
  /// Scene objects drawn with the textures that are luminous (their brightness follows the video).
  const std::vector<uint32_t>& luminous_objects() const { return luminous_objects_; }
  const std::string& source_name() const { return source_.name(); }

  /// Frames shown so far, and frames dropped because their size was not the texture's.
  uint64_t frames_shown() const { return frames_shown_; }
  uint64_t frames_refused() const { return frames_refused_; }
  /// The shown frame's capture time (CLOCK_MONOTONIC ns, the driver's stamp) and the source's
  /// index of it; 0 before the first frame.
  uint64_t shown_timestamp_ns() const { return shown_timestamp_ns_; }
  uint64_t shown_index() const { return shown_index_; }

 private:
  VideoTexture(platform::VideoFrameSource& source, std::vector<FrameLoop*> loops,
               std::function<void(const std::string&)> report);
  void set_brightness(float brightness);

  platform::VideoFrameSource& source_;
  std::vector<FrameLoop*> loops_;
  /// Every texture showing the source, across the loops; the first gets the conversion.
  std::vector<raster::Texture*> targets_;
  std::function<void(const std::string&)> report_;
  std::vector<uint32_t> luminous_objects_;
  float brightness_ = 0.0f;
  uint64_t frames_shown_ = 0;
  uint64_t frames_refused_ = 0;
  uint64_t shown_timestamp_ns_ = 0;
  uint64_t shown_index_ = 0;
};

}  // namespace gazelight::engine
