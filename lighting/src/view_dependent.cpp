#include "gazelight/lighting/view_dependent.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "gazelight/core/simd.hpp"

namespace gazelight::lighting {

float positive_dot(const glm::vec3& a, const glm::vec3& b) {
  return std::clamp(glm::dot(a, b), 0.0f, 1.0f);
}

float distance_to_screen_centre(const glm::mat4& view, const glm::vec3& world_position) {
  const glm::vec4 p = view * glm::vec4(world_position, 1.0f);
  if (p.z >= 0.0f) return -1.0f;  // beside or behind the viewer
  return std::hypot(p.x, p.y) / -p.z;
}

// The gaze and beam loops run kLanes lights at a time on explicit vector lanes
// (gazelight/core/simd.hpp): branch-free, each lane selecting its terms (`mask ? a : b`) instead of
// branching. GCC 12 does not auto-vectorise the scalar form even with `__restrict` (it sinks the
// selected computations into branches and then refuses to speculate them), so the lanes make the
// vectorisation explicit and compiler-independent. Every lane does the same IEEE operations in the
// same order as the per-light definition, so the results are those of a scalar loop bit for bit
// (tests/lighting/view_dependent_vector_test.cpp); the last partial group runs with padded lanes.

namespace {

using simd::F32;
using simd::kLanes;
using Mask = simd::I32;  // comparison results: all bits set where true

/// Kind codes of lights [first, first + count) as lanes (padding lanes: 0).
Mask load_kinds(const GazeLightKind* kind, size_t count) {
  Mask codes{};
  for (size_t k = 0; k < count; ++k) codes[k] = static_cast<int32_t>(kind[k]);
  return codes;
}

struct GazeInputs {
  const GazeLightKind* __restrict kind;
  const float* __restrict px;
  const float* __restrict py;
  const float* __restrict pz;
  const float* __restrict dx;
  const float* __restrict dy;
  const float* __restrict dz;
  const float* __restrict gain;
  const float* __restrict dsc_min;
  float* __restrict factor;
  float* __restrict intensity;
};

/// Rows x, y, z of the view matrix (GLM is column-major: m[column][row]) and the view direction.
struct GazeCamera {
  F32 r0x, r0y, r0z, r0w, r1x, r1y, r1z, r1w, r2x, r2y, r2z, r2w, cx, cy, cz;
};

/// Lights [i, i + count), count ≤ kLanes. Inlined so the full groups load and store whole vectors.
[[gnu::always_inline]] inline void gaze_group(const GazeCamera& c, const GazeInputs& in, size_t i,
                                              size_t count) {
  const F32 px = simd::load(in.px + i, count), py = simd::load(in.py + i, count);
  const F32 pz = simd::load(in.pz + i, count);
  const F32 x = c.r0x * px + c.r0y * py + c.r0z * pz + c.r0w;
  const F32 y = c.r1x * px + c.r1y * py + c.r1z * pz + c.r1w;
  const F32 z = c.r2x * px + c.r2y * py + c.r2z * pz + c.r2w;
  // dsc = hypot(x, y) / −z; factor_dsc = dsc_min / max(dsc, dsc_min) = dsc_min·(−z) / max(r, dsc_min·(−z)).
  const F32 radius = simd::sqrt_of(x * x + y * y);
  // In front (z < 0): scaled_min > 0. Beside or behind: the max() keeps the divisor positive and
  // the select zeroes the result.
  const F32 scaled_min = simd::load(in.dsc_min + i, count) * -z;
  const F32 ratio = scaled_min / simd::max_of(simd::max_of(radius, scaled_min), simd::splat(1e-30f));
  const F32 foveal = simd::select(z < 0.0f, ratio, simd::splat(0.0f));
  const F32 dx = simd::load(in.dx + i, count), dy = simd::load(in.dy + i, count);
  const F32 dz = simd::load(in.dz + i, count);
  const F32 cosine = -(dx * c.cx + dy * c.cy + dz * c.cz);
  const F32 facing = simd::min_of(simd::max_of(cosine, simd::splat(0.0f)), simd::splat(1.0f));
  // Point lights ignore the angle term, directional lights the distance term.
  const Mask kind = load_kinds(in.kind + i, count);
  const F32 angle_term =
      simd::select(kind == static_cast<int32_t>(GazeLightKind::kPoint), simd::splat(1.0f), facing);
  const F32 distance_term =
      simd::select(kind == static_cast<int32_t>(GazeLightKind::kDirectional), simd::splat(1.0f), foveal);
  const F32 factor = angle_term * distance_term;
  simd::store(in.factor + i, factor, count);
  simd::store(in.intensity + i, 1.0f + simd::load(in.gain + i, count) * factor, count);
}

struct BeamInputs {
  const float* __restrict px;
  const float* __restrict py;
  const float* __restrict pz;
  const float* __restrict dx;
  const float* __restrict dy;
  const float* __restrict dz;
  const float* __restrict dist_min;
  const float* __restrict dist_max;
  const float* __restrict c0;
  const float* __restrict c1;
  const float* __restrict c2;
  float* __restrict distance_term;
  float* __restrict angle_term;
  float* __restrict intensity;
};

/// The viewer's position and view direction.
struct BeamCamera {
  F32 ex, ey, ez, cx, cy, cz;
};

[[gnu::always_inline]] inline void beam_group(const BeamCamera& c, const BeamInputs& in, size_t i,
                                              size_t count) {
  const F32 dx = simd::load(in.dx + i, count), dy = simd::load(in.dy + i, count);
  const F32 dz = simd::load(in.dz + i, count);
  // Distance from the viewer to the beam: to the ray's closest point, or to the lamp itself when
  // the viewer is behind it. Both are computed; `along` selects.
  const F32 tx = c.ex - simd::load(in.px + i, count);
  const F32 ty = c.ey - simd::load(in.py + i, count);
  const F32 tz = c.ez - simd::load(in.pz + i, count);
  const F32 along = tx * dx + ty * dy + tz * dz;
  const F32 ox = tx - along * dx, oy = ty - along * dy, oz = tz - along * dz;
  const F32 to_lamp = simd::sqrt_of(tx * tx + ty * ty + tz * tz);
  const F32 to_ray = simd::sqrt_of(ox * ox + oy * oy + oz * oz);
  const F32 distance = simd::select(along <= 0.0f, to_lamp, to_ray);
  // D: 1 inside dist_min, a linear ramp to 0 at dist_max, 0 beyond (the ramp's division runs for
  // every lamp; the selects discard it outside the ramp).
  const F32 dist_min = simd::load(in.dist_min + i, count);
  const F32 dist_max = simd::load(in.dist_max + i, count);
  const F32 ramp = (dist_max - distance) / (dist_max - dist_min);
  const F32 up_to_max = simd::select(distance <= dist_max, ramp, simd::splat(0.0f));
  const F32 d_term = simd::select(distance < dist_min, simd::splat(1.0f), up_to_max);
  // A = dot⁺(−direction, view direction), summed in glm::dot's order.
  const F32 cosine = -dx * c.cx + -dy * c.cy + -dz * c.cz;
  const F32 a_term = simd::min_of(simd::max_of(cosine, simd::splat(0.0f)), simd::splat(1.0f));
  simd::store(in.distance_term + i, d_term, count);
  simd::store(in.angle_term + i, a_term, count);
  const F32 intensity = simd::load(in.c0 + i, count) + simd::load(in.c1 + i, count) * d_term +
                        simd::load(in.c2 + i, count) * a_term;
  simd::store(in.intensity + i, intensity, count);
}

}  // namespace

void evaluate_gaze_lights(const ViewerCamera& camera, const GazeLightsView& lights,
                          const GazeResultsView& results) {
  const size_t count = lights.kind.size();
  const GazeInputs in{lights.kind.data(),        lights.position_x.data(),  lights.position_y.data(),
                      lights.position_z.data(),  lights.direction_x.data(), lights.direction_y.data(),
                      lights.direction_z.data(), lights.gain.data(),        lights.dsc_min.data(),
                      results.factor.data(),     results.intensity.data()};
  const glm::mat4& m = camera.view;
  const GazeCamera c{simd::splat(m[0][0]),
                     simd::splat(m[1][0]),
                     simd::splat(m[2][0]),
                     simd::splat(m[3][0]),
                     simd::splat(m[0][1]),
                     simd::splat(m[1][1]),
                     simd::splat(m[2][1]),
                     simd::splat(m[3][1]),
                     simd::splat(m[0][2]),
                     simd::splat(m[1][2]),
                     simd::splat(m[2][2]),
                     simd::splat(m[3][2]),
                     simd::splat(camera.direction.x),
                     simd::splat(camera.direction.y),
                     simd::splat(camera.direction.z)};
  size_t i = 0;
  for (; i + kLanes <= count; i += kLanes) gaze_group(c, in, i, kLanes);
  if (i < count) gaze_group(c, in, i, count - i);
}

void evaluate_beam_lamps(const ViewerCamera& camera, const BeamLampsView& lamps,
                         const BeamResultsView& results) {
  const size_t count = lamps.position_x.size();
  const BeamInputs in{lamps.position_x.data(),   lamps.position_y.data(),  lamps.position_z.data(),
                      lamps.direction_x.data(),  lamps.direction_y.data(), lamps.direction_z.data(),
                      lamps.dist_min.data(),     lamps.dist_max.data(),    lamps.c0.data(),
                      lamps.c1.data(),           lamps.c2.data(),          results.distance_term.data(),
                      results.angle_term.data(), results.intensity.data()};
  const BeamCamera c{simd::splat(camera.position.x),  simd::splat(camera.position.y),
                     simd::splat(camera.position.z),  simd::splat(camera.direction.x),
                     simd::splat(camera.direction.y), simd::splat(camera.direction.z)};
  size_t i = 0;
  for (; i + kLanes <= count; i += kLanes) beam_group(c, in, i, kLanes);
  if (i < count) beam_group(c, in, i, count - i);
}

glm::vec3 luminous_width_axis(const glm::vec3& normal) {
  const glm::vec3 axis = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), normal);
  const float length = glm::length(axis);
  if (length < 1e-6f) return {1.0f, 0.0f, 0.0f};
  return axis / length;
}

