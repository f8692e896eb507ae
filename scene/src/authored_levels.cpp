#include "gazelight/scene/authored_levels.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "nearest_point.hpp"

namespace gazelight::scene {

std::vector<MeshPart> own_part_ranges(const Mesh& mesh) {
  if (!mesh.parts.empty()) return mesh.parts;
  return {MeshPart{0, static_cast<uint32_t>(mesh.own_vertex_count()), 0,
                   static_cast<uint32_t>(mesh.indices.size()), -1}};
}

std::vector<uint32_t> append_authored_levels(Mesh& mesh, std::span<const Mesh> levels) {
  const size_t own = mesh.own_vertex_count();
  const std::vector<MeshPart> base = own_part_ranges(mesh);
  const Bounds bounds = compute_bounds(mesh);
  const float diagonal = glm::length(bounds.max - bounds.min);
  // The search keeps a view of the own positions, so it gets a copy: the arrays grow below.
  const std::vector<glm::vec3> own_positions(mesh.positions.begin(),
                                             mesh.positions.begin() + static_cast<std::ptrdiff_t>(own));
  const detail::NearestPoint search(own_positions);
  const bool colored = !mesh.colors.empty();

  size_t appended = 0;
  for (const Mesh& source : levels) appended += source.own_vertex_count();
  const size_t total = mesh.vertex_count() + appended;
  mesh.positions.reserve(total);
  mesh.normals.reserve(total);
  mesh.uvs.reserve(total);
  // Reserved also because a colour may be copied from the array itself (no reallocation meanwhile).
  if (colored) mesh.colors.reserve(total);
  std::vector<uint32_t> nearest;
  nearest.reserve(appended);
  for (const Mesh& source : levels) {
    const std::vector<MeshPart> source_parts = own_part_ranges(source);
    const auto offset = static_cast<uint32_t>(mesh.vertex_count());
    MeshLevel level;
    level.indices.reserve(source.indices.size());
    for (size_t p = 0; p < source_parts.size(); ++p) {
      const MeshPart& part = source_parts[p];
      // Parts share no vertices, so the level's part p is the run at its vertices' new place.
      level.parts.push_back(MeshPart{offset + part.first_vertex, part.vertex_count, part.first_index,
                                     part.index_count, p < base.size() ? base[p].material : -1});
    }
    for (const uint32_t index : source.indices) level.indices.push_back(offset + index);

    float largest = 0.0f;
    const size_t count = source.own_vertex_count();
    for (size_t i = 0; i < count; ++i) {
      const glm::vec3& p = source.positions[i];
      const uint32_t near = search.nearest(p);
      nearest.push_back(near);
      largest = std::max(largest, glm::distance(p, own_positions[near]));
      mesh.positions.push_back(p);
      mesh.normals.push_back(source.normals[i]);
      mesh.uvs.push_back(source.uvs[i]);
      if (colored) mesh.colors.push_back(source.colors.empty() ? mesh.colors[near] : source.colors[i]);
    }
    level.relative_error = diagonal > 0.0f ? largest / diagonal : 0.0f;
    mesh.level_only_vertex_count += static_cast<uint32_t>(count);
    mesh.levels.push_back(std::move(level));
  }
  return nearest;
}

}  // namespace gazelight::scene
