// `gazelight figure 3|5|6|lod --out DIR`: the paper's Figures 3, 5 and 6 as PNG panels, and the
// city's levels of detail and foveation (figure_lod.hpp).
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight figure` (declared in cli_app.cpp).
struct FigureOptions {
  /// "3", "5", "6" or "lod".
  std::string figure = "3";
  std::string out_dir = "out/figures";
  std::string
      scenes_dir;  // holds helicopter.json, tv-room.json, city.json; empty: found by name (scene_lookup.hpp)
};

/// Renders the figure's panels and their strip; returns the exit code.
int run_figure(const FigureOptions& options);

}  // namespace gazelight::apps