namespace {

// Clip-space polygon of the rectangle, clipped against −w <= x, y, z <= w: at most 4 + 6 vertices.
using ClipPolygon = std::array<glm::vec4, 10>;

float plane_distance(int plane, const glm::vec4& p) {
  const int axis = plane / 2;
  return (plane % 2 == 0) ? p.w + p[axis] : p.w - p[axis];
}

size_t clip_polygon(int plane, const ClipPolygon& in, size_t count, ClipPolygon& out) {
  size_t written = 0;
  for (size_t i = 0; i < count; ++i) {
    const glm::vec4& a = in[i];
    const glm::vec4& b = in[(i + 1) % count];
    const float da = plane_distance(plane, a);
    const float db = plane_distance(plane, b);
    if (da >= 0.0f) out[written++] = a;
    if ((da >= 0.0f) != (db >= 0.0f)) out[written++] = a + (b - a) * (da / (da - db));
  }
  return written;
}

}  // namespace

bool luminous_object_visible(const ViewerCamera& camera, const glm::vec3& center, const glm::vec3& normal,
                             float half_width, float half_height) {
  const glm::vec3 width_axis = luminous_width_axis(normal);
  const glm::vec3 height_axis = glm::normalize(glm::cross(normal, width_axis));
  const glm::mat4 to_clip = camera.projection * camera.view;
  ClipPolygon polygon{};
  const float signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (size_t i = 0; i < 4; ++i) {
    const glm::vec3 corner =
        center + width_axis * (signs[i][0] * half_width) + height_axis * (signs[i][1] * half_height);
    polygon[i] = to_clip * glm::vec4(corner, 1.0f);
  }
  size_t count = 4;
  ClipPolygon scratch{};
  for (int plane = 0; plane < 6 && count > 0; ++plane) {
    count = clip_polygon(plane, polygon, count, scratch);
    polygon = scratch;
  }
  return count > 0;
}

