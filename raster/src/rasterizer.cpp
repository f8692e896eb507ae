#include "gazelight/raster/rasterizer.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "fill.hpp"
#include "gazelight/raster/clipper.hpp"
#include "gazelight/raster/fixed_point.hpp"
#include "triangle_setup.hpp"
#include "vertex_stage.hpp"

namespace gazelight::raster {
namespace {

using detail::ClipRect;
using detail::ProjectedVertex;
using detail::SetupResult;
using detail::StagedVertex;
using detail::TriangleSetup;
using detail::VertexCache;
using detail::ViewportTransform;

ClipRect intersect(const ClipRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x), std::max(a.y0, b.y), std::min(a.x1, b.x + b.width),
          std::min(a.y1, b.y + b.height)};
}

ClipRect writable_rect(const RenderState& state, const RenderTarget& target) {
  ClipRect rect{0, 0, target.color.width, target.color.height};
  rect = intersect(rect, state.viewport);
  if (state.scissor_enabled) rect = intersect(rect, state.scissor);
  return rect;
}

// What every triangle of one draw call shares.
struct DrawContext {
  const RenderState& state;
  ClipRect rect;
  ViewportTransform viewport;
  const RenderTarget& target;
  DrawStats& stats;
};

// Sets up and fills one triangle that lies inside the clip volume. Returns false when it was culled.
bool rasterize(DrawContext& draw, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
               const ProjectedVertex& pa, const ProjectedVertex& pb, const ProjectedVertex& pc) {
  TriangleSetup setup;
  switch (detail::setup_triangle(draw.state, draw.rect, a, b, c, pa, pb, pc, setup)) {
    case SetupResult::kCulled:
      ++draw.stats.triangles_culled;
      return false;
    case SetupResult::kDegenerate:
      ++draw.stats.triangles_degenerate;
      return true;
    case SetupResult::kEmpty:
      return true;
    case SetupResult::kReady:
      ++draw.stats.triangles_rasterized;
      detail::fill_triangle(draw.state, setup, draw.rect, draw.target, draw.stats);
      return true;
  }
  return true;
}

// A triangle that crosses a clip plane: clip it, project the polygon's vertices once and fan it.
void draw_clipped(DrawContext& draw, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
  ClippedPolygon polygon;
  if (!clip_triangle(a, b, c, polygon)) {
    ++draw.stats.triangles_clipped_away;
    return;
  }
  std::array<ProjectedVertex, ClippedPolygon::kMaxVertices> projected;
  for (size_t i = 0; i < polygon.count; ++i) {
    projected[i] = detail::project_vertex(draw.viewport, polygon.vertices[i].clip);
  }
  // A clipped polygon is convex and keeps the triangle's orientation: fan it from vertex 0. Every
  // fan triangle has the same facing, so one culled means all are.
  for (size_t i = 1; i + 1 < polygon.count; ++i) {
    if (!rasterize(draw, polygon.vertices[0], polygon.vertices[i], polygon.vertices[i + 1], projected[0],
                   projected[i], projected[i + 1])) {
      return;
    }
  }
}

void draw_one(DrawContext& draw, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
              const StagedVertex& sa, const StagedVertex& sb, const StagedVertex& sc) {
  ++draw.stats.triangles_submitted;
  switch (classify_clip_codes(sa.code, sb.code, sc.code)) {
    case ClipClass::kOutside:
      ++draw.stats.triangles_clipped_away;
      return;
    case ClipClass::kInside:
      rasterize(draw, a, b, c, sa.projected, sb.projected, sc.projected);
      return;
    case ClipClass::kCrossing:
      draw_clipped(draw, a, b, c);
      return;
  }
}

}  // namespace

