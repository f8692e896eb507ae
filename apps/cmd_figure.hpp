// `gazelight figure 3|5|6 --out DIR`: the paper's Figures 3, 5 and 6 as PNG panels.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight figure` (declared in cli_app.cpp).
struct FigureOptions {
  int figure = 3;
  std::string out_dir = "out/figures";
  std::string scenes_dir;  // holds helicopter.json and tv-room.json; empty: found by name (scene_lookup.hpp)
};

/// Renders the figure's panels and their strip; returns the exit code.
int run_figure(const FigureOptions& options);

}  // namespace gazelight::apps
