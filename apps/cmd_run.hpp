// `gazelight run NAME|SCENE.json ...`: plays a view-dependent scene on an HMD profile's stereo output and
// writes the per-frame latency report.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// Render threads unless --threads says otherwise: one per core (the eyes in parallel, then tiles
/// within each eye: engine/eye_workers.hpp).
int default_run_threads();

/// The options of `gazelight run` (declared in cli_app.cpp).
struct RunOptions {
  std::string scene_path;  // a scene name or file (scene_lookup.hpp)
  std::string hmd = "v8";
  std::string display;
  std::string tracker;
  std::string stereo;
  std::string out_dir;
  long frames = 0;  // 0: to the end of the head path (or of the tracker's samples)
  bool sync_code = false;
  bool standard_lighting = false;
  /// False (--lod off): every object at full detail, whatever the scene's "lod" says.
  bool level_of_detail = true;
  /// --foveation INSET_DEG[:DIVISOR[:SEAM_PX]] (engine/foveated_eye.hpp); empty: full resolution.
  std::string foveation;
  int threads = default_run_threads();
  std::string video;  // --video DEVICE: live texture on the scene's screen (run_video_source.hpp)
};

/// Plays the scene and writes the reports; returns the exit code.
int run_scene(const RunOptions& options);

}  // namespace gazelight::apps
