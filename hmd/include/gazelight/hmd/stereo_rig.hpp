// The stereo rig: one camera per eye from the head pose, the IPD and the profile's FOV.
//
// Eyes sit ±IPD/2 along the head's right axis with parallel view axes (no toe-in, which would
// give vertical parallax); each eye's symmetric frustum has the profile's horizontal and
// vertical FOV.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "gazelight/hmd/camera.hpp"
#include "gazelight/hmd/profile.hpp"

namespace gazelight::hmd {

enum class Eye : uint8_t { kLeft, kRight, kCentre };

/// Head pose in the world: the point midway between the eyes and the rotation head → world
/// (head axes as Camera's: looks along −z, +y up, +x right).
struct HeadPose {
  glm::vec3 position{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
};

class StereoRig {
 public:
  /// Takes FOV and IPD from the profile.
  explicit StereoRig(const HmdProfile& profile, float near_plane = 0.1f, float far_plane = 1000.0f);
  StereoRig(FieldOfView fov, double ipd_m, float near_plane = 0.1f, float far_plane = 1000.0f);

  /// The camera of `eye` for a head at `head`.
  Camera eye_camera(Eye eye, const HeadPose& head) const;
  double ipd_m() const { return ipd_m_; }

 private:
  FieldOfView fov_;
  double ipd_m_;
  float near_plane_;
  float far_plane_;
};

}  // namespace gazelight::hmd
