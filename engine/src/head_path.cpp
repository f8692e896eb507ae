#include "gazelight/engine/head_path.hpp"

namespace gazelight::engine {

Result<HeadPath> HeadPath::load(const std::string& trace_path, const scene::SceneCamera& fallback) {
  HeadPath path;
  path.fixed_.position = fallback.position;
  path.fixed_.orientation = hmd::look_at_orientation(fallback.position, fallback.target, fallback.up);
  if (trace_path.empty()) return path;
  Result<hmd::tracking::PoseTrace> trace = hmd::tracking::load_trace(trace_path);
  if (!trace.ok()) return trace.error();
  if (trace->samples.empty()) return Error{trace_path + ": head path has no samples"};
  path.trace_ = std::move(trace.value());
  return path;
}

hmd::HeadPose HeadPath::pose(double t) const {
  if (!trace_) return fixed_;
  const hmd::tracking::PoseSample sample = trace_->sample_at(trace_->start_time() + t);
  return hmd::HeadPose{glm::vec3(sample.position_m), glm::quat(sample.orientation)};
}

double HeadPath::duration_s() const {
  return trace_ ? trace_->end_time() - trace_->start_time() : 0.0;
}

}  // namespace gazelight::engine

namespace gazelight::engine {

hmd::Camera head_camera(const hmd::HeadPose& head, const scene::SceneCamera& lens, float aspect) {
  hmd::Camera camera = lens.camera(aspect);
  camera.position = head.position;
  camera.orientation = head.orientation;
  return camera;
}

}  // namespace gazelight::engine
