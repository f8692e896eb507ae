// Triangle setup (private to raster/): window transform, snapping, culling and the integer edge
// functions of one triangle, ready for the fill loop.
#pragma once

#include <cstdint>

#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/vertex.hpp"
#include "vertex_stage.hpp"

namespace gazelight::raster::detail {

/// Where the fill loop may write: viewport ∩ scissor ∩ target, in pixels, half-open.
struct ClipRect {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

/// One edge function E(X, Y) = dx·(Y − Ya) − dy·(X − Xa) in subpixel units, positive inside.
/// `value` is E at the first pixel centre of the bounding box, biased by −1 for edges that are
/// neither bottom nor left, so that a pixel is covered exactly when every biased value is >= 0.
struct Edge {
  int64_t value = 0;
  /// Change of E for one pixel step right (−dy·256) and down (+dx·256).
  int64_t step_x = 0;
  int64_t step_y = 0;
};

/// An interpolant's plane over the window in 32-bit fixed point: its value at the centre of pixel
/// (x, y) is v0 + dx·(x − origin_x) + dy·(y − origin_y), computed modulo 2^32 (uint32_t
/// arithmetic) and read as int32_t. Modular sums do not depend on their order, so stepping across a
/// row, jumping to a block, or evaluating directly all give the same bits on every path. The three
/// coefficients are the exact plane rounded to integers once, at setup; the value is exact at the
/// covered pixels to within ½·(1 + |x − origin_x| + |y − origin_y|) units, and the true value there
/// lies inside int32_t range (each interpolant's scale sees to it), so the wrap never shows.
struct IntPlane {
  uint32_t v0 = 0;
  uint32_t dx = 0;
  uint32_t dy = 0;
};

/// The interpolated quantities and their fixed-point scales (docs/architecture.md, "Pixel
/// arithmetic"):
///   kDepth        window depth z · 2^30, screen-linear (GL's window z), clamped to [0, kDepthMax]
///   kQ            q' · 2^30, where q' = (1/w) / max over the vertices of 1/w, so q' is in (0, 1]
///   kColor*       (c · 255 + ½) · q' · 2^22 for a channel c clamped to [0, 1] at the vertex
///   kSecondary*   the same for the secondary colour
///   kTex*         u · q' · 2^tex_exponent, u the coordinate in texels with 8 fraction bits
///   kFog          the fog factor as a colour channel
/// Perspective-correct values are attribute planes over the q plane (fill.hpp).
enum Interpolant : int {
  kDepth,
  kQ,
  kColorR,
  kColorG,
  kColorB,
  kColorA,
  kSecondaryR,
  kSecondaryG,
  kSecondaryB,
  kTexS,
  kTexT,
  kFog,
  kInterpolantCount
};

/// Scales of the depth and q planes (2^30: the largest power of two whose values and their rounding
/// error stay inside int32_t) and of the colour planes (2^22 per 8-bit step: 255.5 · 2^22 < 2^30).
inline constexpr double kDepthScale = 1073741824.0;
inline constexpr double kQScale = 1073741824.0;
inline constexpr double kColorScale = 4194304.0;
static_assert(kDepthScale == static_cast<double>(kDepthMax));

struct TriangleSetup {
  Edge edges[3];
  IntPlane planes[kInterpolantCount];
  /// The pixel the planes are anchored at (the centre of the box the setup computed, so no covered
  /// pixel is far from it). Tile cuts keep it.
  int origin_x = 0;
  int origin_y = 0;
  /// The depth plane cannot leave [0, kDepthMax] at a covered pixel (every vertex lies further
  /// inside than the plane's rounding bound), so its clamp may be skipped: the same bits either way.
  bool depth_inside = false;
  /// Texel coordinate = (texture plane / q plane) · tex_scale; a power of two (fill.hpp).
  float tex_scale = 1.0f;
  /// First pixel (top-left) and size of the bounding box clipped to the ClipRect.
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

enum class SetupResult { kReady, kCulled, kDegenerate, kEmpty };

/// Sets up triangle (a, b, c) whose clip coordinates all have w > 0 and lie inside the guard band;
/// pa, pb, pc are their projections (project_vertex(), shared by the triangles of a mesh).
SetupResult setup_triangle(const RenderState& state, const ClipRect& rect, const ClipVertex& a,
                           const ClipVertex& b, const ClipVertex& c, const ProjectedVertex& pa,
                           const ProjectedVertex& pb, const ProjectedVertex& pc, TriangleSetup& out);

}  // namespace gazelight::raster::detail
