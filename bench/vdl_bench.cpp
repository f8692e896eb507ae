// The per-frame view-dependent controller loops (gaze lights, beam lamps): ns per light per frame
// for 1 … 100,000 lights; and reading a `gazelight vdl-eval` request of 1,000 … 100,000 lights.
// Run pinned: taskset -c 1 build/release/bench/vdl_bench
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gazelight/lighting/view_dependent.hpp"
#include "gazelight/scene/vdl_request.hpp"

namespace gazelight::lighting {
namespace {

struct GazeLightArrays {
  std::vector<GazeLightKind> kind;
  std::vector<float> px, py, pz, dx, dy, dz, gain, dsc_min, factor, intensity;

  explicit GazeLightArrays(size_t count) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coordinate(-50.0f, 50.0f);
    std::uniform_int_distribution<int> pick(0, 2);
    for (size_t i = 0; i < count; ++i) {
      kind.push_back(static_cast<GazeLightKind>(pick(rng)));
      px.push_back(coordinate(rng)), py.push_back(coordinate(rng)), pz.push_back(coordinate(rng));
      const glm::vec3 d =
          glm::normalize(glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng)) + 0.01f);
      dx.push_back(d.x), dy.push_back(d.y), dz.push_back(d.z);
      gain.push_back(1.0f), dsc_min.push_back(kDefaultDscMin);
    }
    factor.resize(count);
    intensity.resize(count);
  }
};

ViewerCamera moving_camera(int frame) {
  ViewerCamera c;
  const float yaw = 0.01f * static_cast<float>(frame);
  c.direction = glm::normalize(glm::vec3(std::sin(yaw), 0.1f, -std::cos(yaw)));
  c.view = glm::lookAt(c.position, c.position + c.direction, glm::vec3(0, 1, 0));
  c.projection = glm::perspective(glm::radians(38.0f), 4.0f / 3.0f, 0.1f, 1000.0f);
  return c;
}

void BM_GazeControllerLoop(benchmark::State& state) {
  GazeLightArrays lights(static_cast<size_t>(state.range(0)));
  const GazeLightsView view{lights.kind, lights.px, lights.py,   lights.pz,     lights.dx,
                            lights.dy,   lights.dz, lights.gain, lights.dsc_min};
  int frame = 0;
  for (auto _ : state) {
    evaluate_gaze_lights(moving_camera(frame++), view, {lights.factor, lights.intensity});
    benchmark::DoNotOptimize(lights.intensity.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["ns_per_light"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_GazeControllerLoop)->Arg(1)->Arg(100)->Arg(10000)->Arg(100000);

BeamLampSet random_beam_lamps(size_t count) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> coordinate(-50.0f, 50.0f);
  BeamLampSet lamps;
  for (size_t i = 0; i < count; ++i) {
    lamps.add({coordinate(rng), coordinate(rng), coordinate(rng)},
              glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng)) + 0.01f, kDefaultBeamDistMin,
              kDefaultBeamDistMax, kDefaultBeamC0, kDefaultBeamC1, kDefaultBeamC2);
  }
  return lamps;
}

void BM_BeamControllerLoop(benchmark::State& state) {
  BeamLampSet lamps = random_beam_lamps(static_cast<size_t>(state.range(0)));
  int frame = 0;
  for (auto _ : state) {
    evaluate_beam_lamps(moving_camera(frame++), lamps.inputs(), lamps.results());
    benchmark::DoNotOptimize(lamps.intensity.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_light"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BeamControllerLoop)->Arg(1)->Arg(100)->Arg(10000)->Arg(100000);

// A request as `gazelight vdl-eval` reads it: point, directional, spot gaze lights and beam lamps
// in turn, coordinates with three decimals (about 128 bytes per light).
std::string vdl_request_text(size_t count) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> milli(-50000, 50000);
  auto coordinates = [&] {
    std::string text = "[";
    for (int i = 0; i < 3; ++i)
      text += (i > 0 ? ", " : "") + std::to_string(milli(rng) / 1000.0).substr(0, 7);
    return text + "]";
  };
  std::string text = R"({"camera": {"position": [0, 1.7, 0], "direction": [0, 0, -1]}, "lights": [)";
  for (size_t i = 0; i < count; ++i) {
    text += i > 0 ? ",\n" : "\n";
    switch (i % 4) {
      case 0:
        text += R"({"kind": "point", "position": )" + coordinates() +
                R"(, "controller": {"type": "gaze", "gain": 1.5}})";
        break;
      case 1:
        text += R"({"kind": "directional", "direction": )" + coordinates() + "}";
        break;
      case 2:
        text += R"({"kind": "spot", "position": )" + coordinates() + R"(, "direction": )" + coordinates() +
                R"(, "controller": {"type": "gaze", "gain": 2, "dsc_min": 0.2}})";
        break;
      default:
        text +=
            R"({"kind": "spot", "position": )" + coordinates() + R"(, "direction": )" + coordinates() +
            R"(, "controller": {"type": "beam", "dist_min": 1, "dist_max": 10, "c0": 5, "c1": 5, "c2": 6}})";
    }
  }
  return text + "]}";
}

void BM_ParseVdlRequest(benchmark::State& state) {
  const std::string text = vdl_request_text(static_cast<size_t>(state.range(0)));
  for (auto _ : state) {
    Result<scene::VdlRequest> request = scene::parse_vdl_request(text, "bench.json");
    if (!request) state.SkipWithError(request.error().message.c_str());
    benchmark::DoNotOptimize(request);
  }
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(text.size()));
  state.counters["ns_per_light"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ParseVdlRequest)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gazelight::lighting
