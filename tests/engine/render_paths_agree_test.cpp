// `gazelight render` (the scene renderer) and the engine's frame loop draw a scene through the same
// object path: for scenes using every material and light-model feature, the PNG the command writes
// and the frame loop's image with the same camera must be identical.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "cli_run.hpp"
#include "engine_test_support.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/platform/image_io.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace gazelight::engine::test {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

const std::string kTexture = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/textures/checker.png";

// One colour per vertex of a box (24 vertices), as an inline "vertex_colors" array.
std::string box_vertex_colors() {
  std::string colors = "[";
  for (int i = 0; i < 24; ++i) {
    if (i > 0) colors += ", ";
    colors += "[" + std::to_string((i % 4) / 3.0) + ", " + std::to_string((i / 4) / 5.0) + ", " +
              std::to_string((i % 3) / 2.0) + ", 1]";
  }
  return colors + "]";
}

// Two-sided lighting with a back material (the right grid faces away from the camera), local
// viewer, separate specular on a textured box, colour material from inline vertex colours, an
// alpha-blended and an additive object.
const std::string kTwoSidedScene = R"({
  "version": 1,
  "camera": {"position": [0, 2.2, 5], "target": [0, 0.4, 0], "fov_y_deg": 50, "near": 0.3, "far": 30},
  "background": [0.05, 0.05, 0.08],
  "light_model": {"ambient": [0.15, 0.15, 0.15, 1], "local_viewer": true, "two_side": true,
                  "separate_specular": true},
  "lights": [
    {"position": [0.5, 1, 0.8, 0], "diffuse": [0.9, 0.9, 0.85, 1], "specular": [1, 1, 1, 1]},
    {"position": [-2, 2.5, 1.5, 1], "spot_direction": [0.6, -0.7, -0.3], "spot_cutoff": 40,
     "spot_exponent": 4, "diffuse": [0.9, 0.6, 0.3, 1], "specular": [1, 0.8, 0.5, 1],
     "constant_attenuation": 0.7, "linear_attenuation": 0.1}
  ],
  "objects": [
    {"primitive": {"type": "grid", "size": 3, "segments": 8}, "render": {"cull": "none"},
     "transform": {"translate": [-1.2, 0.2, 0], "rotate_deg": [35, 0, 0]},
     "material": {"diffuse": [0.8, 0.2, 0.2, 1], "specular": [1, 1, 1, 1], "shininess": 30,
                  "back": {"diffuse": [0.1, 0.3, 0.9, 1], "emission": [0.05, 0.05, 0.1, 1]}}},
    {"primitive": {"type": "grid", "size": 2, "segments": 6}, "render": {"cull": "none"},
     "transform": {"translate": [1.4, 1.1, 0.2], "rotate_deg": [-120, 20, 0]},
     "material": {"diffuse": [0.9, 0.9, 0.2, 1], "back": {"diffuse": [0.2, 0.9, 0.3, 1]}}},
    {"primitive": {"type": "box", "size": 0.8}, "transform": {"translate": [0.2, 0.4, 1], "rotate_deg": [0, 30, 0]},
     "texture": {"image": ")" + kTexture +
                                   R"(", "env": "modulate"},
     "material": {"diffuse": [0.9, 0.9, 0.9, 1], "specular": [0.8, 0.8, 0.8, 1], "shininess": 20}},
    {"primitive": {"type": "sphere", "radius": 0.5}, "transform": {"translate": [0.8, 0.5, -0.6]},
     "render": {"blend": "alpha", "depth_write": false},
     "material": {"diffuse": [0.3, 0.8, 0.9, 0.5], "specular": [1, 1, 1, 1], "shininess": 60}},
    {"primitive": {"type": "box", "size": 0.5}, "transform": {"translate": [-1.6, 0.9, 0.9], "rotate_deg": [20, 40, 0]},
     "vertex_colors": )" + box_vertex_colors() +
                                   R"(, "color_material": {"enabled": true, "mode": "diffuse"},
     "material": {"ambient": [0.3, 0.3, 0.3, 1], "specular": [0.5, 0.5, 0.5, 1], "shininess": 10}},
    {"primitive": {"type": "cone", "radius": 0.4, "height": 1}, "transform": {"translate": [-0.3, 0.5, -1.2]},
     "color": [0.6, 0.45, 0.15, 1], "render": {"blend": "additive", "depth_write": false}}
  ]
})";

