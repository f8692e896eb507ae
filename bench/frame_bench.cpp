// Full frame time of the view-dependent demo scenes, both eyes side by side: scene-graph update,
// light controllers, per-vertex lighting and rasterization, at the V8 (2×640×480) and 5DT
// (2×800×600) sizes. Run pinned: taskset -c 1 build/release/bench/frame_bench
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine {
namespace {

constexpr const char* kScenes[] = {"helicopter.json", "tv-room.json"};
constexpr float kIpd = 0.064f;

// The scene's frame loop, or null after marking the benchmark skipped with the loader's error.
std::unique_ptr<FrameLoop> load_scene_or_skip(benchmark::State& state, const std::string& scene) {
  Result<std::unique_ptr<FrameLoop>> loaded =
      FrameLoop::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/" + scene);
  if (!loaded.ok()) {
    state.SkipWithError(loaded.error().message.c_str());
    return nullptr;
  }
  return std::move(loaded.value());
}

void BM_Frame(benchmark::State& state) {
  const std::string scene = kScenes[state.range(0)];
  const int width = static_cast<int>(state.range(1));
  const int height = static_cast<int>(state.range(2));
  const std::unique_ptr<FrameLoop> loaded = load_scene_or_skip(state, scene);
  if (loaded == nullptr) return;
  FrameLoop& loop = *loaded;
  raster::ColorBuffer color(2 * width, height, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(2 * width, height);
  const raster::RenderTarget target{color.view(), depth.view()};
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  FrameTimings timings;
  double t = 0.0;
  int64_t frames = 0;
  for (auto _ : state) {
    loop.update(t);
    const hmd::Camera centre = head_camera(loop.head_path().pose(t), loop.scene().camera, aspect);
    const glm::vec3 right = centre.orientation * glm::vec3(1.0f, 0.0f, 0.0f);
    for (int eye = 0; eye < 2; ++eye) {
      hmd::Camera camera = centre;
      camera.position += right * (eye == 0 ? -0.5f * kIpd : 0.5f * kIpd);
      loop.render_eye(camera, target, {eye * width, 0, width, height}, &timings);
    }
    benchmark::DoNotOptimize(color.view());
    t += 1.0 / 60.0;
    if (t > loop.duration_s()) t = 0.0;
    ++frames;
  }
  const double n = static_cast<double>(frames > 0 ? frames : 1);
  state.counters["controllers_ms"] = timings.controllers_ms / n;
  state.counters["lighting_ms"] = timings.lighting_ms / n;
  state.counters["raster_ms"] = timings.raster_ms / n;
  state.SetLabel(scene + " 2x" + std::to_string(width) + "x" + std::to_string(height));
}

BENCHMARK(BM_Frame)
    ->ArgNames({"scene", "w", "h"})
    ->Args({0, 640, 480})
    ->Args({0, 800, 600})
    ->Args({1, 640, 480})
    ->Args({1, 800, 600})
    ->Unit(benchmark::kMillisecond);

// One 640×480 eye (a frame-sequential HMD renders each eye alone): immediate draw calls
// (threads = 0) against tile binning on 1..N render threads. Run the 1-thread cases pinned to one
// CPU (taskset -c 1) for the cache effect, the others on as many CPUs as threads.
void BM_Eye(benchmark::State& state) {
  const std::string scene = kScenes[state.range(0)];
  const int threads = static_cast<int>(state.range(1));
  const std::unique_ptr<FrameLoop> loaded = load_scene_or_skip(state, scene);
  if (loaded == nullptr) return;
  FrameLoop& loop = *loaded;
  loop.set_tile_binning(threads > 0);
  if (threads > 0 && !loop.set_render_threads(threads).ok()) {
    state.SkipWithError("cannot start the render threads");
    return;
  }
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  raster::ColorBuffer color(kWidth, kHeight, raster::PixelFormat::kRgba8888);
  raster::DepthBuffer depth(kWidth, kHeight);
  const raster::RenderTarget target{color.view(), depth.view()};
  FrameTimings timings;
  double t = 0.0;
  int64_t frames = 0;
  for (auto _ : state) {
    loop.update(t);
    const hmd::Camera camera = head_camera(loop.head_path().pose(t), loop.scene().camera, 4.0f / 3.0f);
    loop.render_eye(camera, target, {0, 0, kWidth, kHeight}, &timings);
    benchmark::DoNotOptimize(color.view());
    t += 1.0 / 60.0;
    if (t > loop.duration_s()) t = 0.0;
    ++frames;
  }
  state.counters["raster_ms"] = timings.raster_ms / static_cast<double>(frames > 0 ? frames : 1);
  state.SetLabel(scene + (threads == 0 ? " immediate" : " binned " + std::to_string(threads) + " threads"));
}

BENCHMARK(BM_Eye)
    ->ArgNames({"scene", "threads"})
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace gazelight::engine
