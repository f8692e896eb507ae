// `gazelight light-eval`: exact per-vertex lighting results, JSON in (stdin or --in FILE), JSON out.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight light-eval` (declared in cli_app.cpp).
struct LightEvalOptions {
  std::string input_file;  // empty: stdin
};

/// Lights the request's vertices and prints the colours as JSON; returns the exit code.
int run_light_eval(const LightEvalOptions& options);

}  // namespace gazelight::apps
