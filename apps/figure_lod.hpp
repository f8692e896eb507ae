// `gazelight figure lod --out DIR`: the city's levels of detail as the gaze sweeps (each object in
// the colour of its level) and a foveated frame next to the full-resolution one, inset outlined.
#pragma once

#include <string>

namespace gazelight::apps {

/// Writes DIR/figure_lod_levels.png and DIR/figure_lod_foveation.png from the scene file
/// `scene_path` (the city); returns the exit code.
int write_lod_figures(const std::string& scene_path, const std::string& out_dir);

}  // namespace gazelight::apps
