#include "point_line_quads.hpp"

#include <GLES/gl.h>

#include <cmath>

#include "vertex_interpolation.hpp"

namespace gazelight::gles1 {
namespace {

/// How far a segment moves back along its direction, in pixels of its major axis: half a pixel
/// (the diamond-exit rule draws the pixel whose diamond a segment leaves, half a pixel behind
/// where the rectangle over the segment would), less the raster's subpixel (1/256), so that an end
/// on the subpixel grid does not tie with a pixel centre.
constexpr float kBackShift = 0.5f - 1.0f / 256.0f;

/// `v` moved by (dx, dy) window pixels (GL's y up), at its own depth and w.
raster::ClipVertex offset(const raster::ClipVertex& v, float dx, float dy, QuadViewport viewport) {
  raster::ClipVertex moved = v;
  moved.clip.x += 2.0f * dx / viewport.width * v.clip.w;
  moved.clip.y += 2.0f * dy / viewport.height * v.clip.w;
  return moved;
}

void append_quad(const raster::ClipVertex (&corners)[4], std::vector<raster::ClipVertex>& out) {
  out.insert(out.end(), {corners[0], corners[1], corners[2], corners[0], corners[2], corners[3]});
}

bool inside_clip_volume(const glm::vec4& c) {
  return c.w > 0.0f && std::fabs(c.x) <= c.w && std::fabs(c.y) <= c.w && std::fabs(c.z) <= c.w;
}

}  // namespace

void append_point_quads(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> order,
                        std::span<const float> sizes, QuadViewport viewport,
                        std::vector<raster::ClipVertex>& out) {
  for (size_t i = 0; i < order.size(); ++i) {
    const raster::ClipVertex& v = vertices[order[i]];
    if (!inside_clip_volume(v.clip)) continue;
    const float half = 0.5f * sizes[i];
    const raster::ClipVertex corners[4] = {offset(v, -half, -half, viewport),
                                           offset(v, half, -half, viewport), offset(v, half, half, viewport),
                                           offset(v, -half, half, viewport)};
    append_quad(corners, out);
  }
}

void append_line_quads(std::span<const raster::ClipVertex> vertices, std::span<const uint32_t> segments,
                       float width, bool flat, QuadViewport viewport, std::vector<raster::ClipVertex>& out) {
  const float half = 0.5f * width;
  for (size_t k = 0; k + 1 < segments.size(); k += 2) {
    raster::ClipVertex a = vertices[segments[k]];
    raster::ClipVertex b = vertices[segments[k + 1]];
    if (flat) a.color = b.color;
    // The near plane (z ≥ −w) first: the window offsets below need both ends in front of the eye.
    const float da = a.clip.z + a.clip.w;
    const float db = b.clip.z + b.clip.w;
    if (da < 0.0f && db < 0.0f) continue;
    if (da < 0.0f) a = interpolated_vertex(a, b, da / (da - db));
    if (db < 0.0f) b = interpolated_vertex(b, a, db / (db - da));
    if (a.clip.w <= 0.0f || b.clip.w <= 0.0f) continue;
    // The segment in window pixels.
    const float ax = a.clip.x / a.clip.w * 0.5f * viewport.width;
    const float ay = a.clip.y / a.clip.w * 0.5f * viewport.height;
    const float dx = b.clip.x / b.clip.w * 0.5f * viewport.width - ax;
    const float dy = b.clip.y / b.clip.w * 0.5f * viewport.height - ay;
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    const float major = x_major ? std::fabs(dx) : std::fabs(dy);
    if (major == 0.0f) continue;  // a zero-length segment covers no pixel
    // Both ends move back along the segment by the same window distance, taken through the clip
    // coordinates so that depth and every attribute move with them (perspective-correct): window
    // fraction s of the segment is clip parameter s·wa / ((1 − s)·wb + s·wa).
    const float back = kBackShift / major;
    auto clip_parameter = [&](float s) {
      const float denominator = (1.0f - s) * b.clip.w + s * a.clip.w;
      return denominator > 0.0f ? s * a.clip.w / denominator : s;
    };
    const raster::ClipVertex start = interpolated_vertex(a, b, clip_parameter(-back));
    const raster::ClipVertex end = interpolated_vertex(a, b, clip_parameter(1.0f - back));
    // The column of an x-major segment is vertical, of a y-major one horizontal.
    const float side_x = x_major ? 0.0f : half;
    const float side_y = x_major ? half : 0.0f;
    auto column_quad = [&](const raster::ClipVertex& from, const raster::ClipVertex& to) {
      const raster::ClipVertex corners[4] = {
          offset(from, -side_x, -side_y, viewport), offset(to, -side_x, -side_y, viewport),
          offset(to, side_x, side_y, viewport), offset(from, side_x, side_y, viewport)};
      append_quad(corners, out);
    };
    if (back >= 1.0f) {
      column_quad(start, end);  // shorter than the shift
    } else {
      // The part before `a` is a quad of its own, so that the colours extended past `a` (clamped
      // at that vertex) reach no further than it: the rest interpolates between true vertices.
      column_quad(start, a);
      column_quad(a, end);
    }
  }
}

void assemble_segments(unsigned mode, size_t count, std::vector<uint32_t>& out) {
  out.clear();
  auto add = [&](size_t a, size_t b) {
    out.push_back(static_cast<uint32_t>(a));
    out.push_back(static_cast<uint32_t>(b));
  };
  if (mode == GL_LINES) {
    for (size_t i = 0; i + 1 < count; i += 2) add(i, i + 1);
    return;
  }
  for (size_t i = 0; i + 1 < count; ++i) add(i, i + 1);
  if (mode == GL_LINE_LOOP && count >= 2) add(count - 1, 0);
}

}  // namespace gazelight::gles1
