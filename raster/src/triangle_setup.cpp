#include "triangle_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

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

// A value of a plane coefficient in fixed-point units to the modular integer IntPlane holds:
// rounded to nearest (halves away from zero), then reduced modulo 2^32. Non-finite values read 0.
uint32_t to_plane_units(double value) {
  const double rounded = value + (value >= 0.0 ? 0.5 : -0.5);  // truncated below: halves away from 0
  // One conversion instruction where it fits: int64_t on 64-bit CPUs, int32_t on 32-bit ARM (where
  // a 64-bit conversion is a library call). Either way the value modulo 2^32.
  if constexpr (sizeof(void*) == 8) {
    constexpr double kTwoTo62 = 4611686018427387904.0;
    if (rounded > -kTwoTo62 && rounded < kTwoTo62)
      return static_cast<uint32_t>(static_cast<int64_t>(rounded));
  } else {
    constexpr double kTwoTo31 = 2147483648.0;
    if (rounded > -kTwoTo31 && rounded < kTwoTo31)
      return static_cast<uint32_t>(static_cast<int32_t>(rounded));
  }
  if (!std::isfinite(rounded)) return 0;
  constexpr double kTwoTo32 = 4294967296.0;
  double reduced = std::fmod(std::trunc(rounded), kTwoTo32);  // both exact
  if (reduced < 0.0) reduced += kTwoTo32;
  return static_cast<uint32_t>(reduced);
}

// floor(x) for |x| < 2^31 (larger values are returned as they are: any whole number of periods
// will do), without a libm call or a 64-bit conversion.
double floor_of_moderate(double x) {
  if (!(std::fabs(x) < 2147483648.0)) return std::trunc(x);
  const auto truncated = static_cast<double>(static_cast<int32_t>(x));
  return truncated > x ? truncated - 1.0 : truncated;
}

// A colour channel in [0, 1] (NaN reads 0), scaled to 8-bit steps plus the ½ that makes the fill's
// truncation round to nearest.
double color_steps(float channel) {
  const float clamped = channel > 0.0f ? (channel < 1.0f ? channel : 1.0f) : 0.0f;
  return static_cast<double>(clamped) * 255.0 + 0.5;
}

// Texel coordinates of one axis at the three vertices, with 8 fraction bits: whole periods of a
// repeating texture are removed (the triangle's first vertex lands in [0, size)), non-finite
// coordinates read 0, and what is left is held inside ±kMaxTexelCoordinate texels.
void texel_coordinates(float c0, float c1, float c2, int size, TextureWrap wrap, double (&out)[3]) {
  const double scale = static_cast<double>(size);
  const float in[3] = {c0, c1, c2};
  double texels[3];
  for (int i = 0; i < 3; ++i) texels[i] = std::isfinite(in[i]) ? static_cast<double>(in[i]) * scale : 0.0;
  if (wrap == TextureWrap::kRepeat) {
    // Any whole number of periods will do: the floor of the first vertex's, by a cheap truncation.
    const double whole = floor_of_moderate(texels[0] * (1.0 / scale));
    const double periods = whole * scale;
    for (double& t : texels) t -= periods;
  }
  for (int i = 0; i < 3; ++i) {
    out[i] = std::clamp(texels[i], -kMaxTexelCoordinate, kMaxTexelCoordinate) * kTexelFractionOne;
  }
}

// The interpolants' values at the three vertices, in the units of triangle_setup.hpp (before each
// plane's power-of-two scale). Only the entries the state reads are filled.
struct VertexValues {
  double v[kInterpolantCount][3];
};

