#include "bench_video.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <utility>
#include <vector>

#include "bench_frames.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/v4l2_device.hpp"

namespace gazelight::apps {
namespace {

double ms_between_ns(uint64_t from_ns, uint64_t to_ns) {
  // Signed: a driver's stamp may lie ahead of the clock (vivid stamps its ideal frame time).
  return static_cast<double>(static_cast<int64_t>(to_ns - from_ns)) / 1e6;
}

/// Sleeps until the next refresh after the previous one; a frame that ran long starts at the
/// refresh after it, as on a display.
void wait_for_refresh(double& next_refresh_s, double period_s) {
  const double now_s = static_cast<double>(platform::monotonic_ns()) / 1e9;
  next_refresh_s += period_s;
  if (next_refresh_s < now_s) next_refresh_s += std::ceil((now_s - next_refresh_s) / period_s) * period_s;
  std::this_thread::sleep_for(std::chrono::duration<double>(next_refresh_s - now_s));
}

/// One paced frame's times, monotonic nanoseconds.
struct VideoFrameTimes {
  uint64_t start = 0, updated = 0, posed = 0, rendered = 0, presented = 0;
  bool new_video_frame = false;
};

}  // namespace

VideoTextureBench::VideoTextureBench(std::unique_ptr<engine::EyeWorkers> workers,
                                     const hmd::HmdProfile& profile)
    : workers_(std::move(workers)),
      profile_(profile),
      scanout_(2 * profile.eye_width, profile.eye_height, raster::PixelFormat::kXrgb8888) {}

Result<std::unique_ptr<VideoTextureBench>> VideoTextureBench::open(const std::string& scene_path,
                                                                   const std::string& device,
                                                                   const hmd::HmdProfile& profile,
                                                                   int threads) {
  Result<std::unique_ptr<engine::EyeWorkers>> workers =
      engine::EyeWorkers::load(scene_path, profile.eye_width, profile.eye_height, threads);
  if (!workers) return workers.error();
  std::unique_ptr<VideoTextureBench> bench(new VideoTextureBench(std::move(workers.value()), profile));
  engine::FrameLoop* const loops[] = {&bench->workers_->loop(0), &bench->workers_->loop(1)};
  Result<std::unique_ptr<RunVideoSources>> sources = RunVideoSources::open(loops, device);
  if (!sources) return sources.error();
  bench->sources_ = std::move(sources.value());
  return bench;
}

VideoTextureRow VideoTextureBench::measure(const VideoBenchRequest& request) {
  VideoTextureRow row;
  row.device = request.device;
  row.render_threads = workers_->threads();
  const engine::VideoTexture& texture = sources_->texture(0);
  const raster::ColorView scanout = scanout_.view();
  const double period_s = 1.0 / (profile_.input_refresh_hz > 0.0 ? profile_.input_refresh_hz : 60.0);

  std::vector<VideoFrameTimes> times(static_cast<size_t>(request.frames));
  std::vector<double> pose, controllers, lighting, raster, present;
  for (std::vector<double>* v : {&pose, &controllers, &lighting, &raster, &present}) v->reserve(times.size());
  std::vector<uint64_t> shown_stamp_ns(times.size());

  // One paced stereo frame as `gazelight run --video` makes it: the newest video frame into the
  // texture first, then both eyes, then the side-by-side present.
  int frame_index = 0;
  double next_refresh_s = static_cast<double>(platform::monotonic_ns()) / 1e9;
  const auto paced_frame = [&](VideoFrameTimes& t) {
    wait_for_refresh(next_refresh_s, period_s);
    t.start = platform::monotonic_ns();
    t.new_video_frame = sources_->update() > 0;
    t.updated = platform::monotonic_ns();
    const double scene_time_s = bench_frame_time(workers_->loop(0), frame_index++);
    const StereoCameras eyes = bench_eye_cameras(workers_->loop(0), scene_time_s, profile_);
    t.posed = platform::monotonic_ns();
    workers_->render(scene_time_s, eyes.left, eyes.right);
    t.rendered = platform::monotonic_ns();
    platform::blit(workers_->color(0), scanout, 0, 0);
    platform::blit(workers_->color(1), scanout, profile_.eye_width, 0);
    t.presented = platform::monotonic_ns();
  };

  // Warm-up: the requested frames and at least kVideoWarmupFrames new video frames (every exchange
  // slot written and sized once); only the video frames have a deadline.
  const uint64_t deadline_ns =
      platform::monotonic_ns() + static_cast<uint64_t>(request.first_frame_timeout_s * 1e9);
  int warm_frames = 0;
  while (warm_frames < request.warmup_frames || texture.frames_shown() < kVideoWarmupFrames) {
    if (texture.frames_shown() < kVideoWarmupFrames && platform::monotonic_ns() > deadline_ns) {
      char why[160];
      std::snprintf(why, sizeof why, "%llu of the %llu video frames warm-up needs within %.1f s",
                    static_cast<unsigned long long>(texture.frames_shown()),
                    static_cast<unsigned long long>(kVideoWarmupFrames), request.first_frame_timeout_s);
      return failed_row(
          row, request.device + ": " + (texture.frames_shown() == 0 ? "no video frame: " : "") + why);
    }
    VideoFrameTimes t;
    paced_frame(t);
    ++warm_frames;
  }

  const AllocationScope allocations;
  for (size_t i = 0; i < times.size(); ++i) {
    VideoFrameTimes& t = times[i];
    paced_frame(t);
    shown_stamp_ns[i] = texture.shown_timestamp_ns();
    const engine::EyeTimings& left = workers_->timings(0);
    const engine::EyeTimings& right = workers_->timings(1);
    pose.push_back(ms_between_ns(t.updated, t.posed) + left.update_ms + right.update_ms);
    controllers.push_back(left.frame.controllers_ms + right.frame.controllers_ms);
    lighting.push_back(left.frame.lighting_ms + right.frame.lighting_ms);
    raster.push_back(left.frame.raster_ms + right.frame.raster_ms);
    present.push_back(ms_between_ns(t.rendered, t.presented));
  }
  row.allocations = allocations.allocations();

  std::vector<double> update, update_new, frame, age_every, age_new;
  for (size_t i = 0; i < times.size(); ++i) {
    const VideoFrameTimes& t = times[i];
    update.push_back(ms_between_ns(t.start, t.updated));
    frame.push_back(ms_between_ns(t.start, t.presented));
    const double age_ms = ms_between_ns(shown_stamp_ns[i], t.presented);
    age_every.push_back(age_ms);
    if (t.new_video_frame) {
      update_new.push_back(update.back());
      age_new.push_back(age_ms);
      ++row.new_frames;
    } else {
      ++row.repeated_frames;
    }
  }
  row.stages = {{"video texture (take + convert)", percentiles(std::move(update))},
                {"pose (head path, scene graph)", percentiles(std::move(pose))},
                {"controllers", percentiles(std::move(controllers))},
                {"lighting", percentiles(std::move(lighting))},
                {"raster", percentiles(std::move(raster))},
                {"present (side-by-side copy)", percentiles(std::move(present))},
                {"stereo frame (wall)", percentiles(std::move(frame))}};
  row.update_new_frames = percentiles(std::move(update_new));
  row.age_every_frame = percentiles(std::move(age_every));
  row.age_new_frames = percentiles(std::move(age_new));

  const platform::CaptureStats stats = sources_->capture(0).stats();
  row.fourcc = platform::fourcc_name(stats.fourcc);
  row.width = stats.width;
  row.height = stats.height;
  row.capture_rate_hz = stats.frame_rate_hz;
  row.captured_frames = stats.frames;
  row.corrupt_frames = stats.corrupt_frames;
  row.faults = stats.faults;
  return row;
}

}  // namespace gazelight::apps
