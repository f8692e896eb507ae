// View-dependent level of detail: per eye and per frame, the level each object is drawn at, chosen
// in one pass over structure-of-arrays data like the light controllers.
//
// An object's level follows two measures of its bounding sphere, whichever asks for the coarser
// level: its eccentricity (the angle between the gaze — the eye's view axis — and the sphere's
// nearest edge: the `dsc` measure of the gaze factor, at the edge rather than the centre) and its
// radius on the eye's image in pixels. The bounds are the scene's "lod" settings
// (scene::LodSettings). A level changes only when its bound is passed by the hysteresis fraction,
// so a still head never makes a level flip.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gazelight/scene/scene.hpp"

namespace gazelight::engine {

/// What one select() did, for benchmarks and tests.
struct LodCounts {
  /// Objects drawn at each level (0 = full detail).
  uint32_t at_level[4] = {0, 0, 0, 0};
  /// Objects whose level differs from the previous select().
  uint32_t changed = 0;
  /// Objects whose bounding sphere lay wholly outside the view frustum (cull_outside_view()).
  uint32_t outside_view = 0;
};

class LodSelector {
 public:
  LodSelector() = default;
  /// Bounding spheres and level counts of `scene`'s objects, and its settings. Every object starts
  /// at level 0.
  explicit LodSelector(const scene::Scene& scene);

  /// Off: every object at level 0 (select() still counts). On when the scene's levels are chosen
  /// per frame (scene::LodSettings::enabled: a top-level "lod", or an object listing its own).
  void set_enabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }

  /// Chooses every object's level for an eye with world → camera matrix `view` (rigid: rotation and
  /// translation) and `focal_px` (pixels per unit of tangent on the eye's image: projection[1][1] ×
  /// height / 2), objects placed by `object_worlds` (indexed by object). Allocates nothing.
  LodCounts select(const glm::mat4& view, float focal_px, std::span<const glm::mat4> object_worlds);

  /// Marks the objects whose bounding sphere, as placed by the last select(), lies wholly outside
  /// one plane of the frustum of `projection` (camera → clip): no triangle of theirs can reach a
  /// pixel, so they need not be lit, transformed or set up. Adds their number to `counts`. The
  /// image is the same with or without it. Allocates nothing.
  void cull_outside_view(const glm::mat4& projection, LodCounts& counts);
  /// Whether `object` was outside the view in the last cull_outside_view() (false before the first).
  bool outside_view(uint32_t object) const { return outside_view_[object] != 0; }

  /// The level of `object` from the last select() (0 before the first).
  int level(uint32_t object) const { return level_[object]; }
  /// Whether the whole bounding sphere of `object` lay, in the last select(), farther from the view
  /// axis than the angle whose tangent squared is `tan_squared` (on or off).
  bool beyond(uint32_t object, float tan_squared) const {
    return eccentricity_tan_squared_[object] > tan_squared;
  }
  size_t object_count() const { return level_.size(); }

 private:
  bool enabled_ = false;
  scene::LodSettings settings_;
  // Per object: the mesh's bounding sphere (local), its coarsest level, the last unbiased choice
  // (kept for the hysteresis) and the level drawn.
  std::vector<float> local_x_, local_y_, local_z_, local_radius_;
  std::vector<uint8_t> max_level_, choice_, level_;
  // Per frame, camera space: centre and radius.
  std::vector<float> x_, y_, z_, radius_;
  // Per frame: tan² of the eccentricity of the sphere's nearest edge (0 when the eye is inside).
  std::vector<float> eccentricity_tan_squared_;
  std::vector<uint8_t> outside_view_;
  // tan² of the eccentricity bounds and the radius bounds, each shifted by ± the hysteresis: the
  // bounds to go coarser ([0]) and to come back finer ([1]).
  float coarser_tan_[3] = {}, finer_tan_[3] = {};
  float coarser_px_[3] = {}, finer_px_[3] = {};
  // The bounds themselves: the first select() after start (or after being off) takes the level
  // they give, so that the hysteresis then holds it from both sides.
  float exact_tan_[3] = {}, exact_px_[3] = {};
  bool primed_ = false;
};

}  // namespace gazelight::engine
