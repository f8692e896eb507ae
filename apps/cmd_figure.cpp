// `gazelight figure 3|5|6 --out DIR`: the paper's Figures 3, 5 and 6 as PNG panels, standard GL
// lighting next to view-dependent lighting for the same frame (and a strip of all panels);
// `figure lod` is figure_lod.cpp's.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cmd_figure.hpp"
#include "figure_lod.hpp"
#include "figure_strip.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/frame_stats.hpp"
#include "gazelight/platform/file_output.hpp"
#include "gazelight/platform/image_io.hpp"
#include "scene_lookup.hpp"

namespace gazelight::apps {
namespace {

constexpr int kPanelWidth = 320;
constexpr int kPanelHeight = 240;

struct Panel {
  std::string name;
  double t = 0.0;
  bool view_dependent = true;
  hmd::Camera camera;
};

/// Time in [0, duration) at which the lamp (light 0) is brightest or dimmest for `camera`.
double lamp_extreme_time(engine::FrameLoop& loop, const hmd::Camera& camera, bool brightest) {
  raster::ColorBuffer color(4, 3, raster::PixelFormat::kRgba8888);
  double best_t = 0.0;
  float best = brightest ? -1e9f : 1e9f;
  for (int i = 0; i < 200; ++i) {
    const double t = loop.duration_s() * i / 200.0;
    loop.set_view_dependent(true);
    loop.update(t);
    loop.render_eye(camera, {color.view(), {}}, {0, 0, 4, 3});
    const float intensity = loop.light_intensity(0);
    if (brightest ? intensity > best : intensity < best) best = intensity, best_t = t;
  }
  return best_t;
}

hmd::Camera looking_at(hmd::Camera camera, const glm::vec3& target) {
  camera.orientation = hmd::look_at_orientation(camera.position, target, glm::vec3(0.0f, 1.0f, 0.0f));
  return camera;
}

int write_panels(engine::FrameLoop& loop, const std::vector<Panel>& panels, const std::filesystem::path& dir,
                 const std::string& prefix) {
  raster::ColorBuffer color(kPanelWidth, kPanelHeight, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(kPanelWidth, kPanelHeight);
  FigureStrip strip(kPanelWidth, kPanelHeight, static_cast<int>(panels.size()));
  for (size_t p = 0; p < panels.size(); ++p) {
    const Panel& panel = panels[p];
    loop.set_view_dependent(panel.view_dependent);
    loop.update(panel.t);
    loop.render_eye(panel.camera, {color.view(), depth.view()}, {0, 0, kPanelWidth, kPanelHeight});
    const std::vector<uint8_t> rgba = engine::displayed_rgba(color);
    const std::string path = (dir / (prefix + "_" + panel.name + ".png")).string();
    if (Status s = platform::write_png(path, kPanelWidth, kPanelHeight, rgba); !s.ok()) {
      std::fprintf(stderr, "gazelight figure: %s\n", s.error().message.c_str());
      return kExitFailure;
    }
    std::printf("wrote %s (t = %.2f s, %s, light 0 intensity %.2f, head lamp %.2f)\n", path.c_str(), panel.t,
                panel.view_dependent ? "view-dependent" : "standard GL",
                loop.scene().lighting.lights.empty() ? 0.0f : loop.light_intensity(0),
                loop.head_lamp_intensity());
    strip.put(static_cast<int>(p), rgba);
  }
  const std::string path = (dir / (prefix + ".png")).string();
  if (Status s = strip.write(path); !s.ok()) {
    std::fprintf(stderr, "gazelight figure: %s\n", s.error().message.c_str());
    return kExitFailure;
  }
  std::printf("wrote %s (all panels, left to right)\n", path.c_str());
  return kExitOk;
}

}  // namespace

int run_figure(const FigureOptions& options) {
  const int figure = options.figure == "lod" ? 0 : std::stoi(options.figure);
  const bool helicopter = figure == 3 || figure == 6;
  // The scene by name: in --scenes DIR when given, else where every subcommand finds scene names.
  const std::string name = figure == 0 ? "city" : helicopter ? "helicopter" : "tv-room";
  const Result<std::string> scene = options.scenes_dir.empty()
                                        ? resolve_scene(name)
                                        : resolve_scene(name, {{options.scenes_dir, "--scenes"}});
  if (!scene) {
    std::fprintf(stderr, "gazelight figure: %s\n", scene.error().message.c_str());
    return kExitBadInput;
  }
  if (figure == 0) return write_lod_figures(*scene, options.out_dir);
  Result<std::unique_ptr<engine::FrameLoop>> loaded = engine::FrameLoop::load(*scene);
  if (!loaded.ok()) {
    std::fprintf(stderr, "gazelight figure: %s\n", loaded.error().message.c_str());
    return kExitBadInput;
  }
  engine::FrameLoop& loop = *loaded.value();
  // Removed again, with what was written into it, unless every panel is written.
  Result<platform::OutputDirectory> out_directory = platform::OutputDirectory::create(options.out_dir);
  if (!out_directory) {
    std::fprintf(stderr, "gazelight figure: %s\n", out_directory.error().message.c_str());
    return kExitFailure;
  }
  const hmd::Camera base = loop.scene().camera.camera(static_cast<float>(kPanelWidth) / kPanelHeight);
  std::vector<Panel> panels;
  const std::string prefix = "figure" + options.figure;
  if (figure == 5) {
    panels = {{"standard", 0.0, false, base}, {"negative_light", 0.0, true, base}};
  } else {
    // Aim at the lamp where it faces the viewer, then find when it points away for that camera.
    const double toward = lamp_extreme_time(loop, base, true);
    loop.update(toward);
    const glm::vec3 lamp(loop.light_world_position(0, glm::mat4(1.0f)));
    if (figure == 3) {
      const hmd::Camera at_lamp = looking_at(base, lamp);
      const double away = lamp_extreme_time(loop, at_lamp, false);
      panels = {{"away", away, true, at_lamp},
                {"toward_standard", toward, false, at_lamp},
                {"toward_amplified", toward, true, at_lamp}};
    } else {
      // The building and the helicopter in one view.
      const hmd::Camera wide = looking_at(base, 0.5f * (lamp + glm::vec3(0.0f, 10.0f, 0.0f)));
      panels = {{"standard", toward, false, wide}, {"amplified", toward, true, wide}};
    }
  }
  const int code = write_panels(loop, panels, options.out_dir, prefix);
  if (code == kExitOk) out_directory->keep();
  return code;
}

}  // namespace gazelight::apps
