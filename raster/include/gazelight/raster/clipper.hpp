// Clipping of triangles in homogeneous clip space.
//
// Near (z = −w) and far (z = +w) are clipped exactly. x and y are clipped only against a guard band
// at ±kGuardBand·w: anything inside it is rasterized and cut to the viewport by the pixel scissor,
// which is exact and cheaper than clipping. With viewports up to kMaxViewportSize pixels at any
// position inside a kMaxTargetSize target, the guard band keeps window coordinates inside
// ±((kGuardBand + 1)/2 · 4096 + 4096) = ±22528 pixels < kMaxCoordinateSubpixels (32768 pixels),
// the bound the edge-function bit budget needs (fixed_point.hpp). A static_assert checks it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "gazelight/raster/fixed_point.hpp"
#include "gazelight/raster/vertex.hpp"

namespace gazelight::raster {

/// Guard band half-width in NDC units.
inline constexpr float kGuardBand = 8.0f;

static_assert((kGuardBand + 1.0f) / 2.0f * kMaxViewportSize + kMaxTargetSize <
                  static_cast<float>(kMaxCoordinateSubpixels >> kSubpixelBits),
              "the guard band must keep window coordinates inside the edge-function bit budget");

/// A convex polygon produced by clipping one triangle: at most 3 + 6 planes = 9 vertices.
struct ClippedPolygon {
  static constexpr size_t kMaxVertices = 9;
  std::array<ClipVertex, kMaxVertices> vertices;
  size_t count = 0;
};

/// Where a triangle lies relative to the clip volume (near, far and the guard band).
enum class ClipClass : uint8_t {
  /// Entirely inside, with finite coordinates and w > 0: draw it as it is.
  kInside,
  /// Nothing to draw: entirely outside one plane, or not finite, or degenerate at w = 0.
  kOutside,
  /// Crosses a plane: clip_triangle() cuts it.
  kCrossing,
};

/// Classifies triangle (a, b, c) by its vertices' outcodes, without clipping.
ClipClass classify_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c);

/// One vertex's part of classify_triangle(): bits 0..5 mark the planes (near, far, left, right,
/// bottom, top) it is outside of, kClipCodeNotFinite a non-finite coordinate and
/// kClipCodeWNotPositive w <= 0. Computed once per vertex, shared by the triangles using it.
using ClipCode = uint32_t;
inline constexpr ClipCode kClipCodePlanes = 0x3Fu;
inline constexpr ClipCode kClipCodeNotFinite = 0x40u;
inline constexpr ClipCode kClipCodeWNotPositive = 0x80u;
ClipCode clip_code(const glm::vec4& p);

/// classify_triangle() from the three vertices' clip codes (the same answer).
constexpr ClipClass classify_clip_codes(ClipCode a, ClipCode b, ClipCode c) {
  const ClipCode any = a | b | c;
  if ((any & kClipCodeNotFinite) != 0) return ClipClass::kOutside;
  if ((a & b & c & kClipCodePlanes) != 0) return ClipClass::kOutside;  // all outside one plane
  if ((any & kClipCodePlanes) != 0) return ClipClass::kCrossing;
  // Inside every plane implies w >= |z| >= 0; w == 0 is the degenerate point at the origin.
  if ((any & kClipCodeWNotPositive) != 0) return ClipClass::kOutside;
  return ClipClass::kInside;
}

/// Clips triangle (a, b, c) against near, far and the guard band. Attributes are interpolated
/// linearly in clip space (which is perspective-correct). Returns false, with count 0, when nothing
/// remains or when a vertex is not finite.
bool clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, ClippedPolygon& out);

}  // namespace gazelight::raster
