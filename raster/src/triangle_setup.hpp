// Triangle setup (private to raster/): window transform, snapping, culling and the integer edge
// functions of one triangle, ready for the fill loop.
#pragma once

#include <cstdint>

#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/vertex.hpp"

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
  /// 1 when the bias was applied (the unbiased value is value + bias).
  int64_t bias = 0;
};

/// Per-vertex values the fill loop interpolates, with the perspective weight q = 1/w.
struct SetupVertex {
  float depth = 0.0f;  // window depth in [0, 1]
  float q = 1.0f;
  glm::vec4 color{1.0f};
  glm::vec3 secondary{0.0f};
  glm::vec2 uv{0.0f};
};

struct TriangleSetup {
  /// Edges opposite vertex 0, 1 and 2: their unbiased values are the barycentric numerators.
  Edge edges[3];
  SetupVertex vertices[3];
  /// Twice the triangle's area in subpixel units² (> 0: vertices are ordered so that it is).
  int64_t double_area = 0;
  /// First pixel (top-left) and size of the bounding box clipped to the ClipRect.
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

enum class SetupResult { kReady, kCulled, kDegenerate, kEmpty };

/// Sets up triangle (a, b, c) whose clip coordinates all have w > 0 and lie inside the guard band.
SetupResult setup_triangle(const RenderState& state, const ClipRect& rect, const ClipVertex& a,
                           const ClipVertex& b, const ClipVertex& c, TriangleSetup& out);

}  // namespace gazelight::raster::detail
