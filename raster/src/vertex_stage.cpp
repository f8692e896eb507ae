#include "vertex_stage.hpp"

#include <algorithm>
#include <cmath>

#include "gazelight/raster/fixed_point.hpp"

namespace gazelight::raster::detail {
namespace {

int32_t snap(float window_coordinate) {
  // Scaling by 2^8 is exact in float; lrint rounds to nearest, ties to even (the FPU default, as
  // llvmpipe does) and compiles to one instruction with -fno-math-errno. The clamp only guards
  // against rounding drift beyond the guard band.
  constexpr auto kLimit = static_cast<float>(kMaxCoordinateSubpixels - 1);
  const float scaled = std::clamp(window_coordinate * static_cast<float>(kSubpixelOne), -kLimit, kLimit);
  return static_cast<int32_t>(std::lrint(scaled));
}

}  // namespace

ViewportTransform make_viewport_transform(const RenderState& state) {
  ViewportTransform t;
  t.half_width = static_cast<float>(state.viewport.width) * 0.5f;
  t.half_height = static_cast<float>(state.viewport.height) * 0.5f;
  t.centre_x = static_cast<float>(state.viewport.x) + t.half_width;
  t.centre_y = static_cast<float>(state.viewport.y) + t.half_height;
  t.depth_scale = (state.depth_far - state.depth_near) * 0.5f;
  t.depth_offset = (state.depth_far + state.depth_near) * 0.5f;
  return t;
}

ProjectedVertex project_vertex(const ViewportTransform& viewport, const glm::vec4& clip) {
  const float inverse_w = 1.0f / clip.w;
  const float x_window = clip.x * inverse_w * viewport.half_width + viewport.centre_x;
  // Window rows run top to bottom: NDC y = +1 is the top of the viewport.
  const float y_window = viewport.centre_y - clip.y * inverse_w * viewport.half_height;
  const float z_ndc = clip.z * inverse_w;
  ProjectedVertex p;
  p.x = snap(x_window);
  p.y = snap(y_window);
  p.depth = std::clamp(z_ndc * viewport.depth_scale + viewport.depth_offset, 0.0f, 1.0f);
  p.q = inverse_w;
  return p;
}

StagedVertex stage_vertex(const ViewportTransform& viewport, const glm::vec4& clip) {
  StagedVertex staged;
  staged.code = clip_code(clip);
  // Only vertices inside the clip volume are projected: the others reach setup only through the
  // clipper, which makes new vertices.
  staged.projected = staged.code == 0 ? project_vertex(viewport, clip) : ProjectedVertex{0, 0, 0.0f, 0.0f};
  return staged;
}

}  // namespace gazelight::raster::detail
