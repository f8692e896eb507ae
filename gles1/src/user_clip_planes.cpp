#include "user_clip_planes.hpp"

#include <array>

#include <glm/geometric.hpp>

#include "vertex_interpolation.hpp"

namespace gazelight::gles1 {
namespace {

/// A triangle cut by up to six planes has at most 3 + 6 vertices.
constexpr size_t kMaxPolygon = 9;

struct Polygon {
  std::array<raster::ClipVertex, kMaxPolygon> vertices;
  size_t count = 0;
};

/// Sutherland–Hodgman: the part of `in` on the kept side of `plane`.
void cut(const Polygon& in, const glm::vec4& plane, Polygon& out) {
  out.count = 0;
  for (size_t i = 0; i < in.count; ++i) {
    const raster::ClipVertex& a = in.vertices[i];
    const raster::ClipVertex& b = in.vertices[(i + 1) % in.count];
    const float da = glm::dot(plane, a.clip);
    const float db = glm::dot(plane, b.clip);
    if (da >= 0.0f && out.count < kMaxPolygon) out.vertices[out.count++] = a;
    if ((da >= 0.0f) != (db >= 0.0f) && out.count < kMaxPolygon) {
      out.vertices[out.count++] = interpolated_vertex(a, b, da / (da - db));
    }
  }
}

}  // namespace

void clip_triangles(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> triangles,
                    ClipPlanes planes, std::vector<raster::ClipVertex>& out) {
  Polygon polygon;
  Polygon next;
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    polygon.count = 3;
    for (size_t j = 0; j < 3; ++j) polygon.vertices[j] = vertices[triangles[t + j]];
    for (const glm::vec4& plane : planes.planes) {
      cut(polygon, plane, next);
      std::swap(polygon, next);
      if (polygon.count < 3) break;
    }
    for (size_t j = 1; j + 1 < polygon.count; ++j) {
      out.insert(out.end(), {polygon.vertices[0], polygon.vertices[j], polygon.vertices[j + 1]});
    }
  }
}

void clip_segments(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> segments,
                   ClipPlanes planes, std::vector<raster::ClipVertex>& out) {
  for (size_t k = 0; k + 1 < segments.size(); k += 2) {
    raster::ClipVertex a = vertices[segments[k]];
    raster::ClipVertex b = vertices[segments[k + 1]];
    bool kept = true;
    for (const glm::vec4& plane : planes.planes) {
      const float da = glm::dot(plane, a.clip);
      const float db = glm::dot(plane, b.clip);
      if (da < 0.0f && db < 0.0f) {
        kept = false;
        break;
      }
      if (da < 0.0f) a = interpolated_vertex(a, b, da / (da - db));
      if (db < 0.0f) b = interpolated_vertex(b, a, db / (db - da));
    }
    if (kept) out.insert(out.end(), {a, b});
  }
}

bool point_kept(const raster::ClipVertex& v, ClipPlanes planes) {
  for (const glm::vec4& plane : planes.planes) {
    if (glm::dot(plane, v.clip) < 0.0f) return false;
  }
  return true;
}

}  // namespace gazelight::gles1
