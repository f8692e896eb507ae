// `gazelight bench [--scene NAME|FILE] [--hmd NAME] [--threads N] [--frames N] [--json FILE]`: the
// frame-latency harness. Warm-up frames, then measured stereo frames of the scene over its head path
// at the HMD's per-eye size, split into pose → controllers → lighting → raster → present, with heap
// allocations per frame; in the same run the same frames through Mesa's fixed-function GL (llvmpipe
// in the calling thread and with N threads, softpipe), in child processes, alternating with
// gazelight round by round (A B A B), and the ratio gazelight/Mesa per row. The Mesa processes run
// gazelight-bench-mesa (bench_mesa_process.hpp), so that this program does not link Mesa.
#include <sched.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_foveation.hpp"
#include "bench_frames.hpp"
#include "bench_latency.hpp"
#include "bench_mesa_process.hpp"
#include "bench_report.hpp"
#include "bench_soak.hpp"
#include "bench_video.hpp"
#include "cmd_bench.hpp"
#include "eye_rendering.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/platform/file_output.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/raster/tile_renderer.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "scene_lookup.hpp"

namespace gazelight::apps {
namespace {

using Clock = std::chrono::steady_clock;

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/// Pins this process (and the children it starts) to the CPUs of a list such as "1" or "0,1".
Status pin_to_cpus(const std::string& list) {
  cpu_set_t set;
  CPU_ZERO(&set);
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string item =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const long cpu = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || cpu < 0 || cpu >= CPU_SETSIZE) {
      return Error{"--cpu " + list + ": \"" + item + "\" is not a CPU number"};
    }
    CPU_SET(static_cast<int>(cpu), &set);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (sched_setaffinity(0, sizeof set, &set) != 0) {
    return Error{"--cpu " + list + ": " + std::strerror(errno)};
  }
  return {};
}

/// gazelight's measured frames for one thread count.
struct GazelightSeries {
  std::unique_ptr<engine::EyeWorkers> workers;
  std::vector<double> pose, controllers, lighting, raster, present, frame;
  uint64_t allocations = 0;
  /// Summed over both eyes and the measured frames.
  raster::DrawStats draws;
  std::array<uint64_t, 4> objects_at_level{};
  uint64_t objects_outside_view = 0;

