// Points and lines as the rasterizer's triangles: each aliased point becomes the square of its
// size, each line segment the parallelogram GL ES 1.1 section 3.4 describes for wide lines (a
// column of `width` pixels per step along the major axis), two triangles each, in clip
// coordinates so that they are clipped, depth tested and shaded as any triangle.
//
// Coverage follows GL's rules where they are unambiguous: the square covers the pixel centres a
// point of that size covers (odd sizes centred on pixel centres, even sizes on pixel corners), and
// a segment is moved back along its direction by half a pixel of its major axis, which makes a
// segment along a row or column cover exactly the pixels whose diamonds it leaves (GL ES 1.1
// section 3.4's diamond-exit rule); at other slopes the two differ by a pixel here and there.
#pragma once

#include <span>
#include <vector>

#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::gles1 {

/// Where the quads are drawn: the viewport's size in pixels (NDC → window scale).
struct QuadViewport {
  float width = 0.0f;
  float height = 0.0f;
};

/// Appends two triangles per point: vertex `order[i]` of `vertices` with size `sizes[i]` (pixels,
/// already clamped and rounded). Points whose vertex lies outside the clip volume are dropped, as
/// GL clips points.
void append_point_quads(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> order,
                        std::span<const float> sizes, QuadViewport viewport,
                        std::vector<raster::ClipVertex>& out);

/// Appends two triangles per segment: (segments[2k], segments[2k + 1]) of `vertices`, `width`
/// pixels wide. Each segment is first clipped to the near plane; with `flat`, both ends take the
/// second vertex's colour (the provoking vertex of a GL line).
void append_line_quads(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> segments,
                       float width, bool flat, QuadViewport viewport, std::vector<raster::ClipVertex>& out);

/// The vertex pairs of `mode` (GL_LINES, GL_LINE_STRIP or GL_LINE_LOOP) over positions 0 … count − 1.
void assemble_segments(unsigned mode, size_t count, std::vector<uint32_t>& out);

}  // namespace gazelight::gles1
