// gazelight_stereo_for_hmd() (gazelight/gles1/stereo.h): the HMD profile's eyes as GL viewports,
// projections and head → eye offsets, through the same profile and rig facts `gazelight run` uses.
#include "gazelight/gles1/stereo.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gazelight/hmd/profile.hpp"

namespace {

void store(const glm::mat4& m, float (&out)[16]) {
  std::memcpy(out, glm::value_ptr(m), sizeof out);
}

}  // namespace

// NOLINTBEGIN(readability-identifier-naming): the C API's names
extern "C" int gazelight_stereo_for_hmd(const char* hmd, float near_plane, float far_plane,
                                        gazelight_stereo* stereo) {
  if (hmd == nullptr || stereo == nullptr) {
    std::fprintf(stderr, "gazelight stereo: no HMD profile named\n");
    return -1;
  }
  if (!(near_plane > 0.0f && far_plane > near_plane)) {
    std::fprintf(stderr, "gazelight stereo: the depth range must be 0 < near < far (got %g, %g)\n",
                 static_cast<double>(near_plane), static_cast<double>(far_plane));
    return -1;
  }
  const gazelight::Result<gazelight::hmd::HmdProfile> profile = gazelight::hmd::find_profile(hmd);
  if (!profile) {
    std::fprintf(stderr, "gazelight stereo: %s\n", profile.error().message.c_str());
    return -1;
  }
  const gazelight::hmd::HmdProfile& p = *profile;
  const bool side_by_side = p.stereo == gazelight::hmd::StereoMode::kSideBySide;
  stereo->frame_width = gazelight::hmd::scanout_width(p);
  stereo->frame_height = gazelight::hmd::scanout_height(p);
  stereo->frame_sequential = p.stereo == gazelight::hmd::StereoMode::kFrameSequential ? 1 : 0;
  // Symmetric frusta of the profile's field of view, as glFrustum takes them.
  const float right = near_plane * static_cast<float>(std::tan(p.fov.horizontal_deg * M_PI / 360.0));
  const float top = near_plane * static_cast<float>(std::tan(p.fov.vertical_deg * M_PI / 360.0));
  const glm::mat4 projection = glm::frustum(-right, right, -top, top, near_plane, far_plane);
  const float half_ipd = 0.5f * static_cast<float>(p.ipd_m);
  for (int e = 0; e < 2; ++e) {
    gazelight_stereo_eye& eye = stereo->eyes[e];
    eye.viewport[0] = side_by_side ? e * p.eye_width : 0;
    eye.viewport[1] = 0;
    eye.viewport[2] = p.eye_width;
    eye.viewport[3] = p.eye_height;
    store(projection, eye.projection);
    // The left eye sits at −IPD/2 along the head's x axis: the world moves +IPD/2 in its view.
    const float shift =
        p.stereo == gazelight::hmd::StereoMode::kMono ? 0.0f : (e == 0 ? half_ipd : -half_ipd);
    store(glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0.0f, 0.0f)), eye.head_to_eye);
  }
  return 0;
}
// NOLINTEND(readability-identifier-naming)
