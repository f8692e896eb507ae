// `gazelight vdl-eval`: the view-dependent controllers' results for one camera, JSON in, JSON out.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight vdl-eval` (declared in cli_app.cpp).
struct VdlEvalOptions {
  std::string input_file;  // empty: stdin
};

/// Evaluates the controllers and prints their results as JSON; returns the exit code.
int run_vdl_eval(const VdlEvalOptions& options);

}  // namespace gazelight::apps
