// The glare of a bright lamp as the viewer sees it (docs/view-dependent-lighting.md, "Lamp flare"):
// a camera-facing, additive glow mesh at the lamp, rebuilt per eye from the lamp's strength, drawn
// unlit after the scene with neither depth test nor depth write. Its per-vertex colours follow a
// glare profile, strength·gain / (1 + (θ/core)²) at θ degrees from the lamp (a point-spread
// function with the 1/θ² tail of scattered light in the eye), clamped per channel: a stronger lamp
// saturates a wider disc, so amplification blinds and standard lighting leaves a small glow.
// All memory is allocated by the constructor; build() allocates nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"
#include "gazelight/raster/vertex.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"

namespace gazelight::engine {

class LampFlare {
 public:
  /// Rings from the centre to radius_deg, and vertices per ring.
  static constexpr int kRings = 12;
  static constexpr int kSegments = 32;

  explicit LampFlare(const scene::FlareDesc& desc);

  const scene::FlareDesc& desc() const { return desc_; }

  /// The profile's value (before the colour and the clamp) θ degrees from the lamp.
  float profile(float theta_deg, float strength) const;

  /// Fills the vertices for a lamp at `eye_position` (eye space, camera looking down −z) with
  /// `strength`. Returns false (nothing to draw) when the lamp is not in front of the eye or the
  /// strength is not positive.
  bool build(const glm::vec3& eye_position, float strength, const glm::mat4& projection);

  std::span<const raster::ClipVertex> vertices() const { return vertices_; }
  std::span<const uint32_t> indices() const { return indices_; }

 private:
  scene::FlareDesc desc_;
  std::vector<float> ring_deg_;  // angular radius of each ring, denser near the core
  std::vector<raster::ClipVertex> vertices_;
  std::vector<uint32_t> indices_;
};

/// How much of a lamp at clip position `clip` is unoccluded in `depth`: the fraction of five taps
/// (its pixel and four neighbours 2 pixels away) inside `viewport` where nothing nearer than the
/// lamp was drawn. 1 without depth memory; 0 for a lamp behind the eye or off the viewport.
float lamp_visibility(const raster::DepthView& depth, const raster::PixelRect& viewport,
                      const glm::vec4& clip);

}  // namespace gazelight::engine
