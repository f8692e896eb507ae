// Level-of-detail selection per eye over the city's objects (engine/lod_selection.hpp): select()
// (bounding spheres to camera space, eccentricity and size against the bounds with hysteresis) and
// cull_outside_view(), as the frame loop runs them, along the city's head path. Reported per object
// and eye. Run pinned: taskset -c 1 build/release/bench/lod_selection_bench
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <utility>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/engine/head_path.hpp"
#include "gazelight/engine/lod_selection.hpp"

namespace gazelight::engine {
namespace {

void BM_LodSelectionPerEye(benchmark::State& state) {
  Result<std::unique_ptr<FrameLoop>> loaded =
      FrameLoop::load(std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/city.json");
  if (!loaded.ok()) {
    state.SkipWithError(loaded.error().message.c_str());
    return;
  }
  FrameLoop& loop = *loaded.value();
  LodSelector selector(loop.scene());
  const std::span<const glm::mat4> worlds = loop.graph().worlds().first(loop.scene().objects.size());
  // 600 poses along the head path, precomputed so that only the selection is timed.
  std::vector<std::pair<glm::mat4, glm::mat4>> eyes;
  for (int i = 0; i < 600; ++i) {
    const double t = loop.duration_s() * i / 600.0;
    const hmd::Camera camera = head_camera(loop.head_path().pose(t), loop.scene().camera, 4.0f / 3.0f);
    eyes.emplace_back(camera.view_matrix(), camera.projection_matrix());
  }
  loop.update(0.0);
  size_t next = 0;
  for (auto _ : state) {
    const auto& [view, projection] = eyes[next];
    LodCounts counts = selector.select(view, projection[1][1] * 240.0f, worlds);
    selector.cull_outside_view(projection, counts);
    benchmark::DoNotOptimize(counts);
    next = next + 1 < eyes.size() ? next + 1 : 0;
  }
  const auto objects = static_cast<double>(selector.object_count());
  state.counters["objects"] = objects;
  state.counters["ns_per_object"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * objects,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LodSelectionPerEye)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gazelight::engine
