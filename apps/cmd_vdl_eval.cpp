// `gazelight vdl-eval`: the view-dependent controllers' results for one camera, JSON in (stdin or
// --in FILE), JSON out. Schema and defaults: docs/view-dependent-lighting.md.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>

#include "cmd_vdl_eval.hpp"
#include "gazelight/scene/vdl_request.hpp"
#include "text_input.hpp"

namespace gazelight::apps {
int run_vdl_eval(const VdlEvalOptions& options) {
  const std::string& input_file = options.input_file;
  const Result<std::string> text = read_text_input(input_file, platform::kMaxStreamedJsonInputBytes);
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

  // Written as it goes (a request may hold a million lights), in chunks: numbers in their shortest
  // form that reads back as the same float.
  constexpr size_t kOutputChunk = size_t{64} << 10;
  std::string out;
  out.reserve(kOutputChunk + 256);
  auto flush = [&out] {
    std::fwrite(out.data(), 1, out.size(), stdout);
    out.clear();
  };
  auto number = [&out](std::string_view name, float value) {
    char digits[32];
    const auto [end, ec] = std::to_chars(digits, digits + sizeof digits, value);
    out.append("\"").append(name).append("\":");
    // JSON has no NaN or infinity: null, as nlohmann::json writes them.
    if (ec != std::errc() || !std::isfinite(value)) {
      out.append("null");
    } else {
      out.append(digits, end);
    }
  };
  out.append("{\"lights\":[");
  for (size_t i = 0; i < request.lights.size(); ++i) {
    const scene::VdlRequest::LightRef& ref = request.lights[i];
    out.append(i == 0 ? "{" : ",{");
    if (ref.beam) {
      number("intensity", request.beam_lamps.intensity[ref.index]);
      out.append(",");
      number("D", request.beam_lamps.distance_term[ref.index]);
      out.append(",");
      number("A", request.beam_lamps.angle_term[ref.index]);
    } else {
      number("intensity", request.gaze_lights.intensity[ref.index]);
      out.append(",");
      number("factor", request.gaze_lights.factor[ref.index]);
    }
    out.append("}");
    if (out.size() > kOutputChunk) flush();
  }
  out.append("],");
  number("head_lamp", head_lamp);
  out.append("}\n");
  flush();
  return kExitOk;
}

}  // namespace gazelight::apps
