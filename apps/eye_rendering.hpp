// How `gazelight run` and `bench` render each eye for an HMD profile: one view, foveated (the
// profile's "foveation" or --foveation), or display-in-display (the profile's two views per eye).
#pragma once

#include <optional>
#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/eye_workers.hpp"
#include "gazelight/hmd/profile.hpp"

namespace gazelight::apps {

struct EyeRendering {
  std::optional<engine::FoveationSettings> foveation;
  std::optional<engine::DisplayInDisplaySettings> display_in_display;
};

/// From the profile and the --foveation option: empty takes the profile's setting, "off" renders
/// at full resolution, INSET[:DIV[:SEAM]] overrides it. Errors (for bad input) say which was wrong.
Result<EyeRendering> eye_rendering_for(const hmd::HmdProfile& profile, const std::string& foveation_option);

/// Applies it to both eyes of `workers` (allocates: at setup only).
Status apply_eye_rendering(engine::EyeWorkers& workers, const EyeRendering& rendering);

}  // namespace gazelight::apps
