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

namespace {

// 1/dsc normalised by the foveal radius: 1 inside the fovea, falling off as 1/dsc outside it.
float foveal_factor(const glm::mat4& view, const glm::vec3& position, float dsc_min) {
  const float dsc = distance_to_screen_centre(view, position);
  if (dsc < 0.0f) return 0.0f;
  return dsc_min / std::max(dsc, dsc_min);
}

}  // namespace

void evaluate_gaze_lights(const ViewerCamera& camera, const GazeLightsView& lights,
                          const GazeResultsView& results) {
  const size_t count = lights.kind.size();
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 position(lights.position_x[i], lights.position_y[i], lights.position_z[i]);
    const glm::vec3 direction(lights.direction_x[i], lights.direction_y[i], lights.direction_z[i]);
    float factor = 0.0f;
    switch (lights.kind[i]) {
      case GazeLightKind::kDirectional:
        factor = positive_dot(-direction, camera.direction);
        break;
      case GazeLightKind::kPoint:
        factor = foveal_factor(camera.view, position, lights.dsc_min[i]);
        break;
      case GazeLightKind::kSpot:
        factor = positive_dot(-direction, camera.direction) *
                 foveal_factor(camera.view, position, lights.dsc_min[i]);
        break;
    }
    results.factor[i] = factor;
    results.intensity[i] = 1.0f + lights.gain[i] * factor;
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

}  // namespace gazelight::lighting
