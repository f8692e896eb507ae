#include "gazelight/hmd/tracking/imu_complementary_filter.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace gazelight::hmd::tracking {
namespace {

constexpr glm::dvec3 kWorldUp{0.0, 1.0, 0.0};
constexpr glm::dvec3 kWorldNorth{0.0, 0.0, -1.0};
// Below this (relative) the vectors carry no usable direction.
constexpr double kTinyLength = 1e-9;

// exp(rotation_vector / 2): the rotation by |v| radians about v.
glm::dquat rotation_from_vector(const glm::dvec3& v) {
  const double angle = glm::length(v);
  if (angle < 1e-12) return glm::normalize(glm::dquat(1.0, v.x * 0.5, v.y * 0.5, v.z * 0.5));
  return glm::angleAxis(angle, v / angle);
}

}  // namespace

std::optional<glm::dquat> orientation_from_gravity_and_field(const glm::dvec3& accel, const glm::dvec3& mag) {
  const double accel_length = glm::length(accel);
  const double mag_length = glm::length(mag);
  if (accel_length < kTinyLength || mag_length < kTinyLength) return std::nullopt;
  const glm::dvec3 up = accel / accel_length;
  const glm::dvec3 horizontal = mag / mag_length - up * glm::dot(up, mag / mag_length);
  const double horizontal_length = glm::length(horizontal);
  if (horizontal_length < 1e-6) return std::nullopt;  // field parallel to gravity: heading unknown
  const glm::dvec3 north = horizontal / horizontal_length;
  // The world axes in body coordinates: y = up, z = −north, x = y × z. The matrix with these
  // columns maps world to body; its transpose is the orientation (body → world).
  const glm::dvec3 world_z = -north;
  const glm::dvec3 world_x = glm::cross(up, world_z);
  const glm::dmat3 world_to_body(world_x, up, world_z);
  return glm::normalize(glm::quat_cast(glm::transpose(world_to_body)));
}

const glm::dquat& ImuComplementaryFilter::update(const ImuReading& reading, double time_s) {
  if (!initialised_) {
    if (auto start = orientation_from_gravity_and_field(reading.accel, reading.mag)) orientation_ = *start;
    initialised_ = true;
    last_time_s_ = time_s;
    return orientation_;
  }
  const double dt = std::clamp(time_s - last_time_s_, 0.0, gains_.max_step_s);
  last_time_s_ = std::max(last_time_s_, time_s);

  glm::dvec3 omega = reading.gyro_rad_s;
  const glm::dquat body_from_world = glm::conjugate(orientation_);
  // Each correction is measured × predicted (body frame): turning by it moves the prediction
  // towards the measurement, proportionally to the sine of the error.
  if (const double length = glm::length(reading.accel); length > kTinyLength) {
    const glm::dvec3 predicted_up = body_from_world * kWorldUp;
    omega += gains_.gravity_per_s * glm::cross(reading.accel / length, predicted_up);
  }
  if (const double length = glm::length(reading.mag); length > kTinyLength) {
    // Heading only: the field's horizontal part (in the world, by the current estimate) against
    // north (−z). Their cross product is vertical, so the magnetic field never tilts the estimate.
    const glm::dvec3 field_world = orientation_ * (reading.mag / length);
    const double horizontal = std::hypot(field_world.x, field_world.z);
    if (horizontal > 1e-6) {
      const glm::dvec3 heading(field_world.x / horizontal, 0.0, field_world.z / horizontal);
      const glm::dvec3 error_world = glm::cross(heading, kWorldNorth);
      omega += gains_.heading_per_s * (body_from_world * error_world);
    }
  }
  orientation_ = glm::normalize(orientation_ * rotation_from_vector(omega * dt));
  return orientation_;
}

void ImuComplementaryFilter::reset() {
  orientation_ = glm::dquat(1.0, 0.0, 0.0, 0.0);
  last_time_s_ = 0.0;
  initialised_ = false;
}

void ImuComplementaryFilter::set_orientation(const glm::dquat& orientation) {
  orientation_ = glm::normalize(orientation);
  initialised_ = true;
}

}  // namespace gazelight::hmd::tracking