void vertex_values(const RenderState& state, const ClipVertex* const (&v)[3],
                   const ProjectedVertex* const (&p)[3], bool back_colors, VertexValues& out) {
  const double inverse_q_max = 1.0 / static_cast<double>(std::max({p[0]->q, p[1]->q, p[2]->q}));
  double q[3];
  for (int i = 0; i < 3; ++i) {
    q[i] = std::min(static_cast<double>(p[i]->q) * inverse_q_max, 1.0);
    out.v[kDepth][i] = p[i]->depth;
    out.v[kQ][i] = q[i];
    const glm::vec4& color = back_colors ? v[i]->back_color : v[i]->color;
    for (int c = 0; c < 4; ++c) out.v[kColorR + c][i] = color_steps(color[c]) * q[i];
    if (state.secondary_color) {
      const glm::vec3& secondary = back_colors ? v[i]->back_secondary : v[i]->secondary;
      for (int c = 0; c < 3; ++c) out.v[kSecondaryR + c][i] = color_steps(secondary[c]) * q[i];
    }
    if (state.fog) out.v[kFog][i] = color_steps(v[i]->fog) * q[i];
  }
  if (state.texture != nullptr) {
    const Texture& texture = *state.texture;
    const int width = texture.empty() ? 1 : texture.width();
    const int height = texture.empty() ? 1 : texture.height();
    double s[3];
    double t[3];
    texel_coordinates(v[0]->uv.x, v[1]->uv.x, v[2]->uv.x, width, state.sampler.wrap_s, s);
    texel_coordinates(v[0]->uv.y, v[1]->uv.y, v[2]->uv.y, height, state.sampler.wrap_t, t);
    for (int i = 0; i < 3; ++i) {
      out.v[kTexS][i] = s[i] * q[i];
      out.v[kTexT][i] = t[i] * q[i];
    }
  }
}

