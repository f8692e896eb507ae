#include "triangle_setup.hpp"

#include <algorithm>

#include "gazelight/raster/fixed_point.hpp"

namespace gazelight::raster::detail {
namespace {

int64_t cross(const ProjectedVertex& a, const ProjectedVertex& b, const ProjectedVertex& c) {
  return int64_t{b.x - a.x} * (c.y - a.y) - int64_t{c.x - a.x} * (b.y - a.y);
}

// Floor division of a subpixel coordinate minus the pixel-centre offset: the index of the last
// pixel whose centre is <= coordinate.
int last_centre_at_or_before(int32_t coordinate) {
  const int32_t shifted = coordinate - kPixelCentre;
  return shifted >= 0 ? shifted / kSubpixelOne : -((-shifted + kSubpixelOne - 1) / kSubpixelOne);
}

// Edge from a to b, evaluated at subpixel point (px, py).
Edge make_edge(const ProjectedVertex& a, const ProjectedVertex& b, int64_t px, int64_t py) {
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

// A vertex's interpolated quantities: depth and q from its projection, colours and texture
// coordinates multiplied by q. Only the entries the state reads are filled.
void vertex_values(const RenderState& state, const ClipVertex& v, const ProjectedVertex& p, bool back_colors,
                   float (&values)[kInterpolantCount]) {
  const float q = p.q;
  values[kDepth] = p.depth;
  values[kQ] = q;
  const glm::vec4& color = back_colors ? v.back_color : v.color;
  values[kColorR] = color.r * q;
  values[kColorG] = color.g * q;
  values[kColorB] = color.b * q;
  values[kColorA] = color.a * q;
  if (state.secondary_color) {
    const glm::vec3& secondary = back_colors ? v.back_secondary : v.secondary;
    values[kSecondaryR] = secondary.r * q;
    values[kSecondaryG] = secondary.g * q;
    values[kSecondaryB] = secondary.b * q;
  }
  if (state.texture != nullptr) {
    values[kTexS] = v.uv.x * q;
    values[kTexT] = v.uv.y * q;
  }
}

}  // namespace

SetupResult setup_triangle(const RenderState& state, const ClipRect& rect, const ClipVertex& a,
                           const ClipVertex& b, const ClipVertex& c, const ProjectedVertex& pa,
                           const ProjectedVertex& pb, const ProjectedVertex& pc, TriangleSetup& out) {
  const int64_t area = cross(pa, pb, pc);
  if (area == 0) return SetupResult::kDegenerate;
  // GL's front faces are counter-clockwise with y up, which is a negative area with y down.
  const bool front_facing = area < 0;
  if ((state.cull == CullMode::kBack && !front_facing) || (state.cull == CullMode::kFront && front_facing)) {
    return SetupResult::kCulled;
  }
  // Make the area positive (interior is E > 0 for every edge) by swapping the last two vertices.
  const ProjectedVertex& p0 = pa;
  const ProjectedVertex& p1 = area < 0 ? pc : pb;
  const ProjectedVertex& p2 = area < 0 ? pb : pc;

  const int32_t min_x = std::min({p0.x, p1.x, p2.x});
  const int32_t max_x = std::max({p0.x, p1.x, p2.x});
  const int32_t min_y = std::min({p0.y, p1.y, p2.y});
  const int32_t max_y = std::max({p0.y, p1.y, p2.y});
  const int first_x = std::max(last_centre_at_or_before(min_x - 1) + 1, rect.x0);
  const int last_x = std::min(last_centre_at_or_before(max_x), rect.x1 - 1);
  const int first_y = std::max(last_centre_at_or_before(min_y - 1) + 1, rect.y0);
  const int last_y = std::min(last_centre_at_or_before(max_y), rect.y1 - 1);
  if (first_x > last_x || first_y > last_y) return SetupResult::kEmpty;

  const int64_t px = int64_t{first_x} * kSubpixelOne + kPixelCentre;
  const int64_t py = int64_t{first_y} * kSubpixelOne + kPixelCentre;
  out.edges[0] = make_edge(p1, p2, px, py);
  out.edges[1] = make_edge(p2, p0, px, py);
  out.edges[2] = make_edge(p0, p1, px, py);

  // Two-sided lighting: back faces take the back material's colours (chosen by the snapped facing).
  const bool back_colors = state.two_sided && !front_facing;
  float values0[kInterpolantCount];
  float values1[kInterpolantCount];
  float values2[kInterpolantCount];
  vertex_values(state, a, pa, back_colors, values0);
  vertex_values(state, area < 0 ? c : b, p1, back_colors, values1);
  vertex_values(state, area < 0 ? b : c, p2, back_colors, values2);

  // Planes through the three vertices, in pixel units relative to vertex 0. Subpixel differences
  // are below 2^24, so the conversions and the 2^-8 scaling are exact.
  constexpr float kToPixels = 1.0f / static_cast<float>(kSubpixelOne);
  const float x1 = static_cast<float>(p1.x - p0.x) * kToPixels;
  const float y1 = static_cast<float>(p1.y - p0.y) * kToPixels;
  const float x2 = static_cast<float>(p2.x - p0.x) * kToPixels;
  const float y2 = static_cast<float>(p2.y - p0.y) * kToPixels;
  const float inverse_determinant =
      1.0f / (static_cast<float>(area < 0 ? -area : area) * (kToPixels * kToPixels));
  auto set_up_planes = [&](int first, int last) {
    for (int i = first; i < last; ++i) {
      const float d1 = values1[i] - values0[i];
      const float d2 = values2[i] - values0[i];
      out.planes[i].f0 = values0[i];
      out.planes[i].dfdx = (d1 * y2 - d2 * y1) * inverse_determinant;
      out.planes[i].dfdy = (d2 * x1 - d1 * x2) * inverse_determinant;
    }
  };
  // Only the interpolants the state reads (the fill stage's compute_row_base() uses the same sets).
  set_up_planes(kDepth, kColorA + 1);
  if (state.secondary_color) set_up_planes(kSecondaryR, kSecondaryB + 1);
  if (state.texture != nullptr) set_up_planes(kTexS, kTexT + 1);
  out.anchor_x = p0.x;
  out.anchor_y = p0.y;
  out.x = first_x;
  out.y = first_y;
  out.width = last_x - first_x + 1;
  out.height = last_y - first_y + 1;
  return SetupResult::kReady;
}

}  // namespace gazelight::raster::detail
