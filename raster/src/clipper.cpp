#include "gazelight/raster/clipper.hpp"

#include <cmath>

namespace gazelight::raster {
namespace {

// The six clip planes as signed distances; a vertex is inside a plane where its distance is >= 0.
enum Plane : int { kNear, kFar, kLeft, kRight, kBottom, kTop, kPlaneCount };

float plane_distance(int plane, const glm::vec4& p) {
  switch (plane) {
    case kNear:
      return p.z + p.w;
    case kFar:
      return p.w - p.z;
    case kLeft:
      return p.x + kGuardBand * p.w;
    case kRight:
      return kGuardBand * p.w - p.x;
    case kBottom:
      return p.y + kGuardBand * p.w;
    default:
      return kGuardBand * p.w - p.y;
  }
}

unsigned outcode(const glm::vec4& p) {
  // The same distances as plane_distance(), written out so the compiler keeps them branch-free.
  // `!(d >= 0)` also marks NaN distances as outside.
  const float band = kGuardBand * p.w;
  return (!(p.z + p.w >= 0.0f) ? 1u << kNear : 0u) | (!(p.w - p.z >= 0.0f) ? 1u << kFar : 0u) |
         (!(p.x + band >= 0.0f) ? 1u << kLeft : 0u) | (!(band - p.x >= 0.0f) ? 1u << kRight : 0u) |
         (!(p.y + band >= 0.0f) ? 1u << kBottom : 0u) | (!(band - p.y >= 0.0f) ? 1u << kTop : 0u);
}

bool finite(const glm::vec4& p) {
  const glm::vec4 zero = p - p;
  return zero.x == 0.0f && zero.y == 0.0f && zero.z == 0.0f && zero.w == 0.0f;
}

// from·(1 − t) + to·t: unlike from + (to − from)·t it cannot overflow for finite inputs of opposite
// sign near FLT_MAX.
template <typename T>
T mix(const T& from, const T& to, float t) {
  return from * (1.0f - t) + to * t;
}

// Puts a clip-space point exactly on `plane`. Interpolation alone loses the plane's coordinate when
// the outside vertex is huge (1e30 swamps kGuardBand·w in float); the other coordinates are kept.
void snap_onto_plane(int plane, glm::vec4& p) {
  switch (plane) {
    case kNear:
      p.z = -p.w;
      return;
    case kFar:
      p.z = p.w;
      return;
    case kLeft:
      p.x = -kGuardBand * p.w;
      return;
    case kRight:
      p.x = kGuardBand * p.w;
      return;
    case kBottom:
      p.y = -kGuardBand * p.w;
      return;
    default:
      p.y = kGuardBand * p.w;
      return;
  }
}

// The point where edge inside → outside crosses `plane`. Always parameterised from the inside
// vertex, so the two triangles sharing a clipped edge compute the very same point (watertight).
ClipVertex intersect(int plane, const ClipVertex& inside, const ClipVertex& outside, float d_inside,
                     float d_outside) {
  const float t = d_inside / (d_inside - d_outside);
  ClipVertex v;
  v.clip = mix(inside.clip, outside.clip, t);
  snap_onto_plane(plane, v.clip);
  v.color = mix(inside.color, outside.color, t);
  v.secondary = mix(inside.secondary, outside.secondary, t);
  v.uv = mix(inside.uv, outside.uv, t);
  v.back_color = mix(inside.back_color, outside.back_color, t);
  v.back_secondary = mix(inside.back_secondary, outside.back_secondary, t);
  v.fog = inside.fog + (outside.fog - inside.fog) * t;
  return v;
}

// One Sutherland–Hodgman pass: keeps the part of `in` on the inside of `plane`.
size_t clip_against(int plane, const ClipVertex* in, size_t count, ClipVertex* out) {
  size_t written = 0;
  for (size_t i = 0; i < count; ++i) {
    const ClipVertex& current = in[i];
    const ClipVertex& next = in[(i + 1) % count];
    const float d_current = plane_distance(plane, current.clip);
    const float d_next = plane_distance(plane, next.clip);
    const bool current_inside = d_current >= 0.0f;
    const bool next_inside = d_next >= 0.0f;
    if (current_inside) out[written++] = current;
    if (current_inside != next_inside) {
      out[written++] = current_inside ? intersect(plane, current, next, d_current, d_next)
                                      : intersect(plane, next, current, d_next, d_current);
    }
  }
  return written;
}

}  // namespace

ClipCode clip_code(const glm::vec4& p) {
  if (!finite(p)) return kClipCodeNotFinite;
  return outcode(p) | (p.w > 0.0f ? 0u : kClipCodeWNotPositive);
}

ClipClass classify_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
  return classify_clip_codes(clip_code(a), clip_code(b), clip_code(c));
}

bool clip_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, ClippedPolygon& out) {
  out.count = 0;
  const ClipClass where = classify_triangle(a.clip, b.clip, c.clip);
  if (where == ClipClass::kOutside) return false;
  out.vertices[0] = a;
  out.vertices[1] = b;
  out.vertices[2] = c;
  if (where == ClipClass::kInside) {
    out.count = 3;
    return true;
  }
  const unsigned crossed = outcode(a.clip) | outcode(b.clip) | outcode(c.clip);

  std::array<ClipVertex, ClippedPolygon::kMaxVertices> scratch;
  ClipVertex* src = out.vertices.data();
  ClipVertex* dst = scratch.data();
  size_t count = 3;
  for (int plane = 0; plane < kPlaneCount && count >= 3; ++plane) {
    if ((crossed & (1u << plane)) == 0) continue;
    count = clip_against(plane, src, count, dst);
    std::swap(src, dst);
  }
  if (count < 3) return false;
  for (size_t i = 0; i < count; ++i) {
    // Rounding in the intersections can leave w at or below zero only for degenerate input.
    if (!finite(src[i].clip) || !(src[i].clip.w > 0.0f)) return false;
  }
  if (src != out.vertices.data()) {
    for (size_t i = 0; i < count; ++i) out.vertices[i] = src[i];
  }
  out.count = count;
  return true;
}

}  // namespace gazelight::raster
