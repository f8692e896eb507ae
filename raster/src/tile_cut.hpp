// Cutting a set-up triangle to a tile (private to raster/): the same triangle restricted to the
// pixels of a rectangle. Only the bounding box moves and the edge values are stepped to its new
// first pixel (exact integer arithmetic); the planes keep their origin pixel, so every
// covered pixel computes the same bits as in the uncut triangle.
#pragma once

#include <algorithm>
#include <cstdint>

#include "triangle_setup.hpp"

namespace gazelight::raster::detail {

/// True when the box of `t` lies inside `rect` (no cut needed).
inline bool box_inside(const TriangleSetup& t, const ClipRect& rect) {
  return t.x >= rect.x0 && t.y >= rect.y0 && t.x + t.width <= rect.x1 && t.y + t.height <= rect.y1;
}

/// Writes `t` cut to `rect` into `out`. Returns false when no pixel centre of the cut box can be
/// covered: the box is empty, or an edge is negative at all four corners of it (an edge function is
/// linear, so its maximum over the box is at a corner; the test is exact, not a heuristic).
inline bool cut_to_rect(const TriangleSetup& t, const ClipRect& rect, TriangleSetup& out) {
  const int x0 = std::max(t.x, rect.x0);
  const int y0 = std::max(t.y, rect.y0);
  const int x1 = std::min(t.x + t.width, rect.x1);
  const int y1 = std::min(t.y + t.height, rect.y1);
  if (x0 >= x1 || y0 >= y1) return false;
  const int64_t dx = x0 - t.x;
  const int64_t dy = y0 - t.y;
  const int64_t last_column = x1 - x0 - 1;
  const int64_t last_row = y1 - y0 - 1;
  for (int i = 0; i < 3; ++i) {
    const Edge& e = t.edges[i];
    const int64_t first = e.value + dx * e.step_x + dy * e.step_y;
    const int64_t best =
        first + std::max<int64_t>(0, last_column * e.step_x) + std::max<int64_t>(0, last_row * e.step_y);
    if (best < 0) return false;
    out.edges[i] = {first, e.step_x, e.step_y};
  }
  for (int i = 0; i < kInterpolantCount; ++i) out.planes[i] = t.planes[i];
  out.origin_x = t.origin_x;
  out.origin_y = t.origin_y;
  out.tex_scale = t.tex_scale;
  out.depth_inside = t.depth_inside;
  out.x = x0;
  out.y = y0;
  out.width = x1 - x0;
  out.height = y1 - y0;
  return true;
}

}  // namespace gazelight::raster::detail
