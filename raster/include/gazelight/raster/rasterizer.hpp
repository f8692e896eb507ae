// Draw calls: clip, project, snap, set up and fill triangles into a RenderTarget.
//
// This is the reference (scalar) path and the specification of every output bit; faster paths must
// reproduce it exactly. Stages, for each triangle:
//   clip (clipper.hpp) → perspective divide → viewport (float) → snap to 24.8 fixed point
//   (round to nearest) → cull by the sign of the integer area → integer edge functions evaluated at
//   pixel centres with the fill rule below → depth test → interpolation → texture environment →
//   secondary add → blend → store in the target's pixel format.
//
// Interpolation: every quantity f (window depth; q = 1/w; colour, secondary colour and texture
// coordinates each multiplied by q) is a plane through the three snapped vertices, set up in float
// relative to the triangle's first vertex, and evaluated at a pixel centre offset (ox, oy) pixels
// from it as (f0 + dfdy·oy) + dfdx·ox. The offsets are exact; depth is exact at the first vertex and
// linear in the window; attributes are perspective-correct: plane(a·q) · (1 / plane(q)).
//
// No heap allocation happens inside draw calls.
//
// Fill rule: a pixel is covered when its centre (x + ½, y + ½) is strictly inside the snapped
// triangle, or lies exactly on a *left* edge (the triangle's interior to the edge's right) or on a
// *bottom* edge (an exactly horizontal edge with the interior above it on screen): a bottom-left
// rule as displayed. Mesa's llvmpipe applies a top-left rule to memory rows, and GL's window rows
// run bottom-up, so on screen Mesa covers exactly these pixels too (measured). Triangles
// sharing an edge never both cover, nor both miss, a centre on it (watertight).
#pragma once

#include <cstdint>
#include <span>

#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::raster {

/// Counters a draw call adds to (for tests, benchmarks and frame reports).
struct DrawStats {
  uint64_t triangles_submitted = 0;
  /// Dropped before setup: non-finite vertex, entirely outside near/far/guard band.
  uint64_t triangles_clipped_away = 0;
  uint64_t triangles_culled = 0;
  /// Zero area after snapping.
  uint64_t triangles_degenerate = 0;
  /// Covering no pixel centre inside the viewport and scissor.
  uint64_t triangles_empty = 0;
  /// Triangles that reached the fill stage (clipped polygons count once per fan triangle).
  uint64_t triangles_rasterized = 0;
  /// Fragments that passed the depth test and were written.
  uint64_t fragments_written = 0;
};

/// Draws indexed triangles (three indices per triangle). Indices out of range skip the triangle and
/// count it as clipped away. The viewport must lie within kMaxViewportSize and the target within
/// kMaxTargetSize; a larger one draws nothing (see validate_target()).
void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    std::span<const uint32_t> indices, const RenderTarget& target,
                    DrawStats* stats = nullptr);

/// Draws non-indexed triangles: vertices 0,1,2, then 3,4,5, ...
void draw_triangles(const RenderState& state, std::span<const ClipVertex> vertices,
                    const RenderTarget& target, DrawStats* stats = nullptr);

/// True when the target and the state's viewport are within the documented size limits.
bool validate_target(const RenderState& state, const RenderTarget& target);

/// Fills the colour buffer (optionally only the scissor rect) with `c`, like glClear.
void clear_color(const RenderTarget& target, Rgba8 c, const PixelRect* rect = nullptr);
/// clear_color() writing only the channels of `write_mask` (ColorWriteBits), as glClear under
/// glColorMask.
void clear_color_masked(const RenderTarget& target, Rgba8 c, uint8_t write_mask,
                        const PixelRect* rect = nullptr);
/// Fills the depth buffer (optionally only the rect) with window depth `depth`.
void clear_depth(const RenderTarget& target, double depth, const PixelRect* rect = nullptr);

}  // namespace gazelight::raster
