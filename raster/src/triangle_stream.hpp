// The front end of a draw call (private to raster/): vertex stage, clip classification, clipping
// and triangle setup, once per triangle, handing every set-up triangle to a sink. draw_triangles()
// fills each one at once; the tile renderer stores and bins them.
//
// A sink provides `TriangleSetup& slot()` (where the next triangle is set up) and
// `void ready(TriangleSetup&)` (called for the slot once it holds a triangle to fill).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "flush_denormals.hpp"
#include "gazelight/raster/clipper.hpp"
#include "gazelight/raster/rasterizer.hpp"
#include "triangle_setup.hpp"
#include "vertex_stage.hpp"

namespace gazelight::raster::detail {

inline ClipRect intersect(const ClipRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x), std::max(a.y0, b.y), std::min(a.x1, b.x + b.width),
          std::min(a.y1, b.y + b.height)};
}

inline ClipRect intersect(const ClipRect& a, const ClipRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

inline bool is_empty(const ClipRect& r) {
  return r.x0 >= r.x1 || r.y0 >= r.y1;
}

/// Where a draw may write: target ∩ viewport ∩ scissor.
inline ClipRect writable_rect(const RenderState& state, const RenderTarget& target) {
  ClipRect rect{0, 0, target.color.width, target.color.height};
  rect = intersect(rect, state.viewport);
  if (state.scissor_enabled) rect = intersect(rect, state.scissor);
  return rect;
}

template <typename Sink>
class TriangleStream {
 public:
  TriangleStream(const RenderState& state, const ClipRect& rect, DrawStats& stats, Sink& sink)
      : state_(state), rect_(rect), viewport_(make_viewport_transform(state)), stats_(stats), sink_(sink) {}

  const ViewportTransform& viewport() const { return viewport_; }

  /// Indexed triangles; an index out of range skips its triangle (counted as clipped away).
  void draw(std::span<const ClipVertex> vertices, std::span<const uint32_t> indices) {
    // Each vertex is classified and projected once however many triangles share it.
    VertexCache cache(viewport_, vertices.size());
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
      const uint32_t ia = indices[i];
      const uint32_t ib = indices[i + 1];
      const uint32_t ic = indices[i + 2];
      if (ia >= vertices.size() || ib >= vertices.size() || ic >= vertices.size()) {
        ++stats_.triangles_submitted;
        ++stats_.triangles_clipped_away;
        continue;
      }
      // Copies: the three indices may share a cache slot.
      const StagedVertex sa = cache.get(vertices.data(), ia);
      const StagedVertex sb = cache.get(vertices.data(), ib);
      const StagedVertex sc = cache.get(vertices.data(), ic);
      draw_one(vertices[ia], vertices[ib], vertices[ic], sa, sb, sc);
    }
  }

  /// Non-indexed triangles: vertices 0,1,2, then 3,4,5, ...
  void draw(std::span<const ClipVertex> vertices) {
    for (size_t i = 0; i + 2 < vertices.size(); i += 3) {
      const StagedVertex sa = stage_vertex(viewport_, vertices[i].clip);
      const StagedVertex sb = stage_vertex(viewport_, vertices[i + 1].clip);
      const StagedVertex sc = stage_vertex(viewport_, vertices[i + 2].clip);
      draw_one(vertices[i], vertices[i + 1], vertices[i + 2], sa, sb, sc);
    }
  }

 private:
  // Sets up one triangle that lies inside the clip volume. Returns false when it was culled.
  bool rasterize(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ProjectedVertex& pa,
                 const ProjectedVertex& pb, const ProjectedVertex& pc) {
    TriangleSetup& setup = sink_.slot();
    switch (setup_triangle(state_, rect_, a, b, c, pa, pb, pc, setup)) {
      case SetupResult::kCulled:
        ++stats_.triangles_culled;
        return false;
      case SetupResult::kDegenerate:
        ++stats_.triangles_degenerate;
        return true;
      case SetupResult::kEmpty:
        ++stats_.triangles_empty;
        return true;
      case SetupResult::kReady:
        ++stats_.triangles_rasterized;
        sink_.ready(setup);
        return true;
    }
    return true;
  }

  // A triangle that crosses a clip plane: clip it, project the polygon's vertices once and fan it.
  void draw_clipped(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
    ClippedPolygon polygon;
    if (!clip_triangle(a, b, c, polygon)) {
      ++stats_.triangles_clipped_away;
      return;
    }
    std::array<ProjectedVertex, ClippedPolygon::kMaxVertices> projected;
    for (size_t i = 0; i < polygon.count; ++i)
      projected[i] = project_vertex(viewport_, polygon.vertices[i].clip);
    // A clipped polygon is convex and keeps the triangle's orientation: fan it from vertex 0. Every
    // fan triangle has the same facing, so one culled means all are.
    for (size_t i = 1; i + 1 < polygon.count; ++i) {
      if (!rasterize(polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1], projected[0],
                     projected[i], projected[i + 1])) {
        return;
      }
    }
  }

  void draw_one(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const StagedVertex& sa,
                const StagedVertex& sb, const StagedVertex& sc) {
    ++stats_.triangles_submitted;
    switch (classify_clip_codes(sa.code, sb.code, sc.code)) {
      case ClipClass::kOutside:
        ++stats_.triangles_clipped_away;
        return;
      case ClipClass::kInside:
        rasterize(a, b, c, sa.projected, sb.projected, sc.projected);
        return;
      case ClipClass::kCrossing:
        draw_clipped(a, b, c);
        return;
    }
  }

  FlushDenormals flush_denormals_;  // first: set before the viewport transform is computed
  const RenderState& state_;
  ClipRect rect_;
  ViewportTransform viewport_;
  DrawStats& stats_;
  Sink& sink_;
};

}  // namespace gazelight::raster::detail
