// `gazelight run SCENE [--frames N] [--out DIR] [--width W --height H]`: plays a view-dependent scene
// over its scripted head path headless, writing one PNG per frame and a per-frame latency summary.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::apps {
namespace {

struct RunOptions {
  std::string scene_path;
  std::string out_dir;
  int frames = 60;
  int width = 640;
  int height = 480;
  bool standard_lighting = false;
};

int run_scene(const RunOptions& options) {
  Result<std::unique_ptr<engine::FrameLoop>> loaded = engine::FrameLoop::load(options.scene_path);
  if (!loaded.ok()) {
    std::fprintf(stderr, "gazelight run: %s\n", loaded.error().message.c_str());
    return kExitBadInput;
  }
  engine::FrameLoop& loop = *loaded.value();
  loop.set_view_dependent(!options.standard_lighting);
  const std::filesystem::path out =
      options.out_dir.empty()
          ? std::filesystem::path("out") / std::filesystem::path(options.scene_path).stem()
          : std::filesystem::path(options.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "gazelight run: %s: cannot create directory: %s\n", out.string().c_str(),
                 ec.message().c_str());
    return kExitFailure;
  }

  raster::ColorBuffer color(options.width, options.height, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(options.width, options.height);
  const raster::RenderTarget target{color.view(), depth.view()};
  const raster::PixelRect viewport{0, 0, options.width, options.height};
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  const bool show_progress = isatty(fileno(stderr)) != 0;
  std::vector<engine::FrameTimings> timings(static_cast<size_t>(options.frames));
  const double step = loop.duration_s() / options.frames;
  for (int i = 0; i < options.frames; ++i) {
    const double t = step * i;
    loop.update(t);
    const hmd::Camera camera = engine::head_camera(loop.head_path().pose(t), loop.scene().camera, aspect);
    loop.render_eye(camera, target, viewport, &timings[static_cast<size_t>(i)]);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    if (Status written = platform::write_png((out / name).string(), options.width, options.height,
                                             engine::displayed_rgba(color));
        !written.ok()) {
      std::fprintf(stderr, "%sgazelight run: %s\n", show_progress ? "\n" : "",
                   written.error().message.c_str());
      return kExitFailure;
    }
    if (show_progress) {
      std::fprintf(stderr, "\rframe %d/%d  t = %.2f s  %.2f ms", i + 1, options.frames, t,
                   timings[static_cast<size_t>(i)].total_ms());
    }
  }
  if (show_progress) std::fprintf(stderr, "\n");
  const std::string summary = engine::latency_summary(timings);
  const std::string summary_path = (out / "latency.txt").string();
  const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(summary.data()), summary.size());
  if (Status written = platform::write_file_atomically(summary_path, bytes); !written.ok()) {
    std::fprintf(stderr, "gazelight run: %s\n", written.error().message.c_str());
    return kExitFailure;
  }
  std::printf("wrote %d frames (%dx%d, %s lighting) to %s\n%s", options.frames, options.width, options.height,
              options.standard_lighting ? "standard GL" : "view-dependent", out.string().c_str(),
              summary.c_str());
  return kExitOk;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Play a view-dependent scene over its head path to PNG frames");
  run->footer(
      "Frames sample the scene's duration evenly (its scene_graph \"duration\", else its head path's "
      "length).\n"
      "Writes DIR/frame_NNNN.png and DIR/latency.txt (p50/p99/max per stage: controllers, lighting, "
      "raster).\n"
      "Exit codes: 0 ok, 1 could not write the output, 2 bad input.");
  run->add_option("scene", options->scene_path, "Scene file (docs/scene-format.md)")->required();
  run->add_option("--frames", options->frames, "Number of frames")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  run->add_option("--out,-o", options->out_dir, "Output directory (default out/<scene name>)");
  run->add_option("--width", options->width, "Frame width")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  run->add_option("--height", options->height, "Frame height")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  run->add_flag("--standard-lighting", options->standard_lighting,
                "Turn the view-dependent controllers off (plain GL lighting)");
  run->callback([options] { exit_code() = run_scene(*options); });
}

}  // namespace gazelight::apps
