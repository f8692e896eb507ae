#include "figure_lod.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "exit_codes.hpp"
#include "figure_strip.hpp"
#include "gazelight/engine/foveated_eye.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/platform/file_output.hpp"
#include "gazelight/platform/image_io.hpp"

namespace gazelight::apps {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kTime = 2.0;  // the helicopter over the street, its lamp on the facades

/// A one-pixel white frame just inside `rect` of an RGBA image kWidth wide.
void outline(std::vector<uint8_t>& rgba, const raster::PixelRect& rect) {
  const auto set = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) return;
    std::fill_n(rgba.begin() + (static_cast<std::ptrdiff_t>(y) * kWidth + x) * 4, 4, uint8_t{255});
  };
  for (int x = rect.x; x < rect.x + rect.width; ++x) set(x, rect.y), set(x, rect.y + rect.height - 1);
  for (int y = rect.y; y < rect.y + rect.height; ++y) set(rect.x, y), set(rect.x + rect.width - 1, y);
}

hmd::Camera turned(const hmd::Camera& camera, float degrees) {
  hmd::Camera result = camera;
  result.orientation =
      glm::angleAxis(glm::radians(degrees), glm::vec3(0.0f, 1.0f, 0.0f)) * camera.orientation;
  return result;
}

}  // namespace

int write_lod_figures(const std::string& scene_path, const std::string& out_dir) {
  const auto fail = [](int code, const std::string& message) {
    std::fprintf(stderr, "gazelight figure: %s\n", message.c_str());
    return code;
  };
  Result<std::unique_ptr<engine::FrameLoop>> loaded = engine::FrameLoop::load(scene_path);
  if (!loaded) return fail(kExitBadInput, loaded.error().message);
  engine::FrameLoop& loop = *loaded.value();
  if (!loop.level_of_detail()) return fail(kExitBadInput, scene_path + " has no \"lod\": nothing to show");
  Result<platform::OutputDirectory> directory = platform::OutputDirectory::create(out_dir);
  if (!directory) return fail(kExitFailure, directory.error().message);
  const std::filesystem::path dir(out_dir);

  raster::ColorBuffer color(kWidth, kHeight, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(kWidth, kHeight);
  const raster::RenderTarget target{color.view(), depth.view()};
  const raster::PixelRect viewport{0, 0, kWidth, kHeight};
  const hmd::Camera base = loop.scene().camera.camera(static_cast<float>(kWidth) / kHeight);
  loop.update(kTime);

  // The gaze sweeps from left to right; each object in its level's colour.
  const float sweep_deg[] = {40.0f, 15.0f, -15.0f, -40.0f};
  FigureStrip levels(kWidth, kHeight, 4);
  loop.set_level_colours(true);
  for (int p = 0; p < 4; ++p) {
    loop.render_eye(turned(base, sweep_deg[p]), target, viewport);
    levels.put(p, engine::displayed_rgba(color));
    const engine::LodCounts& counts = loop.last_lod_counts();
    std::printf("levels panel %d (gaze %+.0f deg): objects at level 0/1/2/3: %u/%u/%u/%u\n", p + 1,
                static_cast<double>(-sweep_deg[p]), counts.at_level[0], counts.at_level[1],
                counts.at_level[2], counts.at_level[3]);
  }
  loop.set_level_colours(false);
  const std::string levels_path = (dir / "figure_lod_levels.png").string();
  if (Status s = levels.write(levels_path); !s) return fail(kExitFailure, s.error().message);
  std::printf("wrote %s (levels 0 green, 1 yellow, 2 orange, 3 red, no levels grey; gaze left to right)\n",
              levels_path.c_str());

  // Full resolution, then foveated with its inset outlined.
  FigureStrip foveation(kWidth, kHeight, 2);
  loop.render_eye(base, target, viewport);
  foveation.put(0, engine::displayed_rgba(color));
  Result<std::unique_ptr<engine::FoveatedEye>> foveated = engine::FoveatedEye::create(
      kWidth, kHeight, raster::PixelFormat::kRgba8888, engine::FoveationSettings{});
  if (!foveated) return fail(kExitFailure, foveated.error().message);
  (*foveated)->render(loop, base, target, viewport);
  std::vector<uint8_t> rgba = engine::displayed_rgba(color);
  outline(rgba, (*foveated)->inset());
  foveation.put(1, rgba);
  const std::string foveation_path = (dir / "figure_lod_foveation.png").string();
  if (Status s = foveation.write(foveation_path); !s) return fail(kExitFailure, s.error().message);
  const engine::FoveationSettings& settings = (*foveated)->settings();
  std::printf(
      "wrote %s (full resolution | inset %.0f deg at full resolution, periphery 1/%d, inset outlined)\n",
      foveation_path.c_str(), static_cast<double>(settings.inset_deg), settings.periphery_divisor);
  directory->keep();
  return kExitOk;
}

}  // namespace gazelight::apps
