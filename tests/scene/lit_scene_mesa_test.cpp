// The lit demo scene (scenes/lit-demo.json) rendered by gazelight and by Mesa's fixed-function GL
// (OSMesa) at 640×480, with the same geometry, camera, lights, materials (MTL ones per part) and
// colour material, through both lighting paths: float and fixed point. Each measures one pixel
// beyond 2/255 of 307,200 (by 26) and 77.6 dB PSNR; the limits (8 pixels, 70 dB)
// keep a margin over that, the numbers are printed and a diff image is written.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gazelight/lighting/gl_state.hpp"
#include "gazelight/scene/scene_loader.hpp"
#include "gazelight/scene/scene_renderer.hpp"
#include "image_compare.hpp"
#include "mesa_context.hpp"

namespace gazelight {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

std::vector<uint8_t> render_with_mesa(const scene::Scene& scene) {
  Result<std::unique_ptr<test::MesaContext>> context = test::MesaContext::create(kWidth, kHeight);
  EXPECT_TRUE(context.ok()) << context.error().message;
  if (!context) return {};
  const hmd::Camera camera = scene.camera.camera(static_cast<float>(kWidth) / kHeight);
  glViewport(0, 0, kWidth, kHeight);
  glDisable(GL_DITHER);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_NORMALIZE);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, scene.background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(camera.projection_matrix()));
  glMatrixMode(GL_MODELVIEW);
  const glm::mat4 view = camera.view_matrix();
  glLoadMatrixf(glm::value_ptr(view));
  lighting::load_gl_light_model(scene.lighting.light_model.value_or(lighting::LightModel{}));
  EXPECT_LE(scene.lighting.lights.size(), 8u) << "GL has 8 lights";
  for (size_t i = 0; i < scene.lighting.lights.size(); ++i) {
    // Positions are given with the view matrix current, so GL moves them to eye space.
    lighting::load_gl_light(GL_LIGHT0 + static_cast<GLenum>(i), scene.lighting.lights[i]);
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const scene::SceneObject& object : scene.objects) {
    EXPECT_EQ(object.texture.texture, -1) << "the comparison scene has no textures";
    const scene::Mesh& mesh = scene.meshes[object.mesh];
    glLoadMatrixf(glm::value_ptr(view * object.transform.matrix()));
    if (object.render.cull == raster::CullMode::kNone) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
      glCullFace(object.render.cull == raster::CullMode::kBack ? GL_BACK : GL_FRONT);
    }
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    // One draw per part of a mesh with several MTL materials.
    auto draw = [&](const std::optional<lighting::Material>& material, size_t first_index,
                    size_t index_count) {
      EXPECT_TRUE(material.has_value()) << "the comparison scene lights every object";
      if (!material) return;
      lighting::load_gl_lit_surface(*material, object.color_material, object.vertex_colors, object.color);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count), GL_UNSIGNED_INT,
                     mesh.indices.data() + first_index);
    };
    if (object.parts.empty()) {
      draw(object.material, 0, mesh.indices.size());
    } else {
      for (const scene::ObjectPart& part : object.parts)
        draw(part.material, part.range.first_index, part.range.index_count);
    }
  }
  return (*context)->read_rgba_top_down();
}

struct PathLimits {
  lighting::Path path;
  const char* name;
  int64_t max_beyond_tolerance;  // pixels beyond 2/255
  double min_psnr_db;
};

TEST(LitSceneAgainstMesa, DemoSceneMatchesWithinTolerance) {
  Result<scene::Scene> scene = scene::load_scene(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/lit-demo.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  const std::vector<uint8_t> mesa = render_with_mesa(*scene);
  ASSERT_EQ(mesa.size(), static_cast<size_t>(kWidth) * kHeight * 4);
  for (const PathLimits& limits : {PathLimits{lighting::Path::kFloat, "float", 8, 70.0},
                                   PathLimits{lighting::Path::kFixed, "fixed point", 8, 70.0}}) {
    raster::ColorBuffer color(kWidth, kHeight, raster::PixelFormat::kRgba8888);
    raster::DepthBuffer depth(kWidth, kHeight);
    scene::SceneRenderer renderer(*scene);
    renderer.set_lighting_path(limits.path);
    renderer.render(scene->camera.camera(static_cast<float>(kWidth) / kHeight),
                    raster::RenderTarget{color.view(), depth.view()});
    const std::vector<uint8_t> ours = test::to_rgba(color);
    ASSERT_EQ(mesa.size(), ours.size());
    const test::ImageDifference d = test::compare_rgba(ours, mesa, kWidth, kHeight, 2);
    const int64_t beyond = static_cast<int64_t>(kWidth) * kHeight - d.pixels_within_tolerance;
    std::printf(
        "lit demo, %s lighting, vs Mesa: %.4f%% of pixels within 2/255, %lld pixels differ at all, %lld "
        "beyond "
        "2/255, max difference %d, PSNR %.2f dB\n",
        limits.name, 100.0 * d.fraction_within_tolerance(), static_cast<long long>(d.differing_pixels),
        static_cast<long long>(beyond), d.max_channel_difference, d.psnr_db);
    const std::string diff = test::write_diff_png(
        std::string("lit-demo-vs-mesa-") + (limits.path == lighting::Path::kFixed ? "fixed" : "float"), ours,
        mesa, kWidth, kHeight);
    EXPECT_LE(beyond, limits.max_beyond_tolerance) << limits.name << ", diff image: " << diff;
    EXPECT_GE(d.psnr_db, limits.min_psnr_db) << limits.name << ", diff image: " << diff;
  }
}

}  // namespace
}  // namespace gazelight
