#include "gazelight/scene/mesh_levels.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <span>

namespace gazelight::scene {
namespace {

/// The part ranges of a mesh: its parts, or one range over everything.
std::vector<MeshPart> base_ranges(const Mesh& mesh) {
  if (!mesh.parts.empty()) return mesh.parts;
  return {MeshPart{0, static_cast<uint32_t>(mesh.vertex_count()), 0,
                   static_cast<uint32_t>(mesh.indices.size()), -1}};
}

/// One simplification step of every part: `from` (per part, its triangles at the previous level)
/// halved. False when the whole step saves less than a fifth of the triangles.
bool simplify_step(const Mesh& mesh, const std::vector<std::vector<uint32_t>>& from,
                   const MeshLevelOptions& options, std::vector<std::vector<uint32_t>>& to, float& error) {
  size_t before = 0;
  size_t after = 0;
  error = 0.0f;
  to.assign(from.size(), {});
  for (size_t p = 0; p < from.size(); ++p) {
    const std::vector<uint32_t>& source = from[p];
    before += source.size();
    std::vector<uint32_t>& result = to[p];
    result.resize(source.size());
    const size_t target = source.size() / 6 * 3;  // half the triangles
    float part_error = 0.0f;
    const size_t count = source.empty()
                             ? 0
                             : meshopt_simplify(result.data(), source.data(), source.size(),
                                                &mesh.positions[0].x, mesh.vertex_count(), sizeof(glm::vec3),
                                                target, options.max_relative_error, 0, &part_error);
    // A part that collapses to nothing keeps its previous triangles: a level never loses a part.
    if (count == 0) {
      result = source;
    } else {
      result.resize(count);
      error = std::max(error, part_error);
    }
    after += result.size();
  }
  return after * 5 <= before * 4;
}

}  // namespace

std::vector<uint32_t> build_mesh_levels(Mesh& mesh, const MeshLevelOptions& options) {
  if (mesh.level_only_vertex_count > 0) return {};
  mesh.levels.clear();
  if (mesh.triangle_count() < options.min_triangles || options.max_levels <= 0) return {};
  const std::vector<MeshPart> ranges = base_ranges(mesh);

  // Per level (0 = the mesh), per part: its triangles.
  std::vector<std::vector<std::vector<uint32_t>>> levels(1);
  for (const MeshPart& range : ranges) {
    levels[0].emplace_back(mesh.indices.begin() + range.first_index,
                           mesh.indices.begin() + range.first_index + range.index_count);
  }
  std::vector<float> errors{0.0f};
  while (static_cast<int>(levels.size()) <= options.max_levels) {
    std::vector<std::vector<uint32_t>> next;
    float error = 0.0f;
    if (!simplify_step(mesh, levels.back(), options, next, error)) break;
    levels.push_back(std::move(next));
    errors.push_back(error);
  }
  if (levels.size() == 1) return {};

  // The coarsest level using a vertex; −1 for a vertex no level uses (the mesh's own unused ones).
  const size_t n = mesh.vertex_count();
  std::vector<int> coarsest(n, -1);
  for (size_t k = 0; k < levels.size(); ++k) {
    for (const std::vector<uint32_t>& part : levels[k]) {
      for (const uint32_t v : part) coarsest[v] = static_cast<int>(k);
    }
  }
  // New order, part by part: vertices of coarser levels first; ties keep the old order.
  std::vector<uint32_t> order(n);
  std::vector<std::vector<uint32_t>> prefix(levels.size(), std::vector<uint32_t>(ranges.size(), 0));
  for (size_t p = 0; p < ranges.size(); ++p) {
    const auto first = order.begin() + ranges[p].first_vertex;
    const auto last = first + ranges[p].vertex_count;
    for (auto it = first; it != last; ++it) *it = ranges[p].first_vertex + static_cast<uint32_t>(it - first);
    std::stable_sort(first, last, [&](uint32_t a, uint32_t b) { return coarsest[a] > coarsest[b]; });
    for (size_t k = 1; k < levels.size(); ++k) {
      prefix[k][p] = static_cast<uint32_t>(
          std::count_if(first, last, [&](uint32_t v) { return coarsest[v] >= static_cast<int>(k); }));
    }
  }
  std::vector<uint32_t> new_index(n);
  for (size_t i = 0; i < n; ++i) new_index[order[i]] = static_cast<uint32_t>(i);

  reorder_vertex_values(mesh.positions, order);
  reorder_vertex_values(mesh.normals, order);
  reorder_vertex_values(mesh.uvs, order);
  reorder_vertex_values(mesh.colors, order);
  for (uint32_t& index : mesh.indices) index = new_index[index];
  for (size_t k = 1; k < levels.size(); ++k) {
    MeshLevel level;
    level.relative_error = errors[k];
    for (size_t p = 0; p < ranges.size(); ++p) {
      std::vector<uint32_t>& part = levels[k][p];
      for (uint32_t& index : part) index = new_index[index];
      meshopt_optimizeVertexCache(part.data(), part.data(), part.size(), n);
      level.parts.push_back(MeshPart{ranges[p].first_vertex, prefix[k][p],
                                     static_cast<uint32_t>(level.indices.size()),
                                     static_cast<uint32_t>(part.size()), ranges[p].material});
      level.indices.insert(level.indices.end(), part.begin(), part.end());
    }
    mesh.levels.push_back(std::move(level));
  }
  return order;
}

}  // namespace gazelight::scene
