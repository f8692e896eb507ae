#include "gazelight/engine/lamp_flare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/trigonometric.hpp>
#include <numbers>

namespace gazelight::engine {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
// Streaks are rotated off the screen axes so they do not line up with the window edges.
constexpr float kRayOffsetRad = 0.26f;
// A streak's centre is this fraction of the glow's centre value, its half width this fraction of
// its length.
constexpr float kRayBrightness = 0.6f;
constexpr float kRayHalfWidth = 0.025f;
constexpr size_t kVerticesPerRay = 4;

size_t glow_vertex_count() {
  return 1 + static_cast<size_t>(LampFlare::kRings) * LampFlare::kSegments;
}

}  // namespace

LampFlare::LampFlare(const scene::FlareDesc& desc) : desc_(desc) {
  // Rings at radius_deg·(k/N)²: most of them where the profile changes fast, near the core.
  for (int k = 1; k <= kRings; ++k) {
    const float u = static_cast<float>(k) / static_cast<float>(kRings);
    ring_deg_.push_back(desc_.radius_deg * u * u);
  }
  vertices_.resize(glow_vertex_count() + static_cast<size_t>(desc_.rays) * kVerticesPerRay);
  const auto at = [](int ring, int segment) {  // ring 0 is the first ring around the centre vertex
    return static_cast<uint32_t>(1 + ring * kSegments + (segment % kSegments));
  };
  for (int s = 0; s < kSegments; ++s) {
    indices_.insert(indices_.end(), {0u, at(0, s), at(0, s + 1)});
  }
  for (int r = 0; r + 1 < kRings; ++r) {
    for (int s = 0; s < kSegments; ++s) {
      indices_.insert(indices_.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1)});
      indices_.insert(indices_.end(), {at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  }
  // Each streak: a thin kite from the centre (bright) through two side points to its tip (dark).
  for (int ray = 0; ray < desc_.rays; ++ray) {
    const auto first =
        static_cast<uint32_t>(glow_vertex_count() + static_cast<size_t>(ray) * kVerticesPerRay);
    indices_.insert(indices_.end(), {first, first + 1, first + 2});
    indices_.insert(indices_.end(), {first, first + 2, first + 3});
  }
}

float LampFlare::profile(float theta_deg, float strength) const {
  const float x = theta_deg / desc_.core_deg;
  // Faded to exactly 0 at the mesh's rim so the glow has no visible edge.
  const float rim = std::max(0.0f, 1.0f - (theta_deg / desc_.radius_deg) * (theta_deg / desc_.radius_deg));
  return strength * desc_.gain / (1.0f + x * x) * rim * rim;
}

bool LampFlare::build(const glm::vec3& eye_position, float strength, const glm::mat4& projection) {
  const float distance = -eye_position.z;
  if (!(distance > 0.0f) || !(strength > 0.0f)) return false;
  const auto vertex = [&](size_t index, float theta_deg, float angle, float value) {
    // On the plane through the lamp facing the eye: offset by distance · tan θ.
    const float r = distance * std::tan(glm::radians(theta_deg));
    const glm::vec3 p = eye_position + glm::vec3(r * std::cos(angle), r * std::sin(angle), 0.0f);
    raster::ClipVertex& v = vertices_[index];
    v.clip = projection * glm::vec4(p, 1.0f);
    v.color = glm::vec4(glm::clamp(desc_.color * value, 0.0f, 1.0f), 1.0f);
    v.secondary = glm::vec3(0.0f);
  };
  const float centre = profile(0.0f, strength);
  vertex(0, 0.0f, 0.0f, centre);
  for (int r = 0; r < kRings; ++r) {
    const float value = profile(ring_deg_[static_cast<size_t>(r)], strength);
    for (int s = 0; s < kSegments; ++s) {
      vertex(1 + static_cast<size_t>(r * kSegments + s), ring_deg_[static_cast<size_t>(r)],
             kTwoPi * static_cast<float>(s) / kSegments, value);
    }
  }
  // Streaks lengthen with √strength: four times the strength, twice the length.
  const float length = std::min(desc_.ray_length_deg * std::sqrt(strength), 80.0f);
  for (int ray = 0; ray < desc_.rays; ++ray) {
    const float angle = kRayOffsetRad + kTwoPi * static_cast<float>(ray) / static_cast<float>(desc_.rays);
    const float side = std::atan2(kRayHalfWidth, 0.25f);
    const size_t first = glow_vertex_count() + static_cast<size_t>(ray) * kVerticesPerRay;
    vertex(first, 0.0f, angle, centre * kRayBrightness);
    vertex(first + 1, 0.25f * length, angle - side, 0.0f);
    vertex(first + 2, length, angle, 0.0f);
    vertex(first + 3, 0.25f * length, angle + side, 0.0f);
  }
  return true;
}

float lamp_visibility(const raster::DepthView& depth, const raster::PixelRect& viewport,
                      const glm::vec4& clip) {
  if (!(clip.w > 0.0f) || std::abs(clip.z) > clip.w) return 0.0f;
  if (depth.values == nullptr) return 1.0f;
  // The same window mapping as the rasterizer (depth range [0, 1], row 0 at the top).
  const float x =
      static_cast<float>(viewport.x) + (clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(viewport.width);
  const float y =
      static_cast<float>(viewport.y) + (0.5f - clip.y / clip.w * 0.5f) * static_cast<float>(viewport.height);
  const uint32_t lamp = raster::depth_to_fixed(clip.z / clip.w * 0.5 + 0.5);
  static constexpr std::array<std::array<int, 2>, 5> kTaps{{{0, 0}, {-2, 0}, {2, 0}, {0, -2}, {0, 2}}};
  int visible = 0;
  for (const auto& tap : kTaps) {
    const int px = static_cast<int>(std::floor(x)) + tap[0];
    const int py = static_cast<int>(std::floor(y)) + tap[1];
    if (px < viewport.x || py < viewport.y || px >= viewport.x + viewport.width ||
        py >= viewport.y + viewport.height || px >= depth.width || py >= depth.height) {
      continue;
    }
    visible += depth.row(py)[px] >= lamp ? 1 : 0;
  }
  return static_cast<float>(visible) / static_cast<float>(kTaps.size());
}

}  // namespace gazelight::engine
