#include "gazelight/scene/mesh.hpp"

#include <span>

#include <glm/geometric.hpp>
#include <glm/gtc/epsilon.hpp>
#include <map>
#include <tuple>

namespace gazelight::scene {

Bounds compute_bounds(const Mesh& mesh) {
  Bounds bounds;
  const size_t own = mesh.own_vertex_count();
  if (own == 0) {
    return bounds;
  }
  bounds.min = bounds.max = mesh.positions.front();
  for (size_t i = 1; i < own; ++i) {
    bounds.min = glm::min(bounds.min, mesh.positions[i]);
    bounds.max = glm::max(bounds.max, mesh.positions[i]);
  }
  return bounds;
}

void compute_smooth_normals(Mesh& mesh) {
  // Group vertices by exact position so that vertices duplicated for a texture seam share a normal.
  auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
  std::map<std::tuple<float, float, float>, uint32_t> group_of_position;
  std::vector<uint32_t> group(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    auto [it, inserted] =
        group_of_position.emplace(key(mesh.positions[i]), static_cast<uint32_t>(group_of_position.size()));
    group[i] = it->second;
  }
  std::vector<glm::vec3> sums(group_of_position.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t a = mesh.indices[t];
    const uint32_t b = mesh.indices[t + 1];
    const uint32_t c = mesh.indices[t + 2];
    // The cross product's length is twice the area: summing it weights each face by its area.
    const glm::vec3 face =
        glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    sums[group[a]] += face;
    sums[group[b]] += face;
    sums[group[c]] += face;
  }
  mesh.normals.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 sum = sums[group[i]];
    const float length = glm::length(sum);
    mesh.normals[i] = length > 0.0f ? sum / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

bool is_consistent(const Mesh& mesh) {
  const size_t n = mesh.positions.size();
  if (mesh.normals.size() != n || mesh.uvs.size() != n || mesh.indices.size() % 3 != 0 ||
      (!mesh.colors.empty() && mesh.colors.size() != n) || mesh.level_only_vertex_count > n) {
    return false;
  }
  const size_t own = mesh.own_vertex_count();
  for (const uint32_t index : mesh.indices) {
    if (index >= own) {
      return false;
    }
  }
  size_t next_vertex = 0;
  size_t next_index = 0;
  for (const MeshPart& part : mesh.parts) {
    if (part.first_vertex != next_vertex || part.first_index != next_index || part.index_count % 3 != 0) {
      return false;
    }
    next_vertex += part.vertex_count;
    next_index += part.index_count;
    if (next_vertex > own || next_index > mesh.indices.size()) return false;
    for (size_t i = part.first_index; i < next_index; ++i) {
      if (mesh.indices[i] < part.first_vertex || mesh.indices[i] >= next_vertex) return false;
    }
  }
  if (!mesh.parts.empty() && (next_vertex != own || next_index != mesh.indices.size())) return false;
  // Each level: one range per part, either a prefix of its part's vertices (generated) or a run of
  // the level-only vertices (authored).
  const MeshPart whole{0, static_cast<uint32_t>(own), 0, static_cast<uint32_t>(mesh.indices.size()), -1};
  const std::span<const MeshPart> base =
      mesh.parts.empty() ? std::span<const MeshPart>(&whole, 1) : std::span<const MeshPart>(mesh.parts);
  for (const MeshLevel& level : mesh.levels) {
    if (level.parts.size() != base.size() || level.indices.size() % 3 != 0) return false;
    size_t next = 0;
    for (size_t p = 0; p < base.size(); ++p) {
      const MeshPart& range = level.parts[p];
      const bool prefix =
          range.first_vertex == base[p].first_vertex && range.vertex_count <= base[p].vertex_count;
      const bool level_only = range.first_vertex >= own && range.first_vertex <= n &&
                              range.vertex_count <= n - range.first_vertex;
      if (!(prefix || level_only) || range.first_index != next || range.index_count % 3 != 0) {
        return false;
      }
      next += range.index_count;
      if (next > level.indices.size()) return false;
      for (size_t i = range.first_index; i < next; ++i) {
        const uint32_t index = level.indices[i];
        if (index < range.first_vertex || index >= range.first_vertex + range.vertex_count) return false;
      }
    }
    if (next != level.indices.size()) return false;
  }
  return true;
}

}  // namespace gazelight::scene
