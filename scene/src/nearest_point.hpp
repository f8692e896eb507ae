// The nearest of a set of points to a query point, through a k-d tree built once: how authored
// levels of detail find, for each of their vertices, the nearest vertex of the full mesh.
// Internal to the scene module.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace gazelight::scene::detail {

class NearestPoint {
 public:
  /// Keeps a view of `points`, which must outlive the search and not change.
  explicit NearestPoint(std::span<const glm::vec3> points);

  /// Index of the point nearest to `query` (Euclidean; the lowest index among equally near ones,
  /// so the answer does not depend on the tree's shape). The set must not be empty.
  uint32_t nearest(const glm::vec3& query) const;

 private:
  void build(size_t first, size_t last);
  void search(size_t first, size_t last, const glm::vec3& query, uint32_t& best, float& best_squared) const;

  std::span<const glm::vec3> points_;
  /// Point indices in tree order: the node of [first, last) is its middle entry, with the points
  /// below it on its split axis before it and those above after it.
  std::vector<uint32_t> order_;
  /// Per node (by its position in order_): the axis it splits.
  std::vector<uint8_t> axis_;
};

}  // namespace gazelight::scene::detail