// The exponent e of the texture planes' scale 2^e: the largest that keeps every vertex value
// inside ±2^30 (at most 30, where a plane over q' · 2^30 is the coordinate itself).
int texture_exponent(const VertexValues& values) {
  double largest = 0.0;
  for (int i : {kTexS, kTexT}) {
    for (double v : values.v[i]) largest = std::max(largest, std::fabs(v));
  }
  if (!(largest > 0.0)) return 30;
  // frexp()'s exponent (largest < 2^exponent) from the bits: largest is a normal double here.
  uint64_t bits = 0;
  std::memcpy(&bits, &largest, sizeof(bits));
  const int exponent = static_cast<int>((bits >> 52) & 0x7FF) - 1022;
  return std::clamp(30 - exponent, 0, 30);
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
  const ClipVertex* const vertices[3] = {&a, area < 0 ? &c : &b, area < 0 ? &b : &c};
  const ProjectedVertex* const projected[3] = {&p0, &p1, &p2};
  VertexValues values;
  vertex_values(state, vertices, projected, back_colors, values);

  // Planes through the three vertices, in pixel units relative to vertex 0, in double: subpixel
  // differences are below 2^24 and their products below 2^48, so positions and the determinant are
  // exact. The origin pixel is the box's centre, which bounds the distance to any covered pixel.
  const double x1 = static_cast<double>(p1.x - p0.x) / kSubpixelOne;
  const double y1 = static_cast<double>(p1.y - p0.y) / kSubpixelOne;
  const double x2 = static_cast<double>(p2.x - p0.x) / kSubpixelOne;
  const double y2 = static_cast<double>(p2.y - p0.y) / kSubpixelOne;
  const double inverse_determinant = 1.0 / (x1 * y2 - x2 * y1);
  out.origin_x = first_x + (last_x - first_x) / 2;
  out.origin_y = first_y + (last_y - first_y) / 2;
  const double origin_dx =
      static_cast<double>(out.origin_x * kSubpixelOne + kPixelCentre - p0.x) / kSubpixelOne;
  const double origin_dy =
      static_cast<double>(out.origin_y * kSubpixelOne + kPixelCentre - p0.y) / kSubpixelOne;
  // The gradient is (d1, d2) times the inverse of the position matrix; its factors, times each
  // group's scale, are computed once per group rather than once per plane.
  auto set_up_planes = [&](int first, int last, double scale) {
    const double k = inverse_determinant * scale;
    const double x_from_d1 = y2 * k;
    const double x_from_d2 = -y1 * k;
    const double y_from_d1 = -x2 * k;
    const double y_from_d2 = x1 * k;
    for (int i = first; i < last; ++i) {
      const double f0 = values.v[i][0];
      const double d1 = values.v[i][1] - f0;
      const double d2 = values.v[i][2] - f0;
      const double dfdx = d1 * x_from_d1 + d2 * x_from_d2;
      const double dfdy = d1 * y_from_d1 + d2 * y_from_d2;
      out.planes[i].v0 = to_plane_units(f0 * scale + dfdx * origin_dx + dfdy * origin_dy);
      out.planes[i].dx = to_plane_units(dfdx);
      out.planes[i].dy = to_plane_units(dfdy);
    }
  };
  if (state.polygon_offset) {
    // GL's polygon offset (section 3.5.5 of GL ES 1.1): the same shift for the whole triangle.
    const double d1 = values.v[kDepth][1] - values.v[kDepth][0];
    const double d2 = values.v[kDepth][2] - values.v[kDepth][0];
    const double slope_x = std::fabs((d1 * y2 - d2 * y1) * inverse_determinant);
    const double slope_y = std::fabs((d2 * x1 - d1 * x2) * inverse_determinant);
    const double shift = state.polygon_offset_factor * std::max(slope_x, slope_y) +
                         state.polygon_offset_units * kPolygonOffsetUnit;
    // A shift of a whole depth range or more clamps every pixel to a depth plane anyway; the bound
    // keeps the shifted plane inside int32_t (depth 2 would be 2^31).
    const double bounded = std::isfinite(shift) ? std::clamp(shift, -1.0, 0.999) : 0.0;
    for (double& depth : values.v[kDepth]) depth += bounded;
  }
  // Covered pixels lie inside the triangle, where depth is between the vertices' values; the plane
  // adds at most ½ · (1 + |dx| + |dy|) for a pixel (dx, dy) from the origin, and a unit of slack
  // covers the double-precision evaluation.
  const int farthest = (last_x - first_x) / 2 + 1 + (last_y - first_y) / 2 + 1;  // |dx| + |dy| bound
  const double depth_margin = 2.0 + 0.5 * farthest;
  const double depth_low =
      std::min({values.v[kDepth][0], values.v[kDepth][1], values.v[kDepth][2]}) * kDepthScale;
  const double depth_high =
      std::max({values.v[kDepth][0], values.v[kDepth][1], values.v[kDepth][2]}) * kDepthScale;
  // Steep planes (slivers) are left to the clamp: there the double-precision coefficients and the
  // origin's value, far outside the range, may round by more than the slack.
  const double depth_d1 = values.v[kDepth][1] - values.v[kDepth][0];
  const double depth_d2 = values.v[kDepth][2] - values.v[kDepth][0];
  const double depth_slope = (std::fabs(depth_d1) * (std::fabs(x2) + std::fabs(y2)) +
                              std::fabs(depth_d2) * (std::fabs(x1) + std::fabs(y1))) *
                             std::fabs(inverse_determinant) * kDepthScale;
  constexpr double kMaxUnclampedSlope = 68719476736.0;  // 2^36 units per pixel
  out.depth_inside = depth_low >= depth_margin && depth_high <= kDepthScale - depth_margin &&
                     depth_slope < kMaxUnclampedSlope;
  // Only the interpolants the state reads (the fill stage reads the same sets).
  set_up_planes(kDepth, kDepth + 1, kDepthScale);
  set_up_planes(kQ, kQ + 1, kQScale);
  set_up_planes(kColorR, kColorA + 1, kColorScale);
  if (state.secondary_color) set_up_planes(kSecondaryR, kSecondaryB + 1, kColorScale);
  if (state.fog) set_up_planes(kFog, kFog + 1, kColorScale);
  if (state.texture != nullptr) {
    const int exponent = texture_exponent(values);
    set_up_planes(kTexS, kTexT + 1, static_cast<double>(uint64_t{1} << exponent));
    out.tex_scale = static_cast<float>(uint32_t{1} << (30 - exponent));
  }
  out.x = first_x;
  out.y = first_y;
  out.width = last_x - first_x + 1;
  out.height = last_y - first_y + 1;
  return SetupResult::kReady;
}

}  // namespace gazelight::raster::detail
