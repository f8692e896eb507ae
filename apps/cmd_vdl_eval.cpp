// `gazelight vdl-eval`: the view-dependent controllers' results for one camera, JSON in (stdin or
// --in FILE), JSON out. Schema and defaults: docs/view-dependent-lighting.md.
#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "cmd_vdl_eval.hpp"
#include "gazelight/scene/vdl_request.hpp"
#include "text_input.hpp"

namespace gazelight::apps {
int run_vdl_eval(const VdlEvalOptions& options) {
  const std::string& input_file = options.input_file;
  const Result<std::string> text = read_text_input(input_file);
  if (!text) {
    std::cerr << "vdl-eval: " << text.error().message << "\n";
    return kExitBadInput;
  }
  Result<scene::VdlRequest> parsed = scene::parse_vdl_request(*text, input_name(input_file));
  if (!parsed) {
    std::cerr << "vdl-eval: " << parsed.error().message << "\n";
    return kExitBadInput;
  }
  scene::VdlRequest& request = *parsed;
  // One pass per controller kind over its structure-of-arrays set, as the frame loop runs them.
  lighting::evaluate_gaze_lights(request.camera, request.gaze_lights.inputs(), request.gaze_lights.results());
  lighting::evaluate_beam_lamps(request.camera, request.beam_lamps.inputs(), request.beam_lamps.results());
  const float head_lamp = lighting::evaluate_luminous_objects(request.camera, request.luminous.inputs(),
                                                              request.luminous.visible);

  nlohmann::json lights = nlohmann::json::array();
  for (const scene::VdlRequest::LightRef& ref : request.lights) {
    if (ref.beam) {
      lights.push_back({{"intensity", request.beam_lamps.intensity[ref.index]},
                        {"D", request.beam_lamps.distance_term[ref.index]},
                        {"A", request.beam_lamps.angle_term[ref.index]}});
    } else {
      lights.push_back({{"intensity", request.gaze_lights.intensity[ref.index]},
                        {"factor", request.gaze_lights.factor[ref.index]}});
    }
  }
  const nlohmann::json output = {{"lights", lights}, {"head_lamp", head_lamp}};
  const std::string dumped = output.dump() + "\n";
  std::fwrite(dumped.data(), 1, dumped.size(), stdout);
  return kExitOk;
}

}  // namespace gazelight::apps
