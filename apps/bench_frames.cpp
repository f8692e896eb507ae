#include "bench_frames.hpp"

#include <cmath>

#include <glm/vec3.hpp>

#include "gazelight/engine/head_path.hpp"

namespace gazelight::apps {

double bench_frame_time(const engine::FrameLoop& loop, int index) {
  const double t = static_cast<double>(index) / 60.0;
  const double duration = loop.duration_s();
  return duration > 0.0 ? std::fmod(t, duration) : t;
}

StereoCameras bench_eye_cameras(const engine::FrameLoop& loop, double t, const hmd::HmdProfile& profile) {
  const float aspect = static_cast<float>(profile.eye_width) / static_cast<float>(profile.eye_height);
  const hmd::Camera centre = engine::head_camera(loop.head_path().pose(t), loop.scene().camera, aspect);
  const glm::vec3 offset =
      centre.orientation * glm::vec3(0.5f * static_cast<float>(profile.ipd_m), 0.0f, 0.0f);
  StereoCameras eyes{centre, centre};
  eyes.left.position -= offset;
  eyes.right.position += offset;
  return eyes;
}

}  // namespace gazelight::apps