// The default light model (one side, infinite viewer, single colour) with unlit objects: per-vertex
// colours, a replace-textured grid with clamping, decal over a colour, an alpha-blended gradient.
const std::string kUnlitScene = R"({
  "version": 1,
  "camera": {"position": [0, 1.5, 4], "target": [0, 0.3, 0], "fov_y_deg": 55, "near": 0.3, "far": 30},
  "background": [0.2, 0.2, 0.25],
  "lights": [{"position": [0, 1, 1, 0]}],
  "objects": [
    {"primitive": {"type": "grid", "size": 4, "segments": 4},
     "texture": {"image": ")" + kTexture +
                                R"(", "env": "replace", "wrap": "clamp", "uv_scale": 1.5}},
    {"primitive": {"type": "box", "size": 0.7}, "transform": {"translate": [-0.9, 0.5, 0.3]},
     "color": [1, 0.8, 0.6, 1], "texture": {"image": ")" +
                                kTexture + R"(", "env": "decal", "filter": "nearest"}},
    {"primitive": {"type": "sphere", "radius": 0.6}, "transform": {"translate": [0.8, 0.6, 0]},
     "vertex_colors": {"axis": "y", "from": [1, 0, 0, 0.9], "to": [0, 0, 1, 0.3]},
     "render": {"blend": "alpha", "depth_write": false}},
    {"primitive": {"type": "cylinder", "radius": 0.3, "height": 1}, "transform": {"translate": [0, 0.5, -1]},
     "material": {"diffuse": [0.6, 0.6, 0.6, 1], "emission": [0.1, 0, 0, 1]}}
  ]
})";

// An OBJ file with two MTL materials, one of them textured (map_Kd), beside the two-sided box.
const std::string kObjMaterialsScene = R"({
  "version": 1,
  "camera": {"position": [0, 1.2, 3], "target": [0, 0.4, 0], "fov_y_deg": 50, "near": 0.3, "far": 30},
  "lights": [{"position": [0.3, 1, 0.8, 0], "specular": [1, 1, 1, 1]}],
  "objects": [
    {"mesh": "square.obj", "render": {"cull": "none"}, "transform": {"translate": [-0.5, 0, 0], "scale": 1.2}},
    {"mesh": "square.obj", "transform": {"translate": [0.7, 0.2, 0.3], "rotate_deg": [0, -30, 0]},
     "material": {"diffuse": [0.9, 0.9, 0.9, 1]}}
  ]
})";

// The files kObjMaterialsScene names, written next to it.
void write_obj_files(const std::filesystem::path& dir) {
  std::ofstream(dir / "square.obj") << "mtllib looks.mtl\n"
                                       "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                       "vt 0 0\nvt 2 0\nvt 2 2\nvt 0 2\n"
                                       "usemtl red\nf 1/1 2/2 3/3\n"
                                       "usemtl textured\nf 1/1 3/3 4/4\n";
  std::ofstream(dir / "looks.mtl") << "newmtl red\nKd 0.9 0.1 0.1\nKs 0.6 0.6 0.6\nNs 40\n"
                                      "newmtl textured\nKd 0.8 0.8 1\nmap_Kd checker.png\n";
  std::filesystem::copy_file(kTexture, dir / "checker.png",
                             std::filesystem::copy_options::overwrite_existing);
}

struct NamedScene {
  const char* name;
  const std::string* text;
};

