#include "gazelight/hmd/tracking/pose.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/mat3x3.hpp>

#include "gazelight/hmd/tracking/tracker.hpp"

namespace gazelight::hmd::tracking {

double monotonic_seconds() {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return std::chrono::duration<double>(now).count();
}

glm::dquat orientation_from_euler(const EulerDegrees& angles) {
  // Azimuth turns right: a negative rotation about +y. Elevation lifts the line of sight: positive
  // about the turned +x. Roll lowers the right ear: negative about +z. Intrinsic order azimuth,
  // elevation, roll — the bird's Z, Y, X in its own axes.
  const glm::dvec3 x_axis{1.0, 0.0, 0.0};
  const glm::dvec3 y_axis{0.0, 1.0, 0.0};
  const glm::dvec3 z_axis{0.0, 0.0, 1.0};
  const glm::dquat azimuth = glm::angleAxis(-glm::radians(angles.azimuth), y_axis);
  const glm::dquat elevation = glm::angleAxis(glm::radians(angles.elevation), x_axis);
  const glm::dquat roll = glm::angleAxis(-glm::radians(angles.roll), z_axis);
  return glm::normalize(azimuth * elevation * roll);
}

EulerDegrees euler_from_orientation(const glm::dquat& orientation) {
  const glm::dmat3 rotation = glm::mat3_cast(glm::normalize(orientation));
  const glm::dvec3 right = rotation[0];
  const glm::dvec3 up = rotation[1];
  const glm::dvec3 forward = -rotation[2];
  EulerDegrees angles;
  angles.elevation = glm::degrees(std::asin(std::clamp(forward.y, -1.0, 1.0)));
  const double horizontal = std::hypot(forward.x, forward.z);
  if (horizontal > 1e-9) {
    angles.azimuth = glm::degrees(std::atan2(forward.x, -forward.z));
    angles.roll = glm::degrees(std::atan2(-right.y, up.y));
  } else {
    // Looking straight up or down: the azimuth is carried by the up vector (roll taken as 0).
    const double sign = forward.y > 0.0 ? 1.0 : -1.0;
    angles.azimuth = glm::degrees(std::atan2(-sign * up.x, sign * up.z));
    angles.roll = 0.0;
  }
  if (angles.azimuth <= -180.0) angles.azimuth += 360.0;
  if (angles.roll <= -180.0) angles.roll += 360.0;
  return angles;
}

double angle_between_deg(const glm::dquat& a, const glm::dquat& b) {
  const double dot = std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
  return glm::degrees(2.0 * std::acos(std::clamp(dot, 0.0, 1.0)));
}

const char* health_name(TrackerHealth health) {
  switch (health) {
    case TrackerHealth::starting:
      return "starting";
    case TrackerHealth::ok:
      return "ok";
    case TrackerHealth::stalled:
      return "stalled";
    case TrackerHealth::failed:
      return "failed";
    case TrackerHealth::reconnecting:
      return "reconnecting";
    case TrackerHealth::ended:
      return "ended";
    case TrackerHealth::stopped:
      return "stopped";
  }
  return "unknown";
}

}  // namespace gazelight::hmd::tracking
