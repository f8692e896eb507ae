#include "gazelight/hmd/stereo_rig.hpp"

#include <cmath>

namespace gazelight::hmd {

StereoRig::StereoRig(const HmdProfile& profile, float near_plane, float far_plane)
    : StereoRig(profile.fov, profile.ipd_m, near_plane, far_plane) {}

StereoRig::StereoRig(FieldOfView fov, double ipd_m, float near_plane, float far_plane)
    : fov_(fov), ipd_m_(ipd_m), near_plane_(near_plane), far_plane_(far_plane) {}

Camera StereoRig::eye_camera(Eye eye, const HeadPose& head) const {
  Camera camera;
  const float half_ipd = static_cast<float>(ipd_m_ / 2.0);
  const float side = eye == Eye::kLeft ? -1.0f : (eye == Eye::kRight ? 1.0f : 0.0f);
  const glm::vec3 right_axis = head.orientation * glm::vec3(1.0f, 0.0f, 0.0f);
  camera.position = head.position + right_axis * (side * half_ipd);
  camera.orientation = head.orientation;  // parallel axes
  camera.fov_y_deg = static_cast<float>(fov_.vertical_deg);
  // gluPerspective's aspect is tan(h/2) / tan(v/2): the frustum then spans the horizontal FOV.
  const double half_h = fov_.horizontal_deg * 3.14159265358979323846 / 360.0;
  const double half_v = fov_.vertical_deg * 3.14159265358979323846 / 360.0;
  camera.aspect = static_cast<float>(std::tan(half_h) / std::tan(half_v));
  camera.near_plane = near_plane_;
  camera.far_plane = far_plane_;
  return camera;
}

}  // namespace gazelight::hmd