bool validate_target(const RenderState& state, const RenderTarget& target) {
  const ColorView& c = target.color;
  if (c.pixels == nullptr || c.width <= 0 || c.height <= 0 || c.width > kMaxTargetSize ||
      c.height > kMaxTargetSize || c.stride_bytes < c.width * bytes_per_pixel(c.format)) {
    return false;
  }
  if (target.depth.values != nullptr &&
      (target.depth.width != c.width || target.depth.height != c.height || target.depth.stride < c.width)) {
    return false;
  }
  const PixelRect& v = state.viewport;
  return v.width > 0 && v.height > 0 && v.width <= kMaxViewportSize && v.height <= kMaxViewportSize &&
         v.x >= -kMaxTargetSize && v.x <= kMaxTargetSize && v.y >= -kMaxTargetSize && v.y <= kMaxTargetSize;
}

void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    std::span<const uint32_t> indices, const RenderTarget& target, DrawStats* stats) {
  DrawStats local;
  DrawStats& counters = stats != nullptr ? *stats : local;
  if (!validate_target(state, target)) return;
  DrawContext draw{state, writable_rect(state, target), detail::make_viewport_transform(state), target,
                   counters};
  if (draw.rect.x0 >= draw.rect.x1 || draw.rect.y0 >= draw.rect.y1) return;
  // Each vertex is classified and projected once however many triangles share it.
  VertexCache cache(draw.viewport, vertices.size());
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const uint32_t ia = indices[i];
    const uint32_t ib = indices[i + 1];
    const uint32_t ic = indices[i + 2];
    if (ia >= vertices.size() || ib >= vertices.size() || ic >= vertices.size()) {
      ++counters.triangles_submitted;
      ++counters.triangles_clipped_away;
      continue;
    }
    // Copies: the three indices may share a cache slot.
    const StagedVertex sa = cache.get(vertices.data(), ia);
    const StagedVertex sb = cache.get(vertices.data(), ib);
    const StagedVertex sc = cache.get(vertices.data(), ic);
    draw_one(draw, vertices[ia], vertices[ib], vertices[ic], sa, sb, sc);
  }
}

void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    const RenderTarget& target, DrawStats* stats) {
  DrawStats local;
  DrawStats& counters = stats != nullptr ? *stats : local;
  if (!validate_target(state, target)) return;
  DrawContext draw{state, writable_rect(state, target), detail::make_viewport_transform(state), target,
                   counters};
  if (draw.rect.x0 >= draw.rect.x1 || draw.rect.y0 >= draw.rect.y1) return;
  for (size_t i = 0; i + 2 < vertices.size(); i += 3) {
    const StagedVertex sa = detail::stage_vertex(draw.viewport, vertices[i].clip);
    const StagedVertex sb = detail::stage_vertex(draw.viewport, vertices[i + 1].clip);
    const StagedVertex sc = detail::stage_vertex(draw.viewport, vertices[i + 2].clip);
    draw_one(draw, vertices[i], vertices[i + 1], vertices[i + 2], sa, sb, sc);
  }
}

void clear_color(const RenderTarget& target, Rgba8 c, const PixelRect* rect) {
  const ColorView& color = target.color;
  if (color.pixels == nullptr) return;
  ClipRect r{0, 0, color.width, color.height};
  if (rect != nullptr) r = intersect(r, *rect);
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  // Store one row's pixels, then copy that row into the others.
  const int bpp = bytes_per_pixel(color.format);
  uint8_t* first = color.row(r.y0) + static_cast<ptrdiff_t>(r.x0) * bpp;
  for (int x = 0; x < r.x1 - r.x0; ++x) store_pixel(color.format, first + static_cast<ptrdiff_t>(x) * bpp, c);
  const auto row_bytes = static_cast<size_t>(r.x1 - r.x0) * bpp;
  for (int y = r.y0 + 1; y < r.y1; ++y)
    std::memcpy(color.row(y) + static_cast<ptrdiff_t>(r.x0) * bpp, first, row_bytes);
}

void clear_depth(const RenderTarget& target, double depth, const PixelRect* rect) {
  const DepthView& d = target.depth;
  if (d.values == nullptr) return;
  ClipRect r{0, 0, d.width, d.height};
  if (rect != nullptr) r = intersect(r, *rect);
  const uint32_t value = depth_to_fixed(depth);
  for (int y = r.y0; y < r.y1; ++y) std::fill(d.row(y) + r.x0, d.row(y) + r.x1, value);
}

}  // namespace gazelight::raster
