#include "gazelight/lighting/view_dependent.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace gazelight::lighting {

float positive_dot(const glm::vec3& a, const glm::vec3& b) {
  return std::clamp(glm::dot(a, b), 0.0f, 1.0f);
}

float distance_to_screen_centre(const glm::mat4& view, const glm::vec3& world_position) {
  const glm::vec4 p = view * glm::vec4(world_position, 1.0f);
  if (p.z >= 0.0f) return -1.0f;  // beside or behind the viewer
  return std::hypot(p.x, p.y) / -p.z;
}

void evaluate_gaze_lights(const ViewerCamera& camera, const GazeLightsView& lights,
                          const GazeResultsView& results) {
  // Written branch-free over plain arrays so the compiler vectorises it: every light computes both
  // terms and its kind selects which apply.
  const size_t count = lights.kind.size();
  const GazeLightKind* __restrict kind = lights.kind.data();
  const float* __restrict px = lights.position_x.data();
  const float* __restrict py = lights.position_y.data();
  const float* __restrict pz = lights.position_z.data();
  const float* __restrict dx = lights.direction_x.data();
  const float* __restrict dy = lights.direction_y.data();
  const float* __restrict dz = lights.direction_z.data();
  const float* __restrict gain = lights.gain.data();
  const float* __restrict dsc_min = lights.dsc_min.data();
  float* __restrict factor_out = results.factor.data();
  float* __restrict intensity_out = results.intensity.data();
  // Rows x, y, z of the view matrix (GLM is column-major: m[column][row]).
  const glm::mat4& m = camera.view;
  const float r0x = m[0][0], r0y = m[1][0], r0z = m[2][0], r0w = m[3][0];
  const float r1x = m[0][1], r1y = m[1][1], r1z = m[2][1], r1w = m[3][1];
  const float r2x = m[0][2], r2y = m[1][2], r2z = m[2][2], r2w = m[3][2];
  const float cx = camera.direction.x, cy = camera.direction.y, cz = camera.direction.z;
  for (size_t i = 0; i < count; ++i) {
    const float x = r0x * px[i] + r0y * py[i] + r0z * pz[i] + r0w;
    const float y = r1x * px[i] + r1y * py[i] + r1z * pz[i] + r1w;
    const float z = r2x * px[i] + r2y * py[i] + r2z * pz[i] + r2w;
    // dsc = hypot(x, y) / −z; factor_dsc = dsc_min / max(dsc, dsc_min) = dsc_min·(−z) / max(r, dsc_min·(−z)).
    const float radius = std::sqrt(x * x + y * y);
    // In front (z < 0): scaled_min > 0. Beside or behind: the max() keeps the divisor positive and
    // the in_front mask zeroes the result.
    const float scaled_min = dsc_min[i] * -z;
    const float in_front = z < 0.0f ? 1.0f : 0.0f;
    const float foveal = in_front * (scaled_min / std::max(std::max(radius, scaled_min), 1e-30f));
    const float cosine = -(dx[i] * cx + dy[i] * cy + dz[i] * cz);
    const float facing = std::min(std::max(cosine, 0.0f), 1.0f);
    const float is_point = kind[i] == GazeLightKind::kPoint ? 1.0f : 0.0f;
    const float is_directional = kind[i] == GazeLightKind::kDirectional ? 1.0f : 0.0f;
    const float factor = (facing + is_point * (1.0f - facing)) * (foveal + is_directional * (1.0f - foveal));
    factor_out[i] = factor;
    intensity_out[i] = 1.0f + gain[i] * factor;
  }
}

void evaluate_beam_lamps(const ViewerCamera& camera, const BeamLampsView& lamps,
                         const BeamResultsView& results) {
  const size_t count = lamps.position_x.size();
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 position(lamps.position_x[i], lamps.position_y[i], lamps.position_z[i]);
    const glm::vec3 direction(lamps.direction_x[i], lamps.direction_y[i], lamps.direction_z[i]);
    // Distance from the viewer to the beam: to the ray's closest point, or to the lamp itself
    // when the viewer is behind it.
    const glm::vec3 to_viewer = camera.position - position;
    const float along = glm::dot(to_viewer, direction);
    const float distance =
        along <= 0.0f ? glm::length(to_viewer) : glm::length(to_viewer - along * direction);
    float d_term = 0.0f;
    if (distance < lamps.dist_min[i]) {
      d_term = 1.0f;
    } else if (distance <= lamps.dist_max[i]) {
      d_term = (lamps.dist_max[i] - distance) / (lamps.dist_max[i] - lamps.dist_min[i]);
    }
    const float a_term = positive_dot(-direction, camera.direction);
    results.distance_term[i] = d_term;
    results.angle_term[i] = a_term;
    results.intensity[i] = lamps.c0[i] + lamps.c1[i] * d_term + lamps.c2[i] * a_term;
  }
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
    if (!in_view) continue;
    const float a_term = positive_dot(-normal, camera.direction);
    const glm::vec3 to_object = center - camera.position;
    const float distance = glm::length(to_object);
    const float d_term = distance > 0.0f ? positive_dot(to_object / distance, camera.direction) : 1.0f;
    head_lamp += objects.c1[i] * a_term * d_term;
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

LuminousObjectsView LuminousObjectSet::inputs() const {
  return {center_x, center_y, center_z, normal_x, normal_y, normal_z, half_width, half_height, c1};
}

}  // namespace gazelight::lighting
