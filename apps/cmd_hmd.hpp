// `gazelight hmd list|show|test-pattern`: the HMD profiles and a display wiring check.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight hmd show` (declared in cli_app.cpp).
struct HmdShowOptions {
  std::string name;  // built-in profile name or user profile JSON file
};

/// The options of `gazelight hmd test-pattern` (declared in cli_app.cpp).
struct HmdTestPatternOptions {
  std::string hmd = "v8";
  std::string display = "png:test-pattern";
  int frames = 600;
  bool sync_code = false;
};

/// Each returns the exit code.
int run_hmd_list();
int run_hmd_show(const HmdShowOptions& options);
int run_hmd_test_pattern(const HmdTestPatternOptions& options);

}  // namespace gazelight::apps
