// Levels of detail a scene file lists for a mesh (an object's "lod": coarser OBJ files), used
// instead of generated ones (mesh_levels.hpp).
//
// Each level mesh's vertices are appended to the mesh's attribute arrays, level after level and
// within a level part after part, and its triangles are renumbered onto them, in the file's order.
// So a level lights and transforms exactly its own vertices, and the mesh itself (level 0) still
// uses only its own (Mesh::own_vertex_count()): its indices, parts and vertices are untouched.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene {

/// The parts of `mesh` as level ranges: its parts, or one range over its own vertices and indices.
std::vector<MeshPart> own_part_ranges(const Mesh& mesh);

/// Appends `levels` (finest first) to `mesh`, which must have no levels yet, as its levels of
/// detail. Every level must have as many parts as the mesh (one for a mesh without parts), each
/// the coarser form of the mesh's part at its position. Colours, when the mesh has them, are each
/// level's own, or, for a level without, those of the nearest vertex of the mesh itself; a level's
/// colours are dropped when the mesh has none. Each level's relative_error is the largest distance
/// from one of its vertices to the nearest vertex of the mesh itself, over the mesh's bounding box
/// diagonal.
///
/// Returns, per appended vertex in order, the nearest vertex of the mesh itself (by position; the
/// lowest index among equally near ones), for per-vertex arrays kept beside the mesh
/// (extend_to_level_vertices()).
std::vector<uint32_t> append_authored_levels(Mesh& mesh, std::span<const Mesh> levels);

/// `values` (one per vertex of the mesh itself) extended to the level-only vertices: each gets the
/// value of its nearest own vertex, as append_authored_levels() returned them.
template <typename T>
void extend_to_level_vertices(std::vector<T>& values, const std::vector<uint32_t>& nearest) {
  // Reserved first, so that the pushed element is not read through a reference a reallocation
  // would invalidate.
  values.reserve(values.size() + nearest.size());
  for (const uint32_t source : nearest) values.push_back(values[source]);
}

}  // namespace gazelight::scene
