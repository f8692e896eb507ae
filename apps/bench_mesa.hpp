// The Mesa side of `gazelight bench`: the same scene geometry, materials, textures, render states
// and effective lights (after this frame's controllers) drawn through Mesa's fixed-function GL
// (glLight/glMaterial, vertex arrays) with OSMesa, both eyes side by side in one 2W×H buffer.
// Part of gazelight-bench-mesa (bench_mesa_main.cpp), a child process of the bench: llvmpipe and
// softpipe read GALLIUM_DRIVER and LP_NUM_THREADS when the context is created, and only that
// program links OSMesa.
#pragma once

#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/profile.hpp"

namespace gazelight::apps {

struct MesaRunRequest {
  std::string scene_path;
  hmd::HmdProfile profile;
  int warmup_frames = 0;
  /// Measured frames are frames first_frame … first_frame + frames − 1 of the head path.
  int first_frame = 0;
  int frames = 0;
  /// When set, the last frame's side-by-side image is written there (to check what Mesa drew).
  std::string png_path;
};

/// Renders the warm-up frames, then returns each measured stereo frame's milliseconds (from the
/// first GL call to glFinish). Lighting state for every frame is computed before the clock runs.
Result<std::vector<double>> run_mesa_frames(const MesaRunRequest& request);

}  // namespace gazelight::apps
