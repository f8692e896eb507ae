// Triangle meshes as the scene module stores them: indexed, one normal and one texture coordinate
// per vertex, in the object's local space.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace gazelight::scene {

/// A run of a mesh's vertices and of its triangles that use one material of the file the mesh came
/// from (an OBJ file's `usemtl`). Parts share no vertices.
struct MeshPart {
  uint32_t first_vertex = 0;
  uint32_t vertex_count = 0;
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  /// Index into the file's materials, or −1 for faces before any `usemtl`.
  int32_t material = -1;
};

/// A coarser level of detail of a mesh: triangles of its own over a run of vertices per part of
/// the mesh, so a level lights and transforms only what it draws. A generated level
/// (mesh_levels.hpp) uses the first vertices of each of the mesh's parts (the vertices are ordered
/// so that a coarser level uses a shorter prefix); an authored level (authored_levels.hpp) uses
/// vertices of its own, appended after the mesh's.
struct MeshLevel {
  /// Three indices per triangle, into the mesh's vertices.
  std::vector<uint32_t> indices;
  /// One per part of the mesh (one for a mesh without parts): the first vertex and the count of
  /// the run this level uses, and its index range in `indices`.
  std::vector<MeshPart> parts;
  /// How far the level deviates from the full mesh, relative to the mesh's extent (its bounding
  /// box diagonal): 0.01 is 1 %. A generated level has the simplifier's error; an authored one the
  /// largest distance from one of its vertices to the nearest vertex of the mesh itself.
  float relative_error = 0.0f;

  size_t triangle_count() const { return indices.size() / 3; }
};

/// An indexed triangle mesh. Front faces are counter-clockwise seen from outside (GL's default
/// glFrontFace), so back-face culling keeps the outside. Texture coordinates follow GL: t = 0 is the
/// bottom of the image.
struct Mesh {
  std::vector<glm::vec3> positions;
  /// Unit normals, one per position.
  std::vector<glm::vec3> normals;
  /// Texture coordinates (s, t), one per position.
  std::vector<glm::vec2> uvs;
  /// Three indices per triangle.
  std::vector<uint32_t> indices;
  /// Colours (RGBA in [0, 1]) the file gives its vertices, one per position, or empty.
  std::vector<glm::vec4> colors;
  /// The parts of a mesh whose file gives its faces several materials, in order; empty when it
  /// gives them one material or none.
  std::vector<MeshPart> parts;
  /// Coarser levels of detail, finest first (level k + 1 is levels[k]); empty: the mesh only.
  std::vector<MeshLevel> levels;
  /// Vertices at the end of the attribute arrays that only authored levels use; 0 for a mesh
  /// without them. `indices` and `parts` never reach these.
  uint32_t level_only_vertex_count = 0;

  /// Every vertex, the level-only ones included: the size of the attribute arrays.
  size_t vertex_count() const { return positions.size(); }
  /// The vertices the mesh itself (level 0) uses: all but the level-only ones at the end.
  size_t own_vertex_count() const { return positions.size() - level_only_vertex_count; }
  size_t triangle_count() const { return indices.size() / 3; }
};

/// Axis-aligned bounding box.
struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 centre() const { return (min + max) * 0.5f; }
};

/// Bounds of the positions of the mesh's own vertices (level 0's; all zero for an empty mesh).
Bounds compute_bounds(const Mesh& mesh);

/// Replaces the mesh's normals with area-weighted averages of the normals of the triangles around
/// each vertex. Vertices at the same position share one normal (so seams in texture coordinates do
/// not show as creases). A vertex touched only by zero-area triangles gets (0, 0, 1).
void compute_smooth_normals(Mesh& mesh);

/// True when every attribute array matches the position count (colours may be empty), every index
/// is in range, the parts cover the mesh's own vertices and indices in order, each index inside its
/// part, and every level has one run per part, either a prefix of the part or within the level-only
/// vertices, each of its indices inside its run.
bool is_consistent(const Mesh& mesh);

}  // namespace gazelight::scene
