// HMD profiles: panel resolution, field of view, stereo input mode, refresh and video timing.
//
// Built-in profiles come from the devices' published specifications (docs/hmd-setup.md cites
// them); a user profile is read from a JSON file (format in docs/hmd-setup.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/display.hpp"

namespace gazelight::hmd {

/// How the HMD takes its two eye images.
enum class StereoMode : uint8_t {
  /// Both eyes in one scan-out of 2W×H, left half to the left eye (a splitter or one wide mode
  /// feeding the two inputs of a "passive" HMD such as the V8).
  kSideBySide,
  /// Left and right on alternate refreshes ("active" HMDs such as the 5DT HMD 800, eMagin Z800).
  kFrameSequential,
  /// One centred eye on both displays (debugging).
  kMono,
};

std::string_view stereo_mode_name(StereoMode mode);
/// Parses "side-by-side", "frame-sequential" or "mono".
std::optional<StereoMode> parse_stereo_mode(std::string_view name);

/// Horizontal and vertical field of view in degrees.
struct FieldOfView {
  double horizontal_deg = 0.0;
  double vertical_deg = 0.0;
};

/// The horizontal and vertical FOV of a flat panel of width × height pixels (square pixels)
/// whose diagonal subtends `diagonal_deg`: tan(h/2) = tan(d/2)·W/√(W²+H²), likewise for v.
FieldOfView fov_from_diagonal(double diagonal_deg, int width, int height);

/// Foveated rendering asked for by a profile ("foveation"): per eye, the central `inset_deg` (on
/// both axes, centred on the view axis) at full resolution, the rest at 1/`periphery_divisor` per
/// axis, blended across `seam_px` pixels (engine/foveated_eye.hpp).
struct ProfileFoveation {
  double inset_deg = 20.0;
  int periphery_divisor = 2;
  int seam_px = 4;
};

/// A display-in-display HMD ("display_in_display"): each eye's part of the input carries two views
/// of eye_width × eye_height / 2, stacked — the inset display's narrow view on top, the wide
/// display's view (the profile's `fov`) below — both rendered at full resolution from the eye's pose.
struct DisplayInDisplay {
  FieldOfView inset_fov;
};

struct HmdProfile {
  std::string name;
  std::string description;
  /// Pixels of one eye's panel.
  int eye_width = 0;
  int eye_height = 0;
  FieldOfView fov;
  /// The diagonal FOV the profile was specified with (0 when it gave H and V).
  double fov_diagonal_deg = 0.0;
  StereoMode stereo = StereoMode::kSideBySide;
  /// Refresh rate of the HMD's video input (120 for frame-sequential 60 Hz per eye).
  double input_refresh_hz = 60.0;
  /// Video timing of one input (the per-eye mode for side-by-side, the whole input otherwise).
  std::optional<platform::DisplayTiming> input_timing;
  /// Interpupillary distance in metres.
  double ipd_m = 0.064;
  /// Set: the eyes are rendered foveated unless `--foveation` says otherwise.
  std::optional<ProfileFoveation> foveation;
  /// Set: each eye is two views (wide and inset); `fov` is the wide view's.
  std::optional<DisplayInDisplay> display_in_display;
  /// Where the profile came from: "built-in" or the JSON file's path.
  std::string source = "built-in";
};

/// Size of the single scan-out that carries both eyes: 2W×H side-by-side, W×H otherwise.
int scanout_width(const HmdProfile& profile);
int scanout_height(const HmdProfile& profile);
/// The scan-out's video timing: side-by-side doubles the horizontal timing and the pixel clock
/// (the same line and frame rate, twice the pixels per line, as a splitter expects).
std::optional<platform::DisplayTiming> scanout_timing(const HmdProfile& profile);
/// What to ask a display backend for.
platform::DisplayRequest display_request(const HmdProfile& profile);
/// Refreshes per second each eye sees (half the input rate for frame-sequential).
double per_eye_refresh_hz(const HmdProfile& profile);
/// Pixels per degree across the horizontal FOV.
double pixels_per_degree(const HmdProfile& profile);

/// Pixels of one view: the eye, or for a display-in-display profile each of its two views.
int view_width(const HmdProfile& profile);
int view_height(const HmdProfile& profile);

/// The built-in profiles: v8, v8-1280, 5dt-800, z800, wide5.
const std::vector<HmdProfile>& builtin_profiles();
/// A built-in by name, or a user profile when `name_or_path` ends in ".json". Errors list the
/// built-in names.
Result<HmdProfile> find_profile(std::string_view name_or_path);
/// Reads a user profile (docs/hmd-setup.md). Errors name the file and the JSON key.
Result<HmdProfile> load_profile_json(const std::string& path);
/// Parses a user profile from JSON text; `source_name` names it in errors.
Result<HmdProfile> parse_profile_json(std::string_view json_text, const std::string& source_name);

/// Multi-line human-readable description (`gazelight hmd show`).
std::string describe_profile(const HmdProfile& profile);

}  // namespace gazelight::hmd
