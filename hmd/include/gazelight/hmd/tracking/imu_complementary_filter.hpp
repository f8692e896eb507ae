// A complementary orientation filter for 9-axis IMUs (gyro, accelerometer, magnetometer), as used
// by the Wrap-920-style USB decoder: the gyro is integrated every report, and the estimate is pulled
// towards the orientation that gravity and the magnetic field imply, with a time constant of
// 1/gain seconds (after Mahony's explicit complementary filter, proportional part only; the
// magnetic correction is restricted to the vertical axis so it cannot tilt the estimate).
//
// World (tracker) frame: +y up (opposite gravity), −z towards magnetic north (the field's
// horizontal part), +x east — gazelight's tracker axes, with azimuth 0 facing magnetic north.
// Body frame: the sensor's x right, y up, z backwards (pose.hpp). The accelerometer at rest
// measures the reaction to gravity, i.e. it points up in the body frame.
#pragma once

#include <optional>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace gazelight::hmd::tracking {

struct ImuFilterGains {
  /// How fast gravity corrects elevation and roll, 1/s (0: never).
  double gravity_per_s = 2.0;
  /// How fast the magnetic field corrects azimuth, 1/s (0: never).
  double heading_per_s = 1.0;
  /// Longest time step integrated at once; a longer gap (dropped reports, re-plug) is clamped.
  double max_step_s = 0.05;
};

/// One IMU reading in the body frame. Accelerometer and magnetometer units do not matter (only
/// their directions are used); the gyro is in radians per second.
struct ImuReading {
  glm::dvec3 gyro_rad_s{0.0};
  glm::dvec3 accel{0.0};
  glm::dvec3 mag{0.0};
};

/// The orientation (body → world) that a measured up direction and magnetic field imply; empty when
/// either is zero or they are parallel (no heading information).
std::optional<glm::dquat> orientation_from_gravity_and_field(const glm::dvec3& accel, const glm::dvec3& mag);

class ImuComplementaryFilter {
 public:
  explicit ImuComplementaryFilter(ImuFilterGains gains = {}) : gains_(gains) {}

  /// Advances the estimate to `time_s` (seconds, increasing). The first reading after construction
  /// or reset() sets the orientation from gravity and the field directly (when they define one).
  const glm::dquat& update(const ImuReading& reading, double time_s);
  /// Forgets the estimate and the last time.
  void reset();
  /// Overrides the current estimate (tests; a known start pose).
  void set_orientation(const glm::dquat& orientation);

  const glm::dquat& orientation() const { return orientation_; }
  bool initialised() const { return initialised_; }

 private:
  ImuFilterGains gains_;
  glm::dquat orientation_{1.0, 0.0, 0.0, 0.0};
  double last_time_s_ = 0.0;
  bool initialised_ = false;
};

}  // namespace gazelight::hmd::tracking
