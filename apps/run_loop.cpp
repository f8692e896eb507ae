#include "run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/raster/pixel_format.hpp"

namespace gazelight::apps {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

StereoRunLoop::StereoRunLoop(engine::EyeWorkers& eyes, const hmd::HmdProfile& profile,
                             platform::DisplayBackend& display, HeadPoseSource& poses, size_t report_capacity)
    : eyes_(eyes),
      profile_(profile),
      rig_(profile, eyes.loop(0).scene().camera.near_plane, eyes.loop(0).scene().camera.far_plane),
      probe_(display),
      poses_(poses),
      refresh_period_s_(1.0 / (profile.input_refresh_hz > 0.0 ? profile.input_refresh_hz : 60.0)),
      reports_(report_capacity) {}

Result<std::unique_ptr<StereoRunLoop>> StereoRunLoop::create(engine::EyeWorkers& eyes,
                                                             const hmd::HmdProfile& profile,
                                                             platform::DisplayBackend& display,
                                                             HeadPoseSource& poses, size_t report_capacity,
                                                             hmd::PresenterOptions presenter_options) {
  const raster::PixelFormat eye_format = engine::eye_format_for_display(display.info().format);
  for (int eye = 0; eye < 2; ++eye) {
    const raster::ColorView& color = eyes.color(eye);
    if (color.width != profile.eye_width || color.height != profile.eye_height ||
        color.format != eye_format) {
      return Error{"eye buffers of " + std::to_string(color.width) + "x" + std::to_string(color.height) +
                   " " + std::string(raster::pixel_format_name(color.format)) +
                   " do not match the profile's eye (" + std::to_string(profile.eye_width) + "x" +
                   std::to_string(profile.eye_height) + ") in " +
                   std::string(raster::pixel_format_name(eye_format)) + ", the eye format for a " +
                   std::string(raster::pixel_format_name(display.info().format)) + " display"};
    }
  }
  std::unique_ptr<StereoRunLoop> loop(new StereoRunLoop(eyes, profile, display, poses, report_capacity));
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

void StereoRunLoop::latch_eye(size_t index, hmd::Eye eye, double scene_time_s, double& pose_ms) {
  EyeRender& render = last_eyes_[index];
  render.eye = eye;
  const auto pose_start = std::chrono::steady_clock::now();
  render.expected_scanout_s = expected_scanout_s(hmd::tracking::monotonic_seconds());
  render.pose = poses_.latch(scene_time_s, render.expected_scanout_s);
  render.camera = rig_.eye_camera(render.eye, render.pose.head);
  pose_ms += milliseconds_since(pose_start);
}

Status StereoRunLoop::step() {
  const std::span<const hmd::Eye> eyes = presenter_->next_eyes();
  engine::FrameReport report;
  const double scene_time = next_scene_time();
  eye_count_ = std::min(eyes.size(), last_eyes_.size());

  // Both eyes at once when there are threads for it and the frame has two distinct eyes; else one
  // eye after the other, each latched just before it renders (after the previous eye finished).
  const bool together = eye_count_ == 2 && eyes_.threads() > 1 && slot(eyes[0]) != slot(eyes[1]);
  if (together) {
    latch_eye(0, eyes[0], scene_time, report.pose_ms);
    latch_eye(1, eyes[1], scene_time, report.pose_ms);
    const bool left_first = slot(eyes[0]) == 0;
    const hmd::Camera& left = last_eyes_[left_first ? 0 : 1].camera;
    const hmd::Camera& right = last_eyes_[left_first ? 1 : 0].camera;
    eyes_.render(scene_time, left, right);
  }
  std::array<hmd::EyeImage, 2> images{};
  double oldest_sample_s = 0.0;
  for (size_t i = 0; i < eye_count_; ++i) {
    const int eye_slot = slot(eyes[i]);
    if (!together) {
      latch_eye(i, eyes[i], scene_time, report.pose_ms);
      eyes_.render_single(eye_slot, scene_time, last_eyes_[i].camera);
    }
    const EyeRender& render = last_eyes_[i];
    if (i == 0) {
      oldest_sample_s = render.pose.newest_sample_s;
      report.prediction_ms = render.pose.prediction_s * 1e3;
    }
    oldest_sample_s = std::min(oldest_sample_s, render.pose.newest_sample_s);
    const engine::EyeTimings& timings = eyes_.timings(eye_slot);
    report.scene_ms += timings.update_ms;
    report.controllers_ms += timings.frame.controllers_ms;
    report.lighting_ms += timings.frame.lighting_ms;
    report.raster_ms += timings.frame.raster_ms;
    images[i] = hmd::EyeImage{render.eye, eyes_.color(eye_slot)};
  }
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
