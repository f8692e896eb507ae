// The viewer's scripted head path: a recorded or scripted head trace (hmd/tracking/trace.hpp) played
// by time, or the scene camera's fixed pose when the scene names no path.
#pragma once

#include <optional>
#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/stereo_rig.hpp"
#include "gazelight/hmd/tracking/trace.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::engine {

class HeadPath {
 public:
  /// Plays the trace at `trace_path`; an empty path means the scene camera's pose at every time.
  static Result<HeadPath> load(const std::string& trace_path, const scene::SceneCamera& fallback);

  /// Head pose at t seconds from the start of the path (held at the ends). Allocates nothing.
  hmd::HeadPose pose(double t) const;
  /// Length of the path in seconds (0 for a fixed pose).
  double duration_s() const;

 private:
  std::optional<hmd::tracking::PoseTrace> trace_;
  hmd::HeadPose fixed_;
};

}  // namespace gazelight::engine

namespace gazelight::engine {

/// The camera of a head pose with the scene camera's field of view and clip planes.
hmd::Camera head_camera(const hmd::HeadPose& head, const scene::SceneCamera& lens, float aspect);

}  // namespace gazelight::engine
