// Levels of detail of a mesh, generated with meshoptimizer when a scene is loaded.
//
// Each level halves the triangles of the one before (meshopt_simplify from that level's triangles,
// so it keeps a subset of its vertices: edge collapses only), within a bound on the geometric error;
// the chain stops at `max_levels` or where a level would not save a fifth of the triangles. The
// vertices of every part are then reordered so that each coarser level uses a prefix of them (the
// mesh's own triangles are renumbered, not reordered), and each generated level's triangles are
// reordered for the post-transform vertex cache (meshopt_optimizeVertexCache).
#pragma once

#include <cstdint>
#include <vector>

#include "gazelight/scene/mesh.hpp"

namespace gazelight::scene {

struct MeshLevelOptions {
  /// Meshes with fewer triangles get no levels: the frame saves nothing on them.
  uint32_t min_triangles = 256;
  /// Levels after the mesh itself (1/2, 1/4, 1/8 of its triangles).
  int max_levels = 3;
  /// Largest deviation a level may have, relative to the mesh's extent.
  float max_relative_error = 0.05f;
};

/// Builds `mesh.levels` (replacing any) and reorders its vertices as above. Returns the vertex
/// order applied, new index → old index, for arrays kept beside the mesh (an object's vertex
/// colours); empty when the mesh got no levels and nothing moved. A mesh with authored levels
/// (Mesh::level_only_vertex_count > 0) keeps them and is left as it is. Deterministic: the same
/// mesh always gives the same levels.
std::vector<uint32_t> build_mesh_levels(Mesh& mesh, const MeshLevelOptions& options = {});

/// `values` (one per vertex, in the mesh's old order) in the order build_mesh_levels() returned.
template <typename T>
void reorder_vertex_values(std::vector<T>& values, const std::vector<uint32_t>& order) {
  if (order.empty() || values.size() != order.size()) return;
  std::vector<T> moved(values.size());
  for (size_t i = 0; i < order.size(); ++i) moved[i] = values[order[i]];
  values.swap(moved);
}

}  // namespace gazelight::scene
