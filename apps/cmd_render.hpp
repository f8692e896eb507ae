// `gazelight render NAME|SCENE.json --out FILE.png`: renders one frame of a scene headless.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight render` (declared in cli_app.cpp).
struct RenderOptions {
  std::string scene_path;  // a scene name or file (scene_lookup.hpp)
  std::string out_path;
  int width = 640;
  int height = 480;
  std::string format = "rgba8888";
  std::string lighting = "float";
};

/// Renders the frame and writes the PNG; returns the exit code.
int run_render(const RenderOptions& options);

}  // namespace gazelight::apps
