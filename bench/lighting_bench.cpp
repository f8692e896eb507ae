// Vertices lit per second by the batch API, float (lanes and the scalar reference) and fixed point,
// for 1, 8 and 64 lights.
// The lights cycle through directional, attenuated positional and spot lights; the material is
// specular (shininess 32), the viewer infinite, normals already unit length. Run pinned to one CPU:
//   taskset -c 1 build/release/bench/lighting_bench
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "gazelight/lighting/batch.hpp"

namespace {

using namespace gazelight::lighting;

constexpr size_t kVertices = 4096;

struct Scene {
  PreparedLighting prepared;
  std::vector<float> x, y, z, nx, ny, nz, r, g, b, a, sr, sg, sb;
};

Scene make_scene(int light_count) {
  Scene scene;
  std::mt19937 rng(1u);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  SurfaceState surface;
  surface.material.front.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  surface.material.front.shininess = 32.0f;
  std::vector<Light> lights;
  for (int i = 0; i < light_count; ++i) {
    Light l = Light::gl_default(i == 0);
    l.diffuse = {0.3f, 0.3f, 0.3f, 1.0f};
    l.specular = {0.3f, 0.3f, 0.3f, 1.0f};
    if (i % 3 == 0) {
      l.position = {unit(rng), unit(rng), 1.0f, 0.0f};
    } else {
      l.position = {unit(rng) * 5.0f, unit(rng) * 5.0f, unit(rng) * 5.0f, 1.0f};
      l.linear_attenuation = 0.1f;
      l.quadratic_attenuation = 0.01f;
      if (i % 3 == 2) {
        l.spot_cutoff = 45.0f;
        l.spot_exponent = 8.0f;
        l.spot_direction = -glm::vec3(l.position);
      }
    }
    lights.push_back(l);
  }
  if (!scene.prepared.prepare(surface, lights).ok()) std::abort();
  for (size_t i = 0; i < kVertices; ++i) {
    scene.x.push_back(unit(rng) * 4.0f);
    scene.y.push_back(unit(rng) * 4.0f);
    scene.z.push_back(unit(rng) * 4.0f - 6.0f);
    const glm::vec3 n = glm::normalize(glm::vec3(unit(rng), unit(rng), 1.0f));
    scene.nx.push_back(n.x);
    scene.ny.push_back(n.y);
    scene.nz.push_back(n.z);
  }
  for (auto* channel : {&scene.r, &scene.g, &scene.b, &scene.a, &scene.sr, &scene.sg, &scene.sb}) {
    channel->assign(kVertices, 0.0f);
  }
  return scene;
}

void light_vertices_bench(benchmark::State& state, Path path) {
  Scene scene = make_scene(static_cast<int>(state.range(0)));
  const VertexBatch in{scene.x, scene.y, scene.z, scene.nx, scene.ny, scene.nz};
  const LitBatch out{scene.r, scene.g, scene.b, scene.a, scene.sr, scene.sg, scene.sb};
  const NormalTransform normals;
  for (auto _ : state) {
    const bool ok = light_vertices(scene.prepared, path, normals, in, out);
    benchmark::DoNotOptimize(ok);
    benchmark::ClobberMemory();
  }
  state.counters["vertices/s"] =
      benchmark::Counter(static_cast<double>(kVertices), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LightFloat(benchmark::State& state) {
  light_vertices_bench(state, Path::kFloat);
}
void BM_LightFloatScalar(benchmark::State& state) {
  light_vertices_bench(state, Path::kFloatScalar);
}
void BM_LightFixed(benchmark::State& state) {
  light_vertices_bench(state, Path::kFixed);
}

BENCHMARK(BM_LightFloat)->Arg(1)->Arg(8)->Arg(64);
BENCHMARK(BM_LightFloatScalar)->Arg(1)->Arg(8)->Arg(64);
BENCHMARK(BM_LightFixed)->Arg(1)->Arg(8)->Arg(64);

}  // namespace
