// Triangle setup (private to raster/): window transform, snapping, culling and the integer edge
// functions of one triangle, ready for the fill loop.
#pragma once

#include <cstdint>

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

/// An attribute's plane over the window: f(ox, oy) = (f0 + dfdy·oy) + dfdx·ox, where (ox, oy) is
/// the pixel centre's offset from the triangle's first vertex, in pixels. The offsets are exact in
/// float (they are integers of subpixels scaled by 2^−8), and the evaluation order is fixed, so
/// every path that evaluates a plane gets the same bits.
struct Plane {
  float f0 = 0.0f;
  float dfdx = 0.0f;
  float dfdy = 0.0f;
};

/// The interpolated quantities: window depth (linear in the window); q = 1/w and every attribute
/// multiplied by q (the perspective-correct value is the attribute plane over the q plane).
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
  kInterpolantCount
};

struct TriangleSetup {
  Edge edges[3];
  Plane planes[kInterpolantCount];
  /// The first vertex, in subpixels: the planes' origin.
  int32_t anchor_x = 0;
  int32_t anchor_y = 0;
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
