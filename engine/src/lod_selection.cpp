#include "gazelight/engine/lod_selection.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace gazelight::engine {
namespace {

/// The level a measure asks for against three bounds (`beyond` true: a larger measure is coarser).
int level_for(float measure, const float (&bounds)[3], bool beyond) {
  int level = 0;
  for (const float bound : bounds) level += (beyond ? measure > bound : measure < bound) ? 1 : 0;
  return level;
}

}  // namespace

LodSelector::LodSelector(const scene::Scene& scene) : enabled_(scene.lod.enabled), settings_(scene.lod) {
  const size_t n = scene.objects.size();
  for (const scene::SceneObject& object : scene.objects) {
    const scene::Mesh& mesh = scene.meshes[object.mesh];
    const scene::Bounds bounds = scene::compute_bounds(mesh);
    const glm::vec3 centre = bounds.centre();
    local_x_.push_back(centre.x);
    local_y_.push_back(centre.y);
    local_z_.push_back(centre.z);
    local_radius_.push_back(glm::length(bounds.max - centre));
    max_level_.push_back(static_cast<uint8_t>(std::min<size_t>(mesh.levels.size(), 3)));
  }
  choice_.assign(n, 0);
  level_.assign(n, 0);
  x_.assign(n, 0.0f);
  y_.assign(n, 0.0f);
  z_.assign(n, 0.0f);
  radius_.assign(n, 0.0f);
  eccentricity_tan_squared_.assign(n, 0.0f);
  outside_view_.assign(n, 0);
  const float h = settings_.hysteresis;
  for (size_t k = 0; k < 3; ++k) {
    const float angle = glm::radians(settings_.eccentricity_deg[k]);
    const float up = std::tan(std::min(angle * (1.0f + h), 1.55f));
    const float down = std::tan(angle * (1.0f - h));
    coarser_tan_[k] = up * up;
    finer_tan_[k] = down * down;
    coarser_px_[k] = settings_.radius_px[k] * (1.0f - h);
    finer_px_[k] = settings_.radius_px[k] * (1.0f + h);
    const float exact = std::tan(std::min(angle, 1.55f));
    exact_tan_[k] = exact * exact;
    exact_px_[k] = settings_.radius_px[k];
  }
}

LodCounts LodSelector::select(const glm::mat4& view, float focal_px,
                              std::span<const glm::mat4> object_worlds) {
  LodCounts counts;
  const size_t n = level_.size();
  // Pass 1: bounding spheres into camera space (the radius grows with the largest axis scale). The
  // centre goes through the world matrix and then the view, two matrix-vector products instead of a
  // matrix product; the view is rigid, so the scale is the world matrix's.
  for (size_t i = 0; i < n; ++i) {
    const glm::mat4& world = object_worlds[i];
    const glm::vec4 c = view * (world * glm::vec4(local_x_[i], local_y_[i], local_z_[i], 1.0f));
    const float scale_squared = std::max({glm::dot(glm::vec3(world[0]), glm::vec3(world[0])),
                                          glm::dot(glm::vec3(world[1]), glm::vec3(world[1])),
                                          glm::dot(glm::vec3(world[2]), glm::vec3(world[2]))});
    x_[i] = c.x;
    y_[i] = c.y;
    z_[i] = c.z;
    radius_[i] = local_radius_[i] * std::sqrt(scale_squared);
  }
  // Pass 2: the levels. Eccentricity of the nearest edge as tan²: with a = atan(off-axis / depth)
  // and r = asin(radius / distance), tan(a − r) = (off·d' − radius·depth) / (depth·d' + off·radius),
  // where off = hypot(x, y) and d' = sqrt(distance² − radius²).
  const int bias = settings_.bias;
  for (size_t i = 0; i < n; ++i) {
    const float depth = -z_[i];
    const float off = std::sqrt(x_[i] * x_[i] + y_[i] * y_[i]);
    const float radius = radius_[i];
    const float distance_squared = off * off + depth * depth;
    const float radius_squared = radius * radius;
    int lo = 0;  // the finest level the measures allow, going coarser only past the shifted bounds
    int hi = 0;  // the coarsest they allow, coming back finer only past the other shifted bounds
    eccentricity_tan_squared_[i] = 0.0f;
    if (distance_squared > radius_squared) {
      const float tangent_run = std::sqrt(distance_squared - radius_squared);
      const float numerator = off * tangent_run - radius * depth;
      const float denominator = depth * tangent_run + off * radius;
      // Past 90° from the gaze (denominator ≤ 0) the edge is as eccentric as it gets.
      const float ecc_tan_squared =
          numerator <= 0.0f
              ? 0.0f
              : (denominator <= 0.0f ? 1e30f : (numerator * numerator) / (denominator * denominator));
      eccentricity_tan_squared_[i] = ecc_tan_squared;
      const float radius_px = depth > 0.0f ? radius * focal_px / depth : 1e30f;
      lo = std::max(level_for(ecc_tan_squared, coarser_tan_, true), level_for(radius_px, coarser_px_, false));
      hi = std::max(level_for(ecc_tan_squared, finer_tan_, true), level_for(radius_px, finer_px_, false));
      if (!primed_) {
        lo = hi =
            std::max(level_for(ecc_tan_squared, exact_tan_, true), level_for(radius_px, exact_px_, false));
      }
    }
    if (!enabled_) lo = hi = 0;
    const int choice = std::clamp(static_cast<int>(choice_[i]), lo, hi);
    choice_[i] = static_cast<uint8_t>(choice);
    const auto level =
        enabled_ ? static_cast<uint8_t>(std::clamp(choice + bias, 0, static_cast<int>(max_level_[i])))
                 : uint8_t{0};
    counts.changed += level != level_[i] ? 1 : 0;
    level_[i] = level;
    ++counts.at_level[level];
  }
  primed_ = enabled_;  // turned off, the next select() on starts afresh
  return counts;
}

void LodSelector::cull_outside_view(const glm::mat4& projection, LodCounts& counts) {
  // The frustum's six planes in camera space, from the rows of the projection (a point is inside
  // where −w ≤ x, y, z ≤ w): w ± x, w ± y, w ± z, each as (normal, offset) with a unit normal.
  const auto row = [&](int r) {
    return glm::vec4(projection[0][r], projection[1][r], projection[2][r], projection[3][r]);
  };
  const glm::vec4 w = row(3);
  glm::vec4 planes[6] = {w + row(0), w - row(0), w + row(1), w - row(1), w + row(2), w - row(2)};
  for (glm::vec4& plane : planes) {
    const float length = glm::length(glm::vec3(plane));
    plane = length > 0.0f ? plane / length : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  }
  const size_t n = level_.size();
  uint32_t outside = 0;
  for (size_t i = 0; i < n; ++i) {
    // The sphere's nearest signed distance to the six planes, branch-free so that it vectorises.
    float nearest = 1e30f;
    for (const glm::vec4& p : planes)
      nearest = std::min(nearest, p.x * x_[i] + p.y * y_[i] + p.z * z_[i] + p.w);
    // NaN compares false: an object with a broken transform is drawn (and dropped by the clipper).
    // A margin of 1e-4 of the radius keeps rounding in the centre's transform from dropping an
    // object that touches the frustum.
    const bool beyond_a_plane = nearest < -1.0001f * radius_[i];
    outside_view_[i] = beyond_a_plane ? 1 : 0;
    outside += beyond_a_plane ? 1 : 0;
  }
  counts.outside_view += outside;
}

}  // namespace gazelight::engine
