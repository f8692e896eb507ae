#include "run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gazelight/hmd/tracking/pose.hpp"

namespace gazelight::apps {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

StereoRunLoop::StereoRunLoop(engine::FrameLoop& frames, const hmd::HmdProfile& profile,
                             platform::DisplayBackend& display, HeadPoseSource& poses, size_t report_capacity)
    : frames_(frames),
      profile_(profile),
      rig_(profile, frames.scene().camera.near_plane, frames.scene().camera.far_plane),
      probe_(display),
      poses_(poses),
      refresh_period_s_(1.0 / (profile.input_refresh_hz > 0.0 ? profile.input_refresh_hz : 60.0)),
      reports_(report_capacity) {
  const raster::PixelFormat format = display.info().format;
  for (size_t i = 0; i < color_.size(); ++i) {
    color_[i] = raster::ColorBuffer(profile.eye_width, profile.eye_height, format);
    depth_[i] = raster::DepthBuffer(profile.eye_width, profile.eye_height);
  }
}

Result<std::unique_ptr<StereoRunLoop>> StereoRunLoop::create(engine::FrameLoop& frames,
                                                             const hmd::HmdProfile& profile,
                                                             platform::DisplayBackend& display,
                                                             HeadPoseSource& poses, size_t report_capacity,
                                                             hmd::PresenterOptions presenter_options) {
  std::unique_ptr<StereoRunLoop> loop(new StereoRunLoop(frames, profile, display, poses, report_capacity));
  Result<std::unique_ptr<hmd::Presenter>> presenter =
      hmd::make_presenter(profile, loop->probe_, presenter_options);
  if (!presenter) return presenter.error();
  loop->presenter_ = std::move(presenter.value());
  return loop;
}

double StereoRunLoop::next_scene_time() const {
  const uint64_t refresh = probe_.presented() ? probe_.last().refresh_index + 1 : 0;
  return static_cast<double>(refresh) * refresh_period_s_;
}

double StereoRunLoop::expected_scanout_s(double now_s) const {
  if (!probe_.presented()) return now_s + refresh_period_s_;
  const double last_s = static_cast<double>(probe_.last().time_ns) * 1e-9;
  // Refreshes that pass while this frame is made are missed; it goes out at the first one after now.
  const double refreshes = std::max(1.0, std::ceil((now_s - last_s) / refresh_period_s_));
  return last_s + refreshes * refresh_period_s_;
}

Status StereoRunLoop::step() {
  const std::span<const hmd::Eye> eyes = presenter_->next_eyes();
  engine::FrameReport report;
  engine::FrameTimings timings;
  const double scene_time = next_scene_time();

  const auto scene_start = std::chrono::steady_clock::now();
  frames_.update(scene_time);
  report.scene_ms = milliseconds_since(scene_start);

  std::array<hmd::EyeImage, 2> images{};
  eye_count_ = std::min(eyes.size(), images.size());
  double oldest_sample_s = 0.0;
  for (size_t i = 0; i < eye_count_; ++i) {
    EyeRender& render = last_eyes_[i];
    render.eye = eyes[i];
    // Late latching: this eye's pose is read now, after the previous eye has rendered.
    const auto pose_start = std::chrono::steady_clock::now();
    render.expected_scanout_s = expected_scanout_s(hmd::tracking::monotonic_seconds());
    render.pose = poses_.latch(scene_time, render.expected_scanout_s);
    render.camera = rig_.eye_camera(render.eye, render.pose.head);
    report.pose_ms += milliseconds_since(pose_start);
    if (i == 0) {
      oldest_sample_s = render.pose.newest_sample_s;
      report.prediction_ms = render.pose.prediction_s * 1e3;
    }
    oldest_sample_s = std::min(oldest_sample_s, render.pose.newest_sample_s);

    const size_t target_slot = slot(render.eye);
    const raster::RenderTarget target{color_[target_slot].view(), depth_[target_slot].view()};
    const raster::PixelRect viewport{0, 0, profile_.eye_width, profile_.eye_height};
    frames_.render_eye(render.camera, target, viewport, &timings);
    images[i] = hmd::EyeImage{render.eye, target.color};
  }
  report.controllers_ms = timings.controllers_ms;
  report.lighting_ms = timings.lighting_ms;
  report.raster_ms = timings.raster_ms;
  report.eyes = static_cast<uint32_t>(eye_count_);

  const auto present_start = std::chrono::steady_clock::now();
  if (Status shown = presenter_->present(std::span<const hmd::EyeImage>(images).first(eye_count_)); !shown) {
    return shown;
  }
  report.present_ms = milliseconds_since(present_start);
  report.refresh_index = probe_.last().refresh_index;
  report.motion_to_photon_ms = (static_cast<double>(probe_.last().time_ns) * 1e-9 - oldest_sample_s) * 1e3;
  reports_.add(report);
  return {};
}

}  // namespace gazelight::apps
