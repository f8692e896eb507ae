// gazelight's rasterizer against Mesa's llvmpipe on the same geometry (bench/reference_scene.hpp),
// unlit Gouraud colour with depth test, 640×480. Both sides include transform, clear and readiness
// of the finished frame (glFinish for Mesa).
//
// Mesa at its best, one CPU, both sides pinned to it:
//   MALLOC_TRIM_THRESHOLD_=268435456 LP_NUM_THREADS=0 taskset -c 1 build/release/bench/raster_mesa_bench
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <benchmark/benchmark.h>

#include <vector>

#include "gazelight/raster/rasterizer.hpp"
#include "reference_scene_gl.hpp"

namespace gazelight::bench {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

void BM_GazelightReferenceScene(benchmark::State& state) {
  const ReferenceScene scene = make_reference_scene(kWidth, kHeight);
  raster::ColorBuffer color(kWidth, kHeight, raster::PixelFormat::kXrgb8888);
  raster::DepthBuffer depth(kWidth, kHeight);
  const raster::RenderTarget target{color.view(), depth.view()};
  raster::RenderState render_state;
  render_state.viewport = {0, 0, kWidth, kHeight};
  render_state.cull = raster::CullMode::kBack;
  render_state.fill_path = state.range(0) == 0 ? raster::FillPath::kScalar : raster::FillPath::kVector;
  state.SetLabel(state.range(0) == 0 ? "scalar" : "vector");
  std::vector<raster::ClipVertex> vertices(scene.positions.size());
  const glm::mat4 mvp = scene.projection * scene.view;
  raster::DrawStats stats;
  for (auto _ : state) {
    for (size_t i = 0; i < vertices.size(); ++i) {
      vertices[i].clip = mvp * glm::vec4(scene.positions[i], 1.0f);
      vertices[i].color = scene.colors[i];
    }
    raster::clear_color(target, {20, 20, 30, 255});
    raster::clear_depth(target, 1.0);
    raster::draw_triangles(render_state, vertices, scene.indices, target, &stats);
    benchmark::DoNotOptimize(color.bytes().data());
  }
  state.counters["fragments"] =
      static_cast<double>(stats.fragments_written) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_GazelightReferenceScene)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_MesaReferenceScene(benchmark::State& state) {
  const ReferenceScene scene = make_reference_scene(kWidth, kHeight);
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  std::vector<uint8_t> buffer(static_cast<size_t>(kWidth) * kHeight * 4);
  if (context == nullptr || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    state.SkipWithError("OSMesa context creation failed");
    return;
  }
  apply_reference_gl_state(scene, kWidth, kHeight);
  const auto count = static_cast<GLsizei>(scene.indices.size());
  for (int warm_up = 0; warm_up < 20; ++warm_up) {  // shader compilation happens on first draws
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, scene.indices.data());
    glFinish();
  }
  for (auto _ : state) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, scene.indices.data());
    glFinish();
    benchmark::DoNotOptimize(buffer.data());
  }
  OSMesaDestroyContext(context);
}
BENCHMARK(BM_MesaReferenceScene)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace gazelight::bench
