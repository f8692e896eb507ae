// The shared vertex stage (private to raster/): each vertex of a draw is clip-classified, projected
// and snapped once, however many triangles share it.
//
// project_vertex() is the only place a vertex is projected; triangle setup reads its result, so a
// vertex shared by several triangles (or reached again through the cache) gives the same bits.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "gazelight/raster/clipper.hpp"
#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::raster::detail {

/// A vertex after the perspective divide, viewport and snapping. No member initialisers: the
/// vertex cache's entries are written before they are read, and zeroing them per draw is waste.
struct ProjectedVertex {
  /// Window position in 24.8 subpixels, y down.
  int32_t x;
  int32_t y;
  /// Window depth clamped to [0, 1], and q = 1/w.
  float depth;
  float q;
};

/// The viewport and depth-range factors project_vertex() needs, computed once per draw.
struct ViewportTransform {
  float half_width = 0.0f;
  float half_height = 0.0f;
  float centre_x = 0.0f;
  float centre_y = 0.0f;
  float depth_scale = 0.0f;
  float depth_offset = 0.0f;
};

ViewportTransform make_viewport_transform(const RenderState& state);

/// Projects and snaps a vertex whose clip w is positive and finite (a kInside vertex).
ProjectedVertex project_vertex(const ViewportTransform& viewport, const glm::vec4& clip);

/// A vertex's clip code together with its projection (valid only when the code is 0).
struct StagedVertex {
  ClipCode code;
  ProjectedVertex projected;
};

/// Stages one vertex: its clip code, and its projection when it is inside the clip volume.
StagedVertex stage_vertex(const ViewportTransform& viewport, const glm::vec4& clip);

/// A direct-mapped cache of staged vertices, keyed by vertex index: indexed meshes reuse each
/// vertex in about six triangles, and neighbouring triangles index nearby vertices, so almost every
/// vertex is staged once per draw. Fixed size, so a draw call allocates nothing; it lives on the
/// stack of draw_triangles().
class VertexCache {
 public:
  /// 512 entries cover two rows of a 255-column grid mesh, the reuse distance of strip-like meshes.
  static constexpr uint32_t kEntries = 512;

  /// A cache for a draw over `vertex_count` vertices (only the slots those can reach are reset).
  VertexCache(const ViewportTransform& viewport, size_t vertex_count) : viewport_(viewport) {
    const size_t used = vertex_count < kEntries ? vertex_count : kEntries;
    for (size_t i = 0; i < used; ++i) tags_[i] = kEmpty;
  }

  /// The staged vertex `index` of `vertices` (index must be in range).
  const StagedVertex& get(const ClipVertex* vertices, uint32_t index) {
    const uint32_t slot = index % kEntries;
    if (tags_[slot] != index) {
      tags_[slot] = index;
      entries_[slot] = stage_vertex(viewport_, vertices[index].clip);
    }
    return entries_[slot];
  }

 private:
  // No index can be this large: a span of 2^32 − 1 ClipVertex records does not fit in memory.
  static constexpr uint32_t kEmpty = 0xFFFFFFFFu;
  ViewportTransform viewport_;
  // Left uninitialised on purpose: a slot is read only after its tag was set, and its entry with it.
  std::array<uint32_t, kEntries> tags_;
  std::array<StagedVertex, kEntries> entries_;
};

}  // namespace gazelight::raster::detail
