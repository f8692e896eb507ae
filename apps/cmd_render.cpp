// `gazelight render NAME|SCENE.json --out FILE.png`: renders one frame of a scene headless.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cmd_render.hpp"
#include "gazelight/lighting/batch.hpp"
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
  std::error_code ec;
  if (out.has_parent_path()) {
    std::filesystem::create_directories(out.parent_path(), ec);
    if (ec) {
      std::fprintf(stderr, "gazelight render: %s: cannot create directory: %s\n",
                   out.parent_path().string().c_str(), ec.message().c_str());
      return kExitFailure;
    }
  }
  if (Status written =
          platform::write_png(options.out_path, options.width, options.height, displayed_rgba(color));
      !written) {
    std::fprintf(stderr, "gazelight render: %s\n", written.error().message.c_str());
    return kExitFailure;
  }
  const std::string where = std::filesystem::absolute(out, ec).lexically_normal().string();
  std::printf("wrote %s (%dx%d %s; %llu of %llu triangles drawn, %llu fragments)\n",
              ec ? options.out_path.c_str() : where.c_str(), options.width, options.height,
              options.format.c_str(), static_cast<unsigned long long>(stats.triangles_rasterized),
              static_cast<unsigned long long>(stats.triangles_submitted),
              static_cast<unsigned long long>(stats.fragments_written));
  return kExitOk;
}

}  // namespace gazelight::apps
