// The `gazelight vdl-eval` request: a camera, lights with view-dependent controllers and luminous
// objects, read from JSON (schema in docs/view-dependent-lighting.md) into the controllers'
// structure-of-arrays sets.
#pragma once

#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/lighting/view_dependent.hpp"

namespace gazelight::scene {

struct VdlRequest {
  lighting::ViewerCamera camera;
  lighting::GazeLightSet gaze_lights;
  lighting::BeamLampSet beam_lamps;
  lighting::LuminousObjectSet luminous;

  /// The request's "lights" in input order: which set each went to and its index there.
  struct LightRef {
    bool beam = false;
    size_t index = 0;
  };
  std::vector<LightRef> lights;
};

/// Parses a request. `source` names the input in errors ("<stdin>" or a file name); every error
/// names the JSON path and what was wrong.
Result<VdlRequest> parse_vdl_request(const std::string& text, const std::string& source);

}  // namespace gazelight::scene
