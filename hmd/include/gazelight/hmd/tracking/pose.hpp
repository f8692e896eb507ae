// Tracked poses: where a tracker's sensor is and how it is turned, and when it was measured.
//
// The tracker frame (docs/tracking.md): metres, right-handed, +x right, +y up, +z towards the viewer,
// so a sensor at identity orientation looks along −z — the same axes as hmd::Camera, whose
// orientation is also "body → world". The origin is the tracker's reference (the Flock of Birds
// transmitter, or whatever a trace file says). No head-to-eye offset is applied here.
#pragma once

#include <cstdint>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace gazelight::hmd::tracking {

/// Seconds on the monotonic clock (std::chrono::steady_clock) that trackers stamp samples with and
/// that frame timing and prediction compare against.
double monotonic_seconds();

/// One tracker report.
struct PoseSample {
  /// When the report was measured: monotonic seconds for live trackers; for traces, trace time.
  double time_s = 0.0;
  /// Sensor position in the tracker frame, metres.
  glm::dvec3 position_m{0.0, 0.0, 0.0};
  /// Rotation from the sensor's body frame to the tracker frame (unit quaternion).
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  /// Which sensor of a multi-sensor tracker (0-based; Flock of Birds address − 1 in group mode).
  int sensor = 0;
  /// The source's cumulative fault count when this sample was produced.
  std::uint64_t fault_count = 0;
};

/// Head angles in degrees, aviation style: azimuth > 0 turns right, elevation > 0 looks up, roll > 0
/// tilts the right ear down. The rotation is azimuth about the vertical, then elevation about the
/// turned right axis, then roll about the line of sight — the Flock of Birds' azimuth, elevation,
/// roll (Z, Y, X in its x-forward, y-right, z-down frame) expressed in gazelight's axes.
struct EulerDegrees {
  double azimuth = 0.0;
  double elevation = 0.0;
  double roll = 0.0;
};

/// Orientation from head angles.
glm::dquat orientation_from_euler(const EulerDegrees& angles);
/// Head angles of an orientation; azimuth and roll in (−180, 180], elevation in [−90, 90]. At
/// elevation ±90° azimuth and roll are not separable: roll is reported as 0.
EulerDegrees euler_from_orientation(const glm::dquat& orientation);

/// Angle in degrees of the rotation that takes `a` to `b` (0 … 180).
double angle_between_deg(const glm::dquat& a, const glm::dquat& b);

}  // namespace gazelight::hmd::tracking
