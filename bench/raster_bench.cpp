// Rasterizer micro-benchmarks at 640×480: triangle setup rate (tiny triangles, at most about one
// pixel each) and fill rate for small (~10 px) and large (~10,000 px) triangles, for the scalar and
// the vector fill paths. Counters: items_per_second is triangles/s for the setup benchmarks and
// filled pixels/s (fragments written) for the fill benchmarks.
// Run pinned to one CPU: taskset -c 1 build/release/bench/raster_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gazelight/raster/rasterizer.hpp"

namespace gazelight::raster {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// Triangles of roughly `area_pixels` each, scattered over the target, wound counter-clockwise in
// NDC (front-facing), with Gouraud colours and varying depth.
std::vector<ClipVertex> make_triangles(int count, double area_pixels, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // A right isosceles triangle of legs L has area L²/2.
  const double leg = std::sqrt(2.0 * area_pixels);
  std::vector<ClipVertex> vertices;
  vertices.reserve(static_cast<size_t>(count) * 3);
  for (int t = 0; t < count; ++t) {
    const double x = unit(rng) * (kWidth - leg);
    const double y = leg + unit(rng) * (kHeight - leg);  // y is the bottom edge, window rows down
    const double angle = unit(rng) * 0.5;                // a little rotation so edges are not axis-aligned
    const double c = std::cos(angle), s = std::sin(angle);
    const double corners[3][2] = {{0, 0}, {leg, 0}, {0, -leg}};
    const float z = static_cast<float>(unit(rng) * 1.6 - 0.8);
    for (const auto& corner : corners) {
      const double wx = x + c * corner[0] - s * corner[1];
      const double wy = y + s * corner[0] + c * corner[1];
      ClipVertex v;
      v.clip = {static_cast<float>(2.0 * wx / kWidth - 1.0), static_cast<float>(1.0 - 2.0 * wy / kHeight), z,
                1.0f};
      v.color = {static_cast<float>(unit(rng)), static_cast<float>(unit(rng)), static_cast<float>(unit(rng)),
                 1.0f};
      vertices.push_back(v);
    }
  }
  return vertices;
}

struct Target {
  ColorBuffer color{kWidth, kHeight, PixelFormat::kXrgb8888};
  DepthBuffer depth{kWidth, kHeight};
  RenderTarget view() { return RenderTarget{color.view(), depth.view()}; }
};

RenderState bench_state(FillPath path, bool depth) {
  RenderState state;
  state.viewport = PixelRect{0, 0, kWidth, kHeight};
  state.cull = CullMode::kBack;
  state.depth_test = depth;
  state.depth_write = depth;
  state.depth_func = DepthFunc::kAlways;  // every fragment passes: measure the fill, not occlusion
  state.fill_path = path;
  return state;
}

// Tiny triangles: setup dominates. items = triangles submitted.
void BM_TriangleSetupTiny(benchmark::State& bench_state_, FillPath path) {
  const std::vector<ClipVertex> vertices = make_triangles(20000, 0.5, 1);
  Target target;
  const RenderState state = bench_state(path, true);
  DrawStats stats;
  for (auto _ : bench_state_) {
    draw_triangles(state, vertices, target.view(), &stats);
    benchmark::ClobberMemory();
  }
  bench_state_.SetItemsProcessed(static_cast<int64_t>(stats.triangles_submitted));
  bench_state_.counters["pixels_per_triangle"] =
      static_cast<double>(stats.fragments_written) / static_cast<double>(stats.triangles_submitted);
}

// Filled pixels per second for triangles of about `area` pixels. items = fragments written.
void BM_Fill(benchmark::State& bench_state_, FillPath path, double area, int count, bool depth) {
  const std::vector<ClipVertex> vertices = make_triangles(count, area, 2);
  Target target;
  const RenderState state = bench_state(path, depth);
  DrawStats stats;
  for (auto _ : bench_state_) {
    draw_triangles(state, vertices, target.view(), &stats);
    benchmark::ClobberMemory();
  }
  bench_state_.SetItemsProcessed(static_cast<int64_t>(stats.fragments_written));
  bench_state_.counters["triangles_per_second"] =
      benchmark::Counter(static_cast<double>(stats.triangles_submitted), benchmark::Counter::kIsRate);
  bench_state_.counters["pixels_per_triangle"] =
      static_cast<double>(stats.fragments_written) / static_cast<double>(stats.triangles_submitted);
}

// Clearing a frame (colour and depth), for scale.
void BM_ClearFrame(benchmark::State& bench_state_) {
  Target target;
  for (auto _ : bench_state_) {
    clear_color(target.view(), Rgba8{0, 0, 0, 255});
    clear_depth(target.view(), 1.0);
    benchmark::ClobberMemory();
  }
  bench_state_.SetItemsProcessed(bench_state_.iterations() * kWidth * kHeight);
}

BENCHMARK_CAPTURE(BM_TriangleSetupTiny, scalar, FillPath::kScalar);
BENCHMARK_CAPTURE(BM_TriangleSetupTiny, vector, FillPath::kVector);
BENCHMARK_CAPTURE(BM_Fill, small_10px_scalar, FillPath::kScalar, 10.0, 20000, true);
BENCHMARK_CAPTURE(BM_Fill, small_10px_vector, FillPath::kVector, 10.0, 20000, true);
BENCHMARK_CAPTURE(BM_Fill, large_10000px_scalar, FillPath::kScalar, 10000.0, 100, true);
BENCHMARK_CAPTURE(BM_Fill, large_10000px_vector, FillPath::kVector, 10000.0, 100, true);
BENCHMARK_CAPTURE(BM_Fill, large_10000px_no_depth_scalar, FillPath::kScalar, 10000.0, 100, false);
BENCHMARK_CAPTURE(BM_Fill, large_10000px_no_depth_vector, FillPath::kVector, 10000.0, 100, false);
BENCHMARK(BM_ClearFrame);

}  // namespace
}  // namespace gazelight::raster