float evaluate_luminous_objects(const ViewerCamera& camera, const LuminousObjectsView& objects,
                                std::span<unsigned char> visible) {
  float head_lamp = 0.0f;
  const size_t count = objects.center_x.size();
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 center(objects.center_x[i], objects.center_y[i], objects.center_z[i]);
    const glm::vec3 normal(objects.normal_x[i], objects.normal_y[i], objects.normal_z[i]);
    const bool in_view =
        luminous_object_visible(camera, center, normal, objects.half_width[i], objects.half_height[i]);
    if (!visible.empty()) visible[i] = in_view ? 1 : 0;
    // The frustum clip above is inherently scalar (a handful of objects per scene); the terms are
    // computed for every object and selected, and the sum keeps its order, so it is unchanged.
    const float a_term = positive_dot(-normal, camera.direction);
    const glm::vec3 to_object = center - camera.position;
    const float distance = glm::length(to_object);
    const float towards = positive_dot(to_object / distance, camera.direction);
    const float d_term = distance > 0.0f ? towards : 1.0f;
    const float term = objects.c1[i] * a_term * d_term;
    head_lamp += in_view ? term : 0.0f;
  }
  return head_lamp;
}

void GazeLightSet::add(GazeLightKind light_kind, const glm::vec3& position, const glm::vec3& direction,
                       float light_gain, float light_dsc_min) {
  const glm::vec3 d = glm::normalize(direction);
  kind.push_back(light_kind);
  position_x.push_back(position.x), position_y.push_back(position.y), position_z.push_back(position.z);
  direction_x.push_back(d.x), direction_y.push_back(d.y), direction_z.push_back(d.z);
  gain.push_back(light_gain), dsc_min.push_back(light_dsc_min);
  factor.push_back(0.0f), intensity.push_back(1.0f);
}

