// Renders the benchmark reference scene (bench/reference_scene.hpp) a given number of times through
// gazelight's scalar or vector path or through Mesa's OSMesa, for counting instructions with
// callgrind, which is repeatable on a loaded machine where timings are not. Each side's frame loop
// (transform, clear, draw; glFinish for Mesa) is the function render_frames(), the one to collect:
//
//   valgrind --tool=callgrind --toggle-collect='*render_frames*' build/release/bench/raster_frames vector 10
//
// (or scalar, or mesa with LP_NUM_THREADS=0)
//
// and divide the instruction count by the frame count. Usage: raster_frames scalar|vector|mesa [FRAMES]
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gazelight/raster/rasterizer.hpp"
#include "reference_scene_gl.hpp"

namespace gazelight::bench {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// One FNV-1a hash of the last frame, so runs of different builds can be checked for equal output.
uint64_t hash_bytes(const uint8_t* bytes, size_t size) {
  uint64_t hash = 14695981039346656037ull;
  for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

struct GazelightFrame {
  explicit GazelightFrame(const ReferenceScene& reference) : scene(reference) {}
  const ReferenceScene& scene;
  raster::ColorBuffer color{kWidth, kHeight, raster::PixelFormat::kXrgb8888};
  raster::DepthBuffer depth{kWidth, kHeight};
  raster::RenderState state;
  std::vector<raster::ClipVertex> vertices;
  raster::DrawStats stats;
};

[[gnu::noinline]] void render_frames(GazelightFrame& frame, int frames) {
  const raster::RenderTarget target{frame.color.view(), frame.depth.view()};
  const glm::mat4 mvp = frame.scene.projection * frame.scene.view;
  for (int f = 0; f < frames; ++f) {
    for (size_t i = 0; i < frame.vertices.size(); ++i) {
      frame.vertices[i].clip = mvp * glm::vec4(frame.scene.positions[i], 1.0f);
      frame.vertices[i].color = frame.scene.colors[i];
    }
    raster::clear_color(target, {20, 20, 30, 255});
    raster::clear_depth(target, 1.0);
    raster::draw_triangles(frame.state, frame.vertices, frame.scene.indices, target, &frame.stats);
  }
}

[[gnu::noinline]] void render_frames(const ReferenceScene& scene, int frames) {
  const auto count = static_cast<GLsizei>(scene.indices.size());
  for (int f = 0; f < frames; ++f) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, scene.indices.data());
    glFinish();
  }
}

int run_gazelight(const ReferenceScene& scene, raster::FillPath path, int frames) {
  GazelightFrame frame(scene);
  frame.state.viewport = {0, 0, kWidth, kHeight};
  frame.state.cull = raster::CullMode::kBack;
  frame.state.fill_path = path;
  frame.vertices.resize(scene.positions.size());
  render_frames(frame, frames);
  const auto per_frame = [&](uint64_t n) { return static_cast<unsigned long long>(n / frames); };
  std::printf(
      "%d frames; per frame: %llu triangles submitted, %llu rasterized, %llu fragments written; "
      "last frame hash %016llx\n",
      frames, per_frame(frame.stats.triangles_submitted), per_frame(frame.stats.triangles_rasterized),
      per_frame(frame.stats.fragments_written),
      static_cast<unsigned long long>(hash_bytes(frame.color.bytes().data(), frame.color.bytes().size())));
  return 0;
}

int run_mesa(const ReferenceScene& scene, int frames) {
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  std::vector<uint8_t> buffer(static_cast<size_t>(kWidth) * kHeight * 4);
  if (context == nullptr || !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    std::fprintf(stderr, "raster_frames: OSMesa context creation failed\n");
    return 1;
  }
  apply_reference_gl_state(scene, kWidth, kHeight);
  // Warm-up outside render_frames(): llvmpipe compiles its shaders on the first draws.
  for (int warm_up = 0; warm_up < 20; ++warm_up) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(scene.indices.size()), GL_UNSIGNED_INT,
                   scene.indices.data());
    glFinish();
  }
  render_frames(scene, frames);
  std::printf("%d Mesa frames\n", frames);
  OSMesaDestroyContext(context);
  return 0;
}

}  // namespace
}  // namespace gazelight::bench

int main(int argc, char** argv) {
  using gazelight::raster::FillPath;
  const std::string side = argc > 1 ? argv[1] : "";
  const int frames = argc > 2 ? std::atoi(argv[2]) : 10;
  if ((side != "scalar" && side != "vector" && side != "mesa") || frames <= 0) {
    std::fprintf(stderr, "usage: raster_frames scalar|vector|mesa [FRAMES > 0]\n");
    return 2;
  }
  const gazelight::bench::ReferenceScene scene = gazelight::bench::make_reference_scene(640, 480);
  if (side == "mesa") return gazelight::bench::run_mesa(scene, frames);
  return gazelight::bench::run_gazelight(scene, side == "scalar" ? FillPath::kScalar : FillPath::kVector,
                                         frames);
}
