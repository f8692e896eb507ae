#include "triangle_setup.hpp"

#include <algorithm>
#include <cmath>

#include "gazelight/raster/fixed_point.hpp"

namespace gazelight::raster::detail {
namespace {

struct SnappedVertex {
  int32_t x = 0;  // 24.8 subpixels, y down
  int32_t y = 0;
  float values[kInterpolantCount] = {};
};

int32_t snap(float window_coordinate) {
  // Scaling by 2^8 is exact in float; lrint rounds to nearest, ties to even (the FPU default, as
  // llvmpipe does) and compiles to one instruction with -fno-math-errno. The clamp only guards
  // against rounding drift beyond the guard band.
  constexpr auto kLimit = static_cast<float>(kMaxCoordinateSubpixels - 1);
  const float scaled = std::clamp(window_coordinate * static_cast<float>(kSubpixelOne), -kLimit, kLimit);
  return static_cast<int32_t>(std::lrint(scaled));
}

// Position, depth, q and texture coordinates of a vertex; colours are set by set_colors().
SnappedVertex project(const RenderState& state, const ClipVertex& v) {
  const float inverse_w = 1.0f / v.clip.w;
  const float half_width = static_cast<float>(state.viewport.width) * 0.5f;
  const float half_height = static_cast<float>(state.viewport.height) * 0.5f;
  const float x_window =
      v.clip.x * inverse_w * half_width + (static_cast<float>(state.viewport.x) + half_width);
  // Window rows run top to bottom: NDC y = +1 is the top of the viewport.
  const float y_window =
      (static_cast<float>(state.viewport.y) + half_height) - v.clip.y * inverse_w * half_height;
  const float z_ndc = v.clip.z * inverse_w;
  const float depth_scale = (state.depth_far - state.depth_near) * 0.5f;
  const float depth_offset = (state.depth_far + state.depth_near) * 0.5f;
  SnappedVertex s;
  s.x = snap(x_window);
  s.y = snap(y_window);
  s.values[kDepth] = std::clamp(z_ndc * depth_scale + depth_offset, 0.0f, 1.0f);
  s.values[kQ] = inverse_w;
  s.values[kTexS] = v.uv.x * inverse_w;
  s.values[kTexT] = v.uv.y * inverse_w;
  return s;
}

void set_colors(SnappedVertex& s, const glm::vec4& color, const glm::vec3& secondary) {
  const float q = s.values[kQ];
  s.values[kColorR] = color.r * q;
  s.values[kColorG] = color.g * q;
  s.values[kColorB] = color.b * q;
  s.values[kColorA] = color.a * q;
  s.values[kSecondaryR] = secondary.r * q;
  s.values[kSecondaryG] = secondary.g * q;
  s.values[kSecondaryB] = secondary.b * q;
}

int64_t cross(const SnappedVertex& a, const SnappedVertex& b, const SnappedVertex& c) {
  return int64_t{b.x - a.x} * (c.y - a.y) - int64_t{c.x - a.x} * (b.y - a.y);
}

// Floor division of a subpixel coordinate minus the pixel-centre offset: the index of the last
// pixel whose centre is <= coordinate.
int last_centre_at_or_before(int32_t coordinate) {
  const int32_t shifted = coordinate - kPixelCentre;
  return shifted >= 0 ? shifted / kSubpixelOne : -((-shifted + kSubpixelOne - 1) / kSubpixelOne);
}

// Edge from a to b, evaluated at subpixel point (px, py).
Edge make_edge(const SnappedVertex& a, const SnappedVertex& b, int64_t px, int64_t py) {
  const int64_t dx = int64_t{b.x} - a.x;
  const int64_t dy = int64_t{b.y} - a.y;
  // Fill rule: "bottom-left" as displayed, which is what Mesa's llvmpipe does for GL's bottom-up
  // window (measured; see rasterizer.hpp). With the vertices ordered clockwise on screen (positive
  // area below), a left edge runs upwards (dy < 0) and a bottom edge is horizontal running left.
  const bool inclusive = dy < 0 || (dy == 0 && dx < 0);
  Edge e;
  e.value = dx * (py - a.y) - dy * (px - a.x) - (inclusive ? 0 : 1);
  e.step_x = -dy * kSubpixelOne;
  e.step_y = dx * kSubpixelOne;
  return e;
}

}  // namespace

SetupResult setup_triangle(const RenderState& state, const ClipRect& rect, const ClipVertex& a,
                           const ClipVertex& b, const ClipVertex& c, TriangleSetup& out) {
  SnappedVertex v0 = project(state, a);
  SnappedVertex v1 = project(state, b);
  SnappedVertex v2 = project(state, c);
  const int64_t area = cross(v0, v1, v2);
  if (area == 0) return SetupResult::kDegenerate;
  // GL's front faces are counter-clockwise with y up, which is a negative area with y down.
  const bool front_facing = area < 0;
  if ((state.cull == CullMode::kBack && !front_facing) || (state.cull == CullMode::kFront && front_facing)) {
    return SetupResult::kCulled;
  }
  // Two-sided lighting: back faces take the back material's colours (chosen by the snapped facing).
  const bool back_colors = state.two_sided && !front_facing;
  set_colors(v0, back_colors ? a.back_color : a.color, back_colors ? a.back_secondary : a.secondary);
  set_colors(v1, back_colors ? b.back_color : b.color, back_colors ? b.back_secondary : b.secondary);
  set_colors(v2, back_colors ? c.back_color : c.color, back_colors ? c.back_secondary : c.secondary);
  if (area < 0) std::swap(v1, v2);  // make the area positive: interior is E > 0 for every edge

  const int32_t min_x = std::min({v0.x, v1.x, v2.x});
  const int32_t max_x = std::max({v0.x, v1.x, v2.x});
  const int32_t min_y = std::min({v0.y, v1.y, v2.y});
  const int32_t max_y = std::max({v0.y, v1.y, v2.y});
  const int first_x = std::max(last_centre_at_or_before(min_x - 1) + 1, rect.x0);
  const int last_x = std::min(last_centre_at_or_before(max_x), rect.x1 - 1);
  const int first_y = std::max(last_centre_at_or_before(min_y - 1) + 1, rect.y0);
  const int last_y = std::min(last_centre_at_or_before(max_y), rect.y1 - 1);
  if (first_x > last_x || first_y > last_y) return SetupResult::kEmpty;

  const int64_t px = int64_t{first_x} * kSubpixelOne + kPixelCentre;
  const int64_t py = int64_t{first_y} * kSubpixelOne + kPixelCentre;
  out.edges[0] = make_edge(v1, v2, px, py);
  out.edges[1] = make_edge(v2, v0, px, py);
  out.edges[2] = make_edge(v0, v1, px, py);

  // Planes through the three vertices, in pixel units relative to vertex 0. Subpixel differences
  // are below 2^24, so the conversions and the 2^-8 scaling are exact.
  constexpr float kToPixels = 1.0f / static_cast<float>(kSubpixelOne);
  const float x1 = static_cast<float>(v1.x - v0.x) * kToPixels;
  const float y1 = static_cast<float>(v1.y - v0.y) * kToPixels;
  const float x2 = static_cast<float>(v2.x - v0.x) * kToPixels;
  const float y2 = static_cast<float>(v2.y - v0.y) * kToPixels;
  const float inverse_determinant =
      1.0f / (static_cast<float>(area < 0 ? -area : area) * (kToPixels * kToPixels));
  auto set_up_planes = [&](int first, int last) {
    for (int i = first; i < last; ++i) {
      const float d1 = v1.values[i] - v0.values[i];
      const float d2 = v2.values[i] - v0.values[i];
      out.planes[i].f0 = v0.values[i];
      out.planes[i].dfdx = (d1 * y2 - d2 * y1) * inverse_determinant;
      out.planes[i].dfdy = (d2 * x1 - d1 * x2) * inverse_determinant;
    }
  };
  // Only the interpolants the state reads (the fill stage's compute_row_base() uses the same sets).
  set_up_planes(kDepth, kColorA + 1);
  if (state.secondary_color) set_up_planes(kSecondaryR, kSecondaryB + 1);
  if (state.texture != nullptr) set_up_planes(kTexS, kTexT + 1);
  out.anchor_x = v0.x;
  out.anchor_y = v0.y;
  out.x = first_x;
  out.y = first_y;
  out.width = last_x - first_x + 1;
  out.height = last_y - first_y + 1;
  return SetupResult::kReady;
}

}  // namespace gazelight::raster::detail