void GazeLightSet::reserve(size_t count) {
  kind.reserve(count);
  for (std::vector<float>* v : {&position_x, &position_y, &position_z, &direction_x, &direction_y,
                                &direction_z, &gain, &dsc_min, &factor, &intensity}) {
    v->reserve(count);
  }
}

GazeLightsView GazeLightSet::inputs() const {
  return {kind, position_x, position_y, position_z, direction_x, direction_y, direction_z, gain, dsc_min};
}

GazeResultsView GazeLightSet::results() {
  return {factor, intensity};
}

void BeamLampSet::add(const glm::vec3& position, const glm::vec3& direction, float lamp_dist_min,
                      float lamp_dist_max, float lamp_c0, float lamp_c1, float lamp_c2) {
  const glm::vec3 d = glm::normalize(direction);
  position_x.push_back(position.x), position_y.push_back(position.y), position_z.push_back(position.z);
  direction_x.push_back(d.x), direction_y.push_back(d.y), direction_z.push_back(d.z);
  dist_min.push_back(lamp_dist_min), dist_max.push_back(lamp_dist_max);
  c0.push_back(lamp_c0), c1.push_back(lamp_c1), c2.push_back(lamp_c2);
  distance_term.push_back(0.0f), angle_term.push_back(0.0f), intensity.push_back(lamp_c0);
}

void BeamLampSet::reserve(size_t count) {
  for (std::vector<float>* v :
       {&position_x, &position_y, &position_z, &direction_x, &direction_y, &direction_z, &dist_min, &dist_max,
        &c0, &c1, &c2, &distance_term, &angle_term, &intensity}) {
    v->reserve(count);
  }
}

BeamLampsView BeamLampSet::inputs() const {
  return {position_x, position_y, position_z, direction_x, direction_y, direction_z,
          dist_min,   dist_max,   c0,         c1,          c2};
}

BeamResultsView BeamLampSet::results() {
  return {distance_term, angle_term, intensity};
}

void LuminousObjectSet::add(const glm::vec3& center, const glm::vec3& normal, float object_half_width,
                            float object_half_height, float object_c1) {
  const glm::vec3 n = glm::normalize(normal);
  center_x.push_back(center.x), center_y.push_back(center.y), center_z.push_back(center.z);
  normal_x.push_back(n.x), normal_y.push_back(n.y), normal_z.push_back(n.z);
  half_width.push_back(object_half_width), half_height.push_back(object_half_height), c1.push_back(object_c1);
  visible.push_back(0);
}

void LuminousObjectSet::reserve(size_t count) {
  for (std::vector<float>* v :
       {&center_x, &center_y, &center_z, &normal_x, &normal_y, &normal_z, &half_width, &half_height, &c1}) {
    v->reserve(count);
  }
  visible.reserve(count);
}

LuminousObjectsView LuminousObjectSet::inputs() const {
  return {center_x, center_y, center_z, normal_x, normal_y, normal_z, half_width, half_height, c1};
}

}  // namespace gazelight::lighting