  void reserve(size_t frames) {
    for (std::vector<double>* v : {&pose, &controllers, &lighting, &raster, &present, &frame})
      v->reserve(frames);
  }
};

/// Frames [first, first + count) through the eye workers into the side-by-side scan-out.
void run_gazelight_frames(GazelightSeries& series, const hmd::HmdProfile& profile,
                          const raster::ColorView& scanout, int first, int count, bool record) {
  engine::EyeWorkers& workers = *series.workers;
  const uint64_t allocations_before = allocations_so_far();
  for (int i = first; i < first + count; ++i) {
    const Clock::time_point start = Clock::now();
    const double t = bench_frame_time(workers.loop(0), i);
    const StereoCameras eyes = bench_eye_cameras(workers.loop(0), t, profile);
    const Clock::time_point posed = Clock::now();
    workers.render(t, eyes.left, eyes.right);
    const Clock::time_point rendered = Clock::now();
    platform::blit(workers.color(0), scanout, 0, 0);
    platform::blit(workers.color(1), scanout, profile.eye_width, 0);
    const Clock::time_point presented = Clock::now();
    if (!record) continue;
    const engine::EyeTimings& left = workers.timings(0);
    const engine::EyeTimings& right = workers.timings(1);
    series.pose.push_back(ms_between(start, posed) + left.update_ms + right.update_ms);
    series.controllers.push_back(left.frame.controllers_ms + right.frame.controllers_ms);
    series.lighting.push_back(left.frame.lighting_ms + right.frame.lighting_ms);
    series.raster.push_back(left.frame.raster_ms + right.frame.raster_ms);
    series.present.push_back(ms_between(rendered, presented));
    series.frame.push_back(ms_between(start, presented));
    for (const engine::EyeTimings* eye : {&left, &right}) {
      series.draws.triangles_submitted += eye->draws.triangles_submitted;
      series.draws.triangles_rasterized += eye->draws.triangles_rasterized;
      series.draws.triangles_culled += eye->draws.triangles_culled;
      series.draws.triangles_degenerate += eye->draws.triangles_degenerate;
      series.draws.triangles_clipped_away += eye->draws.triangles_clipped_away;
      series.draws.triangles_empty += eye->draws.triangles_empty;
      series.draws.fragments_written += eye->draws.fragments_written;
    }
    for (int eye = 0; eye < 2; ++eye) {
      const engine::LodCounts& levels = workers.loop(eye).last_lod_counts(0);
      for (size_t k = 0; k < series.objects_at_level.size(); ++k)
        series.objects_at_level[k] += levels.at_level[k];
      series.objects_outside_view += levels.outside_view;
    }
  }
  if (record) series.allocations += allocations_so_far() - allocations_before;
}

/// One Mesa row: driver and LP_NUM_THREADS (−1: not set), and the gazelight series it is compared with.
struct MesaRow {
  std::string name;
  std::string driver;
  int lp_threads = -1;
  size_t compared_series = 0;
  std::vector<double> frames;
  std::string failure;
};

std::vector<StageRow> stage_rows(const GazelightSeries& s) {
  return {{"pose (head path, scene graph)", percentiles(s.pose)},
          {"controllers", percentiles(s.controllers)},
          {"lighting", percentiles(s.lighting)},
          {"raster", percentiles(s.raster)},
          {"present (side-by-side copy)", percentiles(s.present)},
          {"stereo frame (wall)", percentiles(s.frame)}};
}

/// The latency section's sources: --tracker's, or the scene's head path replayed in real time and the
/// bird emulator.
std::vector<std::string> latency_sources(const BenchOptions& options, const std::string& scene_path) {
  if (!options.trackers.empty()) return options.trackers;
  std::vector<std::string> sources;
  Result<scene::SceneGraphDesc> graph = scene::load_scene_graph(scene_path);
  if (graph.ok() && !graph.value().head_path.empty()) sources.push_back("replay:" + graph.value().head_path);
  sources.emplace_back(kEmulatedBirdSource);
  return sources;
}

}  // namespace