// How ctest lists a case: by its name, not its bytes (which would change with every build).
void PrintTo(const NamedScene& scene, std::ostream* out) {
  *out << scene.name;
}

class RenderPathsAgree : public ::testing::TestWithParam<NamedScene> {};

// The frame loop's image of `scene_path` seen from the scene's camera, binned or immediate, as RGBA
// with alpha 255 (what `gazelight render` writes).
std::vector<uint8_t> frame_loop_image(const std::string& scene_path, bool binned) {
  Result<scene::Scene> scene = scene::load_scene(scene_path);
  EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
  if (!scene.ok()) return {};
  const hmd::Camera camera = scene->camera.camera(static_cast<float>(kWidth) / static_cast<float>(kHeight));
  Result<std::unique_ptr<FrameLoop>> loop =
      FrameLoop::create(std::move(scene.value()), scene::SceneGraphDesc{});
  EXPECT_TRUE(loop.ok()) << (loop.ok() ? "" : loop.error().message);
  if (!loop.ok()) return {};
  loop.value()->set_tile_binning(binned);
  loop.value()->update(0.0);
  EyeTarget eye(kWidth, kHeight);
  loop.value()->render_eye(camera, eye.target(), eye.viewport());
  std::vector<uint8_t> rgba;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const raster::Rgba8 c = eye.color.pixel(x, y);
      rgba.insert(rgba.end(), {c.r, c.g, c.b, 255});
    }
  }
  return rgba;
}

TEST_P(RenderPathsAgree, RenderCommandAndFrameLoopGiveTheSameImage) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("render-paths");
  const std::string scene_path = (dir / "scene.json").string();
  std::ofstream(scene_path) << *GetParam().text;
  write_obj_files(dir);
  const std::string png = (dir / "render.png").string();
  const gazelight::test::CliRun run = gazelight::test::run_shell(
      std::string("'") + GAZELIGHT_EXECUTABLE + "' render '" + scene_path + "' --out '" + png + "' --width " +
          std::to_string(kWidth) + " --height " + std::to_string(kHeight),
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<platform::RgbaImage> rendered = platform::load_image(png);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message;
  ASSERT_EQ(rendered->width, kWidth);
  ASSERT_EQ(rendered->height, kHeight);

  for (const bool binned : {true, false}) {
    const std::vector<uint8_t> looped = frame_loop_image(scene_path, binned);
    ASSERT_EQ(looped.size(), rendered->rgba.size());
    size_t differing = 0;
    size_t first = looped.size();
    for (size_t i = 0; i < looped.size(); ++i) {
      if (looped[i] != rendered->rgba[i]) {
        ++differing;
        first = std::min(first, i);
      }
    }
    EXPECT_EQ(differing, 0u) << (binned ? "binned" : "immediate")
                             << " frame loop: first difference at pixel (" << (first / 4) % kWidth << ", "
                             << (first / 4) / kWidth << ")";
  }
  // The scene draws something besides the background: the comparison is not of two empty frames.
  size_t not_background = 0;
  for (size_t i = 4; i < rendered->rgba.size(); i += 4) {
    if (rendered->rgba[i] != rendered->rgba[0] || rendered->rgba[i + 2] != rendered->rgba[2])
      ++not_background;
  }
  EXPECT_GT(not_background, rendered->rgba.size() / 4 / 5);
}

INSTANTIATE_TEST_SUITE_P(FeatureScenes, RenderPathsAgree,
                         ::testing::Values(NamedScene{"two_sided_local_viewer_separate_specular",
                                                      &kTwoSidedScene},
                                           NamedScene{"unlit_textured_blended", &kUnlitScene},
                                           NamedScene{"obj_with_mtl_materials", &kObjMaterialsScene}),
                         [](const ::testing::TestParamInfo<NamedScene>& scene) { return scene.param.name; });

}  // namespace
}  // namespace gazelight::engine::test
