#include "eye_rendering.hpp"

namespace gazelight::apps {

Result<EyeRendering> eye_rendering_for(const hmd::HmdProfile& profile, const std::string& foveation_option) {
  EyeRendering rendering;
  if (profile.display_in_display) {
    if (!foveation_option.empty() && foveation_option != "off") {
      return Error{"--foveation " + foveation_option + ": HMD '" + profile.name +
                   "' is display-in-display: its inset display shows the centre at full resolution"};
    }
    const hmd::FieldOfView& inset = profile.display_in_display->inset_fov;
    rendering.display_in_display = engine::DisplayInDisplaySettings{
        static_cast<float>(inset.horizontal_deg), static_cast<float>(inset.vertical_deg),
        static_cast<float>(profile.fov.horizontal_deg), static_cast<float>(profile.fov.vertical_deg)};
    return rendering;
  }
  if (foveation_option == "off") return rendering;
  if (!foveation_option.empty()) {
    Result<engine::FoveationSettings> parsed = engine::parse_foveation(foveation_option);
    if (!parsed) return parsed.error();
    rendering.foveation = *parsed;
  } else if (profile.foveation) {
    engine::FoveationSettings settings;
    settings.inset_deg = static_cast<float>(profile.foveation->inset_deg);
    settings.periphery_divisor = profile.foveation->periphery_divisor;
    settings.seam_px = profile.foveation->seam_px;
    rendering.foveation = settings;
  }
  if (rendering.foveation) {
    const double narrowest = std::min(profile.fov.horizontal_deg, profile.fov.vertical_deg);
    if (!(rendering.foveation->inset_deg < narrowest)) {
      return Error{"foveation: an inset of " + std::to_string(rendering.foveation->inset_deg).substr(0, 5) +
                   " deg is not smaller than HMD '" + profile.name + "''s " +
                   std::to_string(narrowest).substr(0, 5) + " deg field"};
    }
  }
  return rendering;
}

Status apply_eye_rendering(engine::EyeWorkers& workers, const EyeRendering& rendering) {
  if (Status s = workers.set_display_in_display(rendering.display_in_display); !s) return s;
  return workers.set_foveation(rendering.foveation);
}

}  // namespace gazelight::apps
