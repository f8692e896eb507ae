// `gazelight run NAME|SCENE.json [--hmd PROFILE] [--display SPEC] [--tracker SOURCE] [--threads N]
// [--frames N] [--out DIR]`:
// plays a view-dependent scene on an HMD profile's stereo output (each eye with its own camera and a
// late-latched pose), through a display backend (PNG frames by default), and writes the per-frame
// latency report (latency.txt and latency.png).
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cmd_run.hpp"
#include "eye_rendering.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/platform/display.hpp"
#include "gazelight/platform/display_restore.hpp"
#include "gazelight/platform/display_sdl.hpp"
#include "gazelight/platform/file_output.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/raster/pixel_format.hpp"
#include "gazelight/raster/tile_renderer.hpp"
#include "run_latency_chart.hpp"
#include "run_loop.hpp"
#include "run_pose_source.hpp"
#include "run_tracker_source.hpp"
#include "run_video_source.hpp"
#include "run_window_pointer.hpp"
#include "scene_lookup.hpp"

namespace gazelight::apps {

int default_run_threads() {
  const auto most = static_cast<unsigned>(2 * raster::kMaxRenderThreads);
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, most));
}

namespace {

/// Frames a run logs: every frame of a short run, the newest ten minutes at 120 Hz (about 6 MB) of a
/// longer or open-ended one.
size_t report_capacity(const RunOptions& options, bool scripted, double duration_s, double refresh_hz) {
  constexpr size_t kMaxLogged = size_t{10} * 60 * 120;
  size_t frames = kMaxLogged;
  if (options.frames > 0) {
    frames = static_cast<size_t>(options.frames);
  } else if (scripted) {
    frames = static_cast<size_t>(std::ceil(duration_s * refresh_hz)) + 2;
  }
  return std::min(frames, kMaxLogged);
}

std::filesystem::path default_out_dir(const RunOptions& options) {
  return std::filesystem::path("out") / std::filesystem::path(options.scene_path).stem();
}

}  // namespace