int run_bench(const BenchOptions& options) {
  if (!options.cpus.empty()) {
    if (Status pinned = pin_to_cpus(options.cpus); !pinned.ok()) {
      std::fprintf(stderr, "gazelight bench: %s\n", pinned.error().message.c_str());
      return kExitBadInput;
    }
  }
  Result<std::string> scene = resolve_scene(options.scene);
  if (!scene.ok()) {
    std::fprintf(stderr, "gazelight bench: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  Result<hmd::HmdProfile> profile = hmd::find_profile(options.hmd);
  if (!profile.ok()) {
    std::fprintf(stderr, "gazelight bench: --hmd: %s\n", profile.error().message.c_str());
    return kExitBadInput;
  }
  const hmd::HmdProfile& hmd = profile.value();
  if (options.soak_s > 0.0) {
    SoakRequest request;
    request.scene_path = scene.value();
    request.profile = hmd;
    request.seconds = options.soak_s;
    request.threads = options.threads > 1 ? options.threads : 2;
    request.progress = isatty(fileno(stderr)) != 0;
    Result<SoakResult> soak = run_soak(request);
    if (!soak.ok()) {
      std::fprintf(stderr, "gazelight bench: %s\n", soak.error().message.c_str());
      return kExitBadInput;
    }
    const std::string report = soak_report(request, soak.value());
    std::fwrite(report.data(), 1, report.size(), stdout);
    return kExitOk;
  }

  // The video section first, on its own copy of the scene, and its capture closed before the other
  // sections: no capture thread runs while they are measured. A device that does not open is bad input.
  std::vector<VideoTextureRow> video;
  if (!options.video.empty()) {
    Result<std::unique_ptr<VideoTextureBench>> video_bench =
        VideoTextureBench::open(scene.value(), options.video, hmd, options.threads);
    if (!video_bench.ok()) {
      std::fprintf(stderr, "gazelight bench: --video: %s\n", video_bench.error().message.c_str());
      return kExitBadInput;
    }
    if (isatty(fileno(stderr)) != 0) std::fprintf(stderr, "\rlive video texture: %s", options.video.c_str());
    VideoBenchRequest request;
    request.device = options.video;
    request.warmup_frames = options.warmup;
    request.frames = options.frames;
    video.push_back(video_bench.value()->measure(request));
  }

  const Result<EyeRendering> rendering = eye_rendering_for(hmd, options.foveation);
  if (!rendering) {
    std::fprintf(stderr, "gazelight bench: %s\n", rendering.error().message.c_str());
    return kExitBadInput;
  }
  const std::optional<engine::FoveationSettings>& foveation = rendering->foveation;
  // gazelight with one thread, and with two when asked.
  std::vector<int> thread_counts{1};
  if (options.threads > 1) thread_counts.push_back(options.threads);
  std::vector<GazelightSeries> series(thread_counts.size());
  for (size_t i = 0; i < series.size(); ++i) {
    Result<std::unique_ptr<engine::EyeWorkers>> workers = engine::EyeWorkers::load(
        scene.value(), hmd.eye_width, hmd.eye_height, thread_counts[i], kBenchEyeFormat);
    if (!workers.ok()) {
      std::fprintf(stderr, "gazelight bench: %s\n", workers.error().message.c_str());
      return kExitBadInput;
    }
    series[i].workers = std::move(workers.value());
    for (int eye = 0; eye < 2; ++eye) {
      engine::FrameLoop& loop = series[i].workers->loop(eye);
      if (!options.level_of_detail) loop.set_level_of_detail(false);
      if (options.standard_lighting) loop.set_view_dependent(false);
    }
    if (Status s = apply_eye_rendering(*series[i].workers, *rendering); !s) {
      std::fprintf(stderr, "gazelight bench: --hmd %s: %s\n", options.hmd.c_str(), s.error().message.c_str());
      return kExitBadInput;
    }
    series[i].reserve(static_cast<size_t>(options.frames));
  }
  // The outputs are written after the measurements: refuse a directory or an input now.
  for (const auto& [option, path] : {std::pair<const char*, const std::string&>{"--json", options.json_path},
                                     {"--chart", options.chart_path},
                                     {"--image", options.image_path}}) {
    if (path.empty()) continue;
    if (Result<platform::OutputTarget> target = platform::check_output_path(path); !target) {
      std::fprintf(stderr, "gazelight bench: %s %s\n", option, target.error().message.c_str());
      return kExitBadInput;
    }
  }
  raster::ColorBuffer scanout(2 * hmd.eye_width, hmd.eye_height, raster::PixelFormat::kXrgb8888);
  const raster::ColorView scanout_view = scanout.view();

  std::vector<MesaRow> mesa;
  std::filesystem::path mesa_program;
  if (!options.skip_mesa) {
    mesa.push_back({"Mesa llvmpipe LP_NUM_THREADS=0", "llvmpipe", 0, 0, {}, {}});
    mesa.push_back({"Mesa llvmpipe LP_NUM_THREADS=" + std::to_string(options.threads),
                    "llvmpipe",
                    options.threads,
                    series.size() - 1,
                    {},
                    {}});
    mesa.push_back({"Mesa softpipe", "softpipe", -1, 0, {}, {}});
    if (Result<std::filesystem::path> found = find_mesa_program(); found.ok()) {
      mesa_program = found.value();
    } else {
      for (MesaRow& row : mesa) row.failure = found.error().message;
    }
  }

  const bool progress = isatty(fileno(stderr)) != 0;
  for (GazelightSeries& s : series) run_gazelight_frames(s, hmd, scanout_view, 0, options.warmup, false);
  // Rounds alternate the renderers (A B A B) so that a change in machine load hits all of them.
  const int rounds = std::min(options.rounds, options.frames);
  int first = options.warmup;
  for (int round = 0; round < rounds; ++round) {
    const int count = options.frames / rounds + (round < options.frames % rounds ? 1 : 0);
    for (size_t i = 0; i < series.size(); ++i) {
      if (progress)
        std::fprintf(stderr, "\rround %d/%d: gazelight, %d thread(s)          ", round + 1, rounds,
                     thread_counts[i]);
      run_gazelight_frames(series[i], hmd, scanout_view, first, count, true);
    }
    for (MesaRow& row : mesa) {
      if (!row.failure.empty()) continue;
      if (progress) std::fprintf(stderr, "\rround %d/%d: %s          ", round + 1, rounds, row.name.c_str());
      const MesaProgramRun run{row.name,    row.driver,     row.lp_threads, scene.value(),
                               options.hmd, options.warmup, first,          count};
      Result<std::vector<double>> times = run_mesa_program(mesa_program, run);
      if (!times.ok()) {
        row.failure = times.error().message;
        continue;
      }
      row.frames.insert(row.frames.end(), times.value().begin(), times.value().end());
    }
    first += count;
  }
  std::vector<TrackerLatencyRow> latency;
  if (options.latency || !options.trackers.empty()) {
    // Its own scan-out, so that the last measured frame above stays the one --image writes.
    raster::ColorBuffer latency_scanout(2 * hmd.eye_width, hmd.eye_height, raster::PixelFormat::kXrgb8888);
    for (const std::string& source : latency_sources(options, scene.value())) {
      if (progress) std::fprintf(stderr, "\rtracker latency: %-40s", source.c_str());
      TrackerLatencyRequest request;
      request.source = source;
      request.frames = options.latency_frames;
      latency.push_back(
          measure_tracker_latency(request, *series.back().workers, hmd, latency_scanout.view()));
    }
  }
  std::optional<FoveationCheckRow> foveation_check;
  if (foveation) {
    if (progress) std::fprintf(stderr, "\rfoveation against full resolution%30s", "");
    Result<FoveationCheckRow> checked = check_foveation(
        scene.value(), hmd, *foveation, options.level_of_detail, options.warmup, options.frames);
    if (!checked) {
      std::fprintf(stderr, "gazelight bench: --foveation check: %s\n", checked.error().message.c_str());
      return kExitFailure;
    }
    foveation_check = *checked;
  }
  if (progress) std::fprintf(stderr, "\r%60s\r", "");

  BenchReport report;
  report.scene = std::filesystem::path(scene.value()).filename().string();
  report.hmd = hmd.name;
  report.eye_width = hmd.eye_width;
  report.eye_height = hmd.eye_height;
  report.threads = options.threads;
  report.warmup_frames = options.warmup;
  report.frames = options.frames;
  report.rounds = rounds;
  report.cpus = options.cpus;
  report.allocations_counted = allocation_counting_available();
  report.tracker_latency = latency;
  report.refresh_hz = hmd.input_refresh_hz > 0.0 ? hmd.input_refresh_hz : 60.0;
  report.video = video;
  report.foveation_check = foveation_check;
  {
    const GazelightSeries& one = series.front();  // one thread: the same draws as any other count
    const double frames = std::max<double>(1.0, static_cast<double>(one.frame.size()));
    bool has_levels = false;
    for (const scene::Mesh& mesh : one.workers->loop(0).scene().meshes) has_levels |= !mesh.levels.empty();
    report.work.level_of_detail = !has_levels ? "none" : options.level_of_detail ? "on" : "off";
    if (foveation) report.work.foveation = engine::format_foveation(*foveation);
    report.work.display_in_display = rendering->display_in_display.has_value();
    report.work.objects = static_cast<double>(2 * one.workers->loop(0).scene().objects.size());
    report.work.objects_outside_view = static_cast<double>(one.objects_outside_view) / frames;
    report.work.triangles_submitted = static_cast<double>(one.draws.triangles_submitted) / frames;
    report.work.triangles_rasterized = static_cast<double>(one.draws.triangles_rasterized) / frames;
    report.work.fragments_written = static_cast<double>(one.draws.fragments_written) / frames;
    report.work.triangles_culled = static_cast<double>(one.draws.triangles_culled) / frames;
    report.work.triangles_degenerate = static_cast<double>(one.draws.triangles_degenerate) / frames;
    report.work.triangles_clipped_away = static_cast<double>(one.draws.triangles_clipped_away) / frames;
    report.work.triangles_empty = static_cast<double>(one.draws.triangles_empty) / frames;
    for (size_t k = 0; k < one.objects_at_level.size(); ++k)
      report.work.objects_at_level[k] = static_cast<double>(one.objects_at_level[k]) / frames;
  }
  uint64_t measured_frames = 0;
  for (size_t i = 0; i < series.size(); ++i) {
    report.stage_titles.push_back("gazelight, " + std::to_string(thread_counts[i]) + " thread" +
                                  (thread_counts[i] > 1 ? "s" : "") + " (ms per stereo frame)");
    report.stages.push_back(stage_rows(series[i]));
    report.allocations_total += series[i].allocations;
    measured_frames += series[i].frame.size();
    RendererRow row;
    row.name =
        "gazelight, " + std::to_string(thread_counts[i]) + " thread" + (thread_counts[i] > 1 ? "s" : "");
    row.is_gazelight = true;
    row.ms = percentiles(series[i].frame);
    report.renderers.push_back(row);
  }
  report.allocations_per_frame = measured_frames > 0 ? static_cast<double>(report.allocations_total) /
                                                           static_cast<double>(measured_frames)
                                                     : 0.0;
  for (const MesaRow& m : mesa) {
    RendererRow row;
    row.name = m.name;
    row.failure = m.failure;
    row.ms = percentiles(m.frames);
    row.compared_with = report.renderers[m.compared_series].name;
    const double ours = report.renderers[m.compared_series].ms.p50;
    row.ratio = m.failure.empty() && row.ms.p50 > 0.0 ? ours / row.ms.p50 : 0.0;
    report.renderers.push_back(row);
  }
  std::printf("%s", format_report(report).c_str());
  int code = kExitOk;
  if (!options.json_path.empty()) {
    if (Status written = platform::write_output_text(options.json_path, report_json(report)); !written.ok()) {
      std::fprintf(stderr, "gazelight bench: %s\n", written.error().message.c_str());
      code = kExitFailure;
    }
  }
  if (!options.chart_path.empty()) {
    if (Status written = write_report_chart(report, options.chart_path); !written.ok()) {
      std::fprintf(stderr, "gazelight bench: %s\n", written.error().message.c_str());
      code = kExitFailure;
    }
  }
  if (!options.image_path.empty()) {
    if (Status written = platform::write_png(options.image_path, scanout.width(), scanout.height(),
                                             engine::displayed_rgba(scanout));
        !written.ok()) {
      std::fprintf(stderr, "gazelight bench: %s\n", written.error().message.c_str());
      code = kExitFailure;
    }
  }
  for (const VideoTextureRow& row : report.video) {
    if (!row.failure.empty()) {
      std::fprintf(stderr, "gazelight bench: live video texture not measured: %s\n", row.failure.c_str());
      code = kExitFailure;
    } else if (report.allocations_counted && row.allocations != 0) {
      std::fprintf(stderr,
                   "gazelight bench: the frame loop allocated %llu times in the video frames (must be 0)\n",
                   static_cast<unsigned long long>(row.allocations));
      code = kExitFailure;
    }
  }
  for (const TrackerLatencyRow& row : report.tracker_latency) {
    if (row.failure.empty()) continue;
    std::fprintf(stderr, "gazelight bench: tracker latency not measured: %s\n", row.failure.c_str());
    code = kExitFailure;
  }
  if (report.foveation_check && report.foveation_check->inset_differing != 0) {
    std::fprintf(stderr,
                 "gazelight bench: %llu foveated inset pixels differ from the full-resolution render\n",
                 static_cast<unsigned long long>(report.foveation_check->inset_differing));
    code = kExitFailure;
  }
  if (report.allocations_counted && report.allocations_total != 0) {
    std::fprintf(stderr,
                 "gazelight bench: the frame loop allocated %llu times in measured frames (must be 0)\n",
                 static_cast<unsigned long long>(report.allocations_total));
    code = kExitFailure;
  }
  return code;
}

}  // namespace gazelight::apps
