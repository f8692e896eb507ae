// GL's user clip planes (glClipPlane, GL_CLIP_PLANEi): triangles, segments and points cut to the
// half-spaces the enabled planes keep, before the rasterizer sees them. The planes are given in eye
// coordinates; as p_eye · e = (p_eye · P⁻¹) · c for the projection P, they are tested here against
// clip coordinates, where the rasterizer's vertices are. A cut vertex interpolates every attribute
// with the same parameter as its position, which is exact: eye to clip coordinates is linear.
#pragma once

#include <span>
#include <vector>

#include <glm/vec4.hpp>

#include "gazelight/raster/vertex.hpp"

namespace gazelight::gles1 {

/// The kept side of each plane is plane · clip ≥ 0.
struct ClipPlanes {
  std::span<const glm::vec4> planes;  // in clip coordinates
};

/// Appends the parts of triangles (index triples into `vertices`) the planes keep, as consecutive
/// vertex triples (a cut triangle becomes a fan, in its winding).
void clip_triangles(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> triangles,
                    ClipPlanes planes, std::vector<raster::ClipVertex>& out);

/// Appends the parts of segments (index pairs into `vertices`) the planes keep, as vertex pairs.
void clip_segments(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> segments,
                   ClipPlanes planes, std::vector<raster::ClipVertex>& out);

/// Whether a point at `v` is kept.
bool point_kept(const raster::ClipVertex& v, ClipPlanes planes);

}  // namespace gazelight::gles1