int run_scene(const RunOptions& options) {
  // First SIGINT/SIGTERM ends the loop normally, so the display restores its mode and console.
  platform::install_display_signal_handlers(/*graceful=*/true);
  const auto fail = [](int code, const std::string& message) {
    std::fprintf(stderr, "gazelight run: %s\n", message.c_str());
    return code;
  };

  // One loop per eye over one parsed scene (engine/eye_workers.hpp: a loop keeps per-frame scratch,
  // and the eyes may render at once); the left one also gives the head path and the scene camera.
  if (!options.foveation.empty() && options.foveation != "off") {
    if (Result<engine::FoveationSettings> parsed = engine::parse_foveation(options.foveation); !parsed)
      return fail(kExitBadInput, parsed.error().message);
  }
  const Result<std::string> scene_file = resolve_scene(options.scene_path);
  if (!scene_file) return fail(kExitBadInput, scene_file.error().message);
  Result<std::array<std::unique_ptr<engine::FrameLoop>, 2>> loaded = engine::load_eye_loops(*scene_file);
  if (!loaded) return fail(kExitBadInput, loaded.error().message);
  std::array<std::unique_ptr<engine::FrameLoop>, 2> eye_loops = std::move(loaded.value());
  for (std::unique_ptr<engine::FrameLoop>& eye_loop : eye_loops) {
    eye_loop->set_view_dependent(!options.standard_lighting);
    if (!options.level_of_detail) eye_loop->set_level_of_detail(false);
  }
  engine::FrameLoop& frames = *eye_loops[0];
  engine::FrameLoop* const video_loops[] = {eye_loops[0].get(), eye_loops[1].get()};
  Result<std::unique_ptr<RunVideoSources>> video = RunVideoSources::open(video_loops, options.video);
  if (!video) return fail(kExitBadInput, video.error().message);

  Result<hmd::HmdProfile> profile = hmd::find_profile(options.hmd);
  if (!profile) return fail(kExitBadInput, "--hmd '" + options.hmd + "': " + profile.error().message);
  if (!options.stereo.empty()) {
    const std::optional<hmd::StereoMode> mode = hmd::parse_stereo_mode(options.stereo);
    if (!mode) {
      return fail(kExitBadInput,
                  "--stereo '" + options.stereo + "': expected side-by-side, frame-sequential or mono");
    }
    if (profile->display_in_display && *mode != hmd::StereoMode::kSideBySide) {
      return fail(kExitBadInput, "--stereo " + options.stereo + ": HMD '" + profile->name +
                                     "' is display-in-display, which takes side-by-side input only");
    }
    profile->stereo = *mode;
  }
  const Result<EyeRendering> rendering = eye_rendering_for(*profile, options.foveation);
  if (!rendering) return fail(kExitBadInput, rendering.error().message);

  // Mouse-look needs the window opened below; every other source opens now, before the display
  // takes over the screen, so its errors reach a visible terminal.
  const bool mouse_look = options.tracker == "window";
  const std::string display_spec =
      options.display.empty()
          ? "png:" + (options.out_dir.empty() ? default_out_dir(options).string() : options.out_dir)
          : options.display;
  if (mouse_look && !platform::is_window_display_spec(display_spec)) {
    return fail(kExitBadInput,
                "--tracker window is mouse-look in the preview window: it needs --display window");
  }
  std::unique_ptr<hmd::tracking::Tracker> tracker;
  if (!options.tracker.empty() && !mouse_look) {
    OpenedTracker opened = open_tracker_source(options.tracker);
    if (!opened.tracker) return fail(opened.exit_code, opened.error);
    tracker = std::move(opened.tracker);
  }

  const std::filesystem::path out =
      options.out_dir.empty() ? default_out_dir(options) : std::filesystem::path(options.out_dir);
  // Removed again, with what was written into it, unless the run succeeds.
  Result<platform::OutputDirectory> out_directory = platform::OutputDirectory::create(out);
  if (!out_directory) return fail(kExitFailure, out_directory.error().message);

  std::unique_ptr<platform::DisplayBackend> display;
  platform::WindowInput* window_input = nullptr;
  if (platform::is_window_display_spec(display_spec)) {
    Result<platform::OpenedWindow> window =
        platform::open_window_display(display_spec, hmd::display_request(*profile));
    if (!window) return fail(kExitBadInput, window.error().message);
    display = std::move(window->display);
    window_input = window->input;
  } else {
    Result<std::unique_ptr<platform::DisplayBackend>> opened =
        platform::open_display(display_spec, hmd::display_request(*profile));
    if (!opened) return fail(kExitBadInput, opened.error().message);
    display = std::move(opened.value());
  }

  const scene::SceneCamera& lens = frames.scene().camera;
  const hmd::HeadPose scene_pose{lens.position,
                                 hmd::look_at_orientation(lens.position, lens.target, lens.up)};
  std::unique_ptr<WindowPointer> pointer;
  if (mouse_look) {
    pointer = std::make_unique<WindowPointer>(*window_input);
    hmd::tracking::MouseLookConfig look;
    look.position_m = glm::dvec3(scene_pose.position);
    look.start = hmd::tracking::euler_from_orientation(glm::dquat(scene_pose.orientation));
    tracker = std::make_unique<hmd::tracking::MouseLookTracker>(*pointer, look);
  }
  std::unique_ptr<HeadPoseSource> poses;
  if (tracker) {
    poses = std::make_unique<TrackerPoseSource>(*tracker, scene_pose);
  } else {
    poses = std::make_unique<ScriptedPoseSource>(frames.head_path());
  }
  const bool scripted = tracker == nullptr;
  const double duration_s = frames.duration_s();
  hmd::PresenterOptions presenter_options;
  presenter_options.sync_code = options.sync_code;
  Result<std::unique_ptr<engine::EyeWorkers>> workers =
      engine::EyeWorkers::create(std::move(eye_loops), profile->eye_width, profile->eye_height,
                                 options.threads, engine::eye_format_for_display(display->info().format));
  if (!workers)
    return fail(kExitBadInput,
                "--threads " + std::to_string(options.threads) + ": " + workers.error().message);
  if (Status s = apply_eye_rendering(*workers.value(), *rendering); !s) {
    return fail(kExitBadInput, "--hmd " + options.hmd + ": " + s.error().message);
  }
  Result<std::unique_ptr<StereoRunLoop>> created = StereoRunLoop::create(
      *workers.value(), *profile, *display, *poses,
      report_capacity(options, scripted, duration_s, profile->input_refresh_hz), presenter_options);
  if (!created) return fail(kExitBadInput, created.error().message);
  StereoRunLoop& loop = *created.value();

  std::fprintf(stderr, "hmd: %s (%s, %dx%d per eye, IPD %.1f mm)\n%s\n", profile->name.c_str(),
               std::string(hmd::stereo_mode_name(profile->stereo)).c_str(), profile->eye_width,
               profile->eye_height, profile->ipd_m * 1000.0, platform::describe(display->info()).c_str());
  std::fprintf(stderr, "head: %s\n", scripted ? "the scene's scripted head path" : options.tracker.c_str());
  std::fprintf(stderr, "render threads: %d, eyes in %s\n", workers.value()->threads(),
               std::string(raster::pixel_format_name(workers.value()->color(0).format)).c_str());

  const bool show_progress = isatty(fileno(stderr)) != 0;
  const auto finished = [&] {
    if (platform::stop_requested()) return true;
    // --frames N runs exactly N frames (the head path holds its last pose after its end).
    if (options.frames > 0) return loop.frames_presented() >= static_cast<uint64_t>(options.frames);
    if (scripted) return loop.next_scene_time() > duration_s + 1e-9;
    return poses->ended();
  };
  while (!finished()) {
    (*video)->update();  // the newest video frame into its texture, before the eyes render
    if (Status stepped = loop.step(); !stepped) {
      if (show_progress) std::fprintf(stderr, "\n");
      return fail(kExitFailure, stepped.error().message);
    }
    if (show_progress && loop.frames_presented() % 10 == 0) {
      const engine::FrameReport& last = loop.reports()[loop.reports().size() - 1];
      std::fprintf(stderr, "\rframe %llu  t = %.2f s  frame %.2f ms  motion-to-photon %.2f ms   ",
                   static_cast<unsigned long long>(loop.frames_presented()), loop.next_scene_time(),
                   last.total_ms(), last.motion_to_photon_ms);
    }
  }
  if (show_progress) std::fprintf(stderr, "\n");
  if (const std::string problem = poses->problem(); !problem.empty()) {
    std::fprintf(stderr, "gazelight run: %s\n", problem.c_str());
  }
  display.reset();  // restores the video mode and console before the reports are written
  std::fprintf(stderr, "%s", (*video)->summary().c_str());

  const std::vector<engine::FrameReport> reports = loop.reports().ordered();
  std::string summary = engine::frame_report_summary(reports);
  char facts[256];
  std::snprintf(facts, sizeof facts, "frames presented: %llu; frame-sequential parity slips: %llu\n",
                static_cast<unsigned long long>(loop.frames_presented()),
                static_cast<unsigned long long>(loop.presenter_stats().parity_slips));
  summary += facts;
  if (Status written = platform::write_output_text((out / "latency.txt").string(), summary); !written) {
    return fail(kExitFailure, written.error().message);
  }
  const LatencyChart chart = draw_latency_chart(reports);
  if (Status written =
          platform::write_png((out / "latency.png").string(), chart.width, chart.height, chart.rgba);
      !written) {
    return fail(kExitFailure, written.error().message);
  }
  out_directory->keep();
  std::printf("presented %llu frames (%s, %s, %dx%d scan-out, %s lighting) on %s\n%s",
              static_cast<unsigned long long>(loop.frames_presented()), profile->name.c_str(),
              std::string(hmd::stereo_mode_name(profile->stereo)).c_str(), hmd::scanout_width(*profile),
              hmd::scanout_height(*profile), options.standard_lighting ? "standard GL" : "view-dependent",
              display_spec.c_str(), summary.c_str());
  std::printf("reports: %s and %s\n", (out / "latency.txt").string().c_str(),
              (out / "latency.png").string().c_str());
  return kExitOk;
}

}  // namespace gazelight::apps
