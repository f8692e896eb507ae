// The stereo frame loop of `gazelight run`: per present, the eyes the presenter asks for, each
// rendered with its own camera from the stereo rig and a head pose latched just before it (predicted to
// the refresh the frame will go out at), then presented. Frame-sequential presenters ask for one eye
// per refresh, so each eye gets its own pose. The eyes render through engine::EyeWorkers: with one
// thread one after the other, each pose latched just before its eye; with more, a side-by-side
// frame latches both poses and renders both eyes at once. Every stage is timed into a FrameReport.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/hmd/presenter.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/raster/render_target.hpp"
#include "run_display_probe.hpp"
#include "run_pose_source.hpp"

namespace gazelight::apps {

/// What one eye of the last frame was rendered with.
struct EyeRender {
  hmd::Eye eye = hmd::Eye::kLeft;
  hmd::Camera camera;
  LatchedPose pose;
  /// Monotonic seconds at which the eye was expected on screen (the pose was predicted to it).
  double expected_scanout_s = 0.0;
};

class StereoRunLoop {
 public:
  /// Builds the presenter the profile's stereo mode calls for on `display` and a log of the newest
  /// `report_capacity` frames. `eyes` renders (its buffers: the profile's eye size in
  /// engine::eye_format_for_display() of the display's format; loop(0) is the left and centre eye's,
  /// loop(1) the right's). Fails when the display is smaller than the profile's scan-out or the eye
  /// buffers do not match.
  static Result<std::unique_ptr<StereoRunLoop>> create(engine::EyeWorkers& eyes,
                                                       const hmd::HmdProfile& profile,
                                                       platform::DisplayBackend& display,
                                                       HeadPoseSource& poses, size_t report_capacity,
                                                       hmd::PresenterOptions presenter_options = {});

  /// Renders and presents one frame. Allocates nothing.
  Status step();

  /// Scene time (seconds) of the next frame: its expected refresh index / the input refresh rate.
  double next_scene_time() const;
  uint64_t frames_presented() const { return reports_.total_added(); }
  const engine::FrameReportLog& reports() const { return reports_; }
  /// The eyes of the last frame, in rendering order.
  std::span<const EyeRender> last_eyes() const {
    return std::span<const EyeRender>(last_eyes_).first(eye_count_);
  }
  /// The presenter's counters (parity slips of frame-sequential output).
  const hmd::PresenterStats& presenter_stats() const { return presenter_->stats(); }
  const hmd::HmdProfile& profile() const { return profile_; }
  /// An eye's image as last rendered (kCentre shares the left eye's).
  const raster::ColorView& eye_color(hmd::Eye eye) const { return eyes_.color(slot(eye)); }

 private:
  StereoRunLoop(engine::EyeWorkers& eyes, const hmd::HmdProfile& profile, platform::DisplayBackend& display,
                HeadPoseSource& poses, size_t report_capacity);
  static int slot(hmd::Eye eye) { return eye == hmd::Eye::kRight ? 1 : 0; }
  /// When the next frame should reach the screen: the first refresh after now.
  double expected_scanout_s(double now_s) const;
  /// Latches eye `index` of this frame's pose and camera into last_eyes_[index]; adds to pose_ms.
  void latch_eye(size_t index, hmd::Eye eye, double scene_time_s, double& pose_ms);

  engine::EyeWorkers& eyes_;
  hmd::HmdProfile profile_;
  hmd::StereoRig rig_;
  DisplayProbe probe_;
  std::unique_ptr<hmd::Presenter> presenter_;
  HeadPoseSource& poses_;
  double refresh_period_s_;
  engine::FrameReportLog reports_;
  std::array<EyeRender, 2> last_eyes_{};
  size_t eye_count_ = 0;
};

}  // namespace gazelight::apps
