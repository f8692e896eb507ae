// Draws one triangle through the installed gazelight package; exits 0 when it covered pixels.
#include <gazelight/raster/rasterizer.hpp>

#include <cstdio>

int main() {
  using namespace gazelight::raster;
  ColorBuffer color(32, 32, PixelFormat::kXrgb8888);
  color.clear({0, 0, 0, 255});
  RenderState state;
  state.viewport = {0, 0, 32, 32};
  state.depth_test = false;
  ClipVertex triangle[3];
  triangle[0].clip = {-1.0f, -1.0f, 0.0f, 1.0f};
  triangle[1].clip = {1.0f, -1.0f, 0.0f, 1.0f};
  triangle[2].clip = {0.0f, 1.0f, 0.0f, 1.0f};
  DrawStats stats;
  draw_triangles(state, triangle, RenderTarget{color.view(), {}}, &stats);
  std::printf("consumer: %llu fragments\n", static_cast<unsigned long long>(stats.fragments_written));
  return stats.fragments_written > 400 ? 0 : 1;
}
