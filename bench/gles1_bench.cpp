// The GL ES layer's cost: gazelight-gears' V8 stereo frame (1280x480, three lit gears per eye)
// drawn through libGLESv1_CM into an EGL pbuffer, and the same frame through gazelight's own API
// (lighting::light_vertices, raster::draw_triangles) with the geometry already in its arrays.
// Run pinned: taskset -c 1 build/release/bench/gles1_bench
#include <EGL/egl.h>
#include <GLES/gl.h>
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gazelight/gles1/stereo.h"
#include "gazelight/lighting/batch.hpp"
#include "gazelight/lighting/transform.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gears_frame.hpp"

namespace {

using gazelight::gears::Gear;
using gazelight::gears::gear_model;
using gazelight::gears::kLightPosition;
using gazelight::gears::make_gears;

void BM_GearsThroughGles(benchmark::State& state) {
  gazelight_stereo stereo{};
  if (gazelight_stereo_for_hmd("v8", 1.0f, 60.0f, &stereo) != 0) return state.SkipWithError("no v8 profile");
  EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  eglInitialize(display, nullptr, nullptr);
  const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT,
                           EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  eglChooseConfig(display, wanted, &config, 1, &count);
  const EGLint size[] = {EGL_WIDTH, stereo.frame_width, EGL_HEIGHT, stereo.frame_height, EGL_NONE};
  EGLSurface surface = eglCreatePbufferSurface(display, config, size);
  const EGLint version[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, version);
  if (eglMakeCurrent(display, surface, surface, context) != EGL_TRUE)
    return state.SkipWithError("no context");
  const std::vector<Gear> gears = make_gears();
  gazelight::gears::set_up_gl_state();
  float angle = 0.0f;
  for (auto _ : state) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const gazelight_stereo_eye& eye : stereo.eyes) gazelight::gears::draw_eye(gears, eye, angle);
    glFinish();
    angle += 2.0f;
  }
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglDestroySurface(display, surface);
}
BENCHMARK(BM_GearsThroughGles)->Unit(benchmark::kMillisecond);

void BM_GearsThroughTheNativeApi(benchmark::State& state) {
  namespace lighting = gazelight::lighting;
  namespace raster = gazelight::raster;
  gazelight_stereo stereo{};
  if (gazelight_stereo_for_hmd("v8", 1.0f, 60.0f, &stereo) != 0) return state.SkipWithError("no v8 profile");
  raster::ColorBuffer color(stereo.frame_width, stereo.frame_height, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(stereo.frame_width, stereo.frame_height);
  const raster::RenderTarget target{color.view(), depth.view()};
  const std::vector<Gear> gears = make_gears();
  size_t largest = 0;
  for (const Gear& g : gears) largest = std::max(largest, static_cast<size_t>(g.mesh.count()));
  std::vector<float> x(largest), y(largest), z(largest), nx(largest), ny(largest), nz(largest);
  std::vector<float> r(largest), gr(largest), b(largest), a(largest);
  std::vector<raster::ClipVertex> vertices(largest);
  lighting::PreparedLighting prepared;
  prepared.reserve(1);
  float angle = 0.0f;
  for (auto _ : state) {
    raster::clear_color(target, raster::Rgba8{0, 0, 0, 255});
    raster::clear_depth(target, 1.0);
    for (const gazelight_stereo_eye& eye : stereo.eyes) {
      const glm::mat4 projection = glm::make_mat4(eye.projection);
      const glm::mat4 head_to_eye = glm::make_mat4(eye.head_to_eye);
      lighting::Light light = lighting::Light::gl_default(true);
      light.position = head_to_eye * glm::make_vec4(kLightPosition.data());
      for (const Gear& g : gears) {
        lighting::SurfaceState surface;
        surface.material.front.ambient = surface.material.front.diffuse = glm::make_vec4(g.color.data());
        surface.material.back = surface.material.front;
        if (!prepared.prepare(surface, std::span<const lighting::Light>(&light, 1)))
          return state.SkipWithError("lighting");
        const glm::mat4 modelview = head_to_eye * gear_model(g, angle);
        const glm::mat4 clip = projection * modelview;
        const auto n = static_cast<size_t>(g.mesh.count());
        for (size_t i = 0; i < n; ++i) {
          const glm::vec4 p(g.mesh.positions[3 * i], g.mesh.positions[3 * i + 1], g.mesh.positions[3 * i + 2],
                            1.0f);
          const glm::vec4 e = modelview * p;
          x[i] = e.x, y[i] = e.y, z[i] = e.z;
          nx[i] = g.mesh.normals[3 * i], ny[i] = g.mesh.normals[3 * i + 1], nz[i] = g.mesh.normals[3 * i + 2];
          vertices[i].clip = clip * p;
        }
        const lighting::NormalTransform normals =
            lighting::NormalTransform::from_modelview(modelview, lighting::NormalMode::kNormalize);
        const bool lit = lighting::light_vertices(
            prepared, lighting::Path::kFloat, normals,
            {std::span(x).first(n), std::span(y).first(n), std::span(z).first(n), std::span(nx).first(n),
             std::span(ny).first(n), std::span(nz).first(n)},
            {std::span(r).first(n), std::span(gr).first(n), std::span(b).first(n), std::span(a).first(n)});
        if (!lit) return state.SkipWithError("light_vertices refused the arrays");
        for (size_t i = 0; i < n; ++i) vertices[i].color = glm::vec4(r[i], gr[i], b[i], a[i]);
        raster::RenderState render;
        render.viewport = {eye.viewport[0], 0, eye.viewport[2], eye.viewport[3]};
        render.cull = raster::CullMode::kBack;
        raster::draw_triangles(render, std::span<const raster::ClipVertex>(vertices).first(n), target);
      }
    }
    benchmark::DoNotOptimize(color.bytes().data());
    angle += 2.0f;
  }
}
BENCHMARK(BM_GearsThroughTheNativeApi)->Unit(benchmark::kMillisecond);

}  // namespace
