#include "nearest_point.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace gazelight::scene::detail {

NearestPoint::NearestPoint(std::span<const glm::vec3> points)
    : points_(points), order_(points.size()), axis_(points.size(), 0) {
  std::iota(order_.begin(), order_.end(), 0u);
  build(0, order_.size());
}

void NearestPoint::build(size_t first, size_t last) {
  if (last - first <= 1) return;
  // Split the longest side of the points' box: flat or thin meshes keep a balanced search.
  glm::vec3 low = points_[order_[first]];
  glm::vec3 high = low;
  for (size_t i = first + 1; i < last; ++i) {
    low = glm::min(low, points_[order_[i]]);
    high = glm::max(high, points_[order_[i]]);
  }
  const glm::vec3 extent = high - low;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const size_t middle = first + (last - first) / 2;
  std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(first),
                   order_.begin() + static_cast<std::ptrdiff_t>(middle),
                   order_.begin() + static_cast<std::ptrdiff_t>(last),
                   [&](uint32_t a, uint32_t b) { return points_[a][axis] < points_[b][axis]; });
  axis_[middle] = static_cast<uint8_t>(axis);
  build(first, middle);
  build(middle + 1, last);
}

uint32_t NearestPoint::nearest(const glm::vec3& query) const {
  uint32_t best = std::numeric_limits<uint32_t>::max();
  float best_squared = std::numeric_limits<float>::infinity();
  search(0, order_.size(), query, best, best_squared);
  return best;
}

void NearestPoint::search(size_t first, size_t last, const glm::vec3& query, uint32_t& best,
                          float& best_squared) const {
  if (first >= last) return;
  const size_t middle = first + (last - first) / 2;
  const uint32_t index = order_[middle];
  const glm::vec3 offset = points_[index] - query;
  const float squared = glm::dot(offset, offset);
  if (squared < best_squared || (squared == best_squared && index < best)) {
    best = index;
    best_squared = squared;
  }
  const int axis = axis_[middle];
  const float across = query[axis] - points_[index][axis];
  const bool below = across < 0.0f;
  search(below ? first : middle + 1, below ? middle : last, query, best, best_squared);
  // The other side can hold a point as near (a tie with a lower index counts) only within the
  // distance found so far of the splitting plane.
  if (across * across <= best_squared) {
    search(below ? middle + 1 : first, below ? last : middle, query, best, best_squared);
  }
}

}  // namespace gazelight::scene::detail
