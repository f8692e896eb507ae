// `gazelight render NAME|SCENE.json --out FILE.png`: renders one frame of a scene headless.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cmd_render.hpp"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/platform/file_output.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/pixel_format.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"
#include "scene_lookup.hpp"

namespace gazelight::apps {
namespace {

/// Reads the colour buffer back as 8-bit RGBA, through the buffer's own pixel format (so RGB565's
/// quantisation shows), with alpha 255: a display shows the colour channels only.
std::vector<uint8_t> displayed_rgba(const raster::ColorBuffer& buffer) {
  std::vector<uint8_t> rgba(static_cast<size_t>(buffer.width()) * buffer.height() * 4);
  size_t i = 0;
  for (int y = 0; y < buffer.height(); ++y) {
    for (int x = 0; x < buffer.width(); ++x) {
      const raster::Rgba8 c = buffer.pixel(x, y);
      rgba[i++] = c.r;
      rgba[i++] = c.g;
      rgba[i++] = c.b;
      rgba[i++] = 255;
    }
  }
  return rgba;
}

}  // namespace

int run_render(const RenderOptions& options) {
  const std::optional<raster::PixelFormat> format = raster::parse_pixel_format(options.format);
  if (!format) {
    std::fprintf(stderr, "gazelight render: --format %s: expected rgba8888, xrgb8888 or rgb565\n",
                 options.format.c_str());
    return kExitBadInput;
  }
  const Result<std::string> scene_file = resolve_scene(options.scene_path);
  if (!scene_file) {
    std::fprintf(stderr, "gazelight render: %s\n", scene_file.error().message.c_str());
    return kExitBadInput;
  }
  Result<scene::Scene> scene = scene::load_scene(*scene_file);
  if (!scene) {
    std::fprintf(stderr, "gazelight render: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  // Before rendering: a directory or an input (the scene, its meshes and images) is refused.
  const Result<platform::OutputTarget> target_kind = platform::check_output_path(options.out_path);
  if (!target_kind) {
    std::fprintf(stderr, "gazelight render: --out %s\n", target_kind.error().message.c_str());
    return kExitBadInput;
  }

  raster::ColorBuffer color(options.width, options.height, *format);
  raster::DepthBuffer depth(options.width, options.height);
  const raster::RenderTarget target{color.view(), depth.view()};
  scene::SceneRenderer renderer(*scene);
  renderer.set_lighting_path(options.lighting == "fixed"          ? lighting::Path::kFixed
                             : options.lighting == "float-scalar" ? lighting::Path::kFloatScalar
                                                                  : lighting::Path::kFloat);
  raster::DrawStats stats;
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  renderer.render(scene->camera.camera(aspect), target, &stats);

  const std::filesystem::path out(options.out_path);
  Result<platform::OutputDirectory> directories = platform::create_parent_directories(options.out_path);
  if (!directories) {
    std::fprintf(stderr, "gazelight render: %s\n", directories.error().message.c_str());
    return kExitFailure;
  }
  if (Status written =
          platform::write_png(options.out_path, options.width, options.height, displayed_rgba(color));
      !written) {
    std::fprintf(stderr, "gazelight render: %s\n", written.error().message.c_str());
    return kExitFailure;
  }
  directories->keep();
  std::error_code ec;
  const std::string where = std::filesystem::absolute(out, ec).lexically_normal().string();
  // A PNG written to /dev/stdout or a pipe must not get the summary line appended.
  std::fprintf(*target_kind == platform::OutputTarget::kStream ? stderr : stdout,
               "wrote %s (%dx%d %s; %llu of %llu triangles drawn, %llu fragments)\n",
               ec ? options.out_path.c_str() : where.c_str(), options.width, options.height,
               options.format.c_str(), static_cast<unsigned long long>(stats.triangles_rasterized),
               static_cast<unsigned long long>(stats.triangles_submitted),
               static_cast<unsigned long long>(stats.fragments_written));
  return kExitOk;
}

}  // namespace gazelight::apps
