// Built-in HMD profiles and the user-profile JSON reader.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <utility>

#include "gazelight/hmd/profile.hpp"
#include "gazelight/platform/file_input.hpp"
#include "gazelight/platform/json_text.hpp"

namespace gazelight::hmd {
namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double deg) {
  return deg * kPi / 180.0;
}
double degrees(double rad) {
  return rad * 180.0 / kPi;
}

constexpr platform::DisplayTiming dmt(int khz, int h0, int h1, int h2, int h3, int v0, int v1, int v2, int v3,
                                      bool hpos, bool vpos) {
  return {khz, h0, h1, h2, h3, v0, v1, v2, v3, hpos, vpos};
}

// DMT timings from Linux drivers/gpu/drm/drm_edid.c (drm_dmt_modes).
constexpr platform::DisplayTiming kDmt640x480at60 =
    dmt(25175, 640, 656, 752, 800, 480, 490, 492, 525, false, false);
constexpr platform::DisplayTiming kDmt1280x1024at60 =
    dmt(108000, 1280, 1328, 1440, 1688, 1024, 1025, 1028, 1066, true, true);
// One eye's half of DMT 1600x1200@60 (162 MHz, 1600 1664 1856 2160, 1200 1201 1204 1250 +h +v):
// side-by-side doubles it back to the Wide5's single 1600x1200 input.
constexpr platform::DisplayTiming kDmt1600x1200at60Half =
    dmt(81000, 800, 832, 928, 1080, 1200, 1201, 1204, 1250, true, true);
constexpr platform::DisplayTiming kDmt800x600at120Rb =
    dmt(73250, 800, 848, 880, 960, 600, 603, 607, 636, true, false);

HmdProfile make_builtin(std::string name, std::string description, int width, int height, double diagonal,
                        StereoMode stereo, const platform::DisplayTiming& timing) {
  HmdProfile p;
  p.name = std::move(name);
  p.description = std::move(description);
  p.eye_width = width;
  p.eye_height = height;
  p.fov_diagonal_deg = diagonal;
  p.fov = fov_from_diagonal(diagonal, width, height);
  p.stereo = stereo;
  p.input_timing = timing;
  p.input_refresh_hz = timing.refresh_hz();
  return p;
}

// Fakespace Wide5: one 1600x1200 input of four 800x600 views, a narrow (about 90 deg) and a wide
// one per eye; the HMD resamples them for its optics and shows the narrow views in the centre of
// the wide ones (150 deg horizontal field in all). Layout and fields as described on the MTBS3D
// forum's Wide5 review thread (2012): narrow left | narrow right above wide left | wide right.
HmdProfile make_wide5() {
  HmdProfile p;
  p.name = "wide5";
  p.description =
      "Fakespace Wide5: display-in-display, per eye an 800x600 wide view (150 x 130 deg) below an 800x600 "
      "inset view (90 x 74 deg), all four in one 1600x1200 input";
  p.eye_width = 800;
  p.eye_height = 1200;
  p.fov = {150.0, 130.0};
  p.stereo = StereoMode::kSideBySide;
  p.input_timing = kDmt1600x1200at60Half;
  p.input_refresh_hz = kDmt1600x1200at60Half.refresh_hz();
  p.display_in_display = DisplayInDisplay{{90.0, 2.0 * degrees(std::atan(0.75))}};  // 4:3, square pixels
  return p;
}

std::vector<HmdProfile> make_builtins() {
  return {
      make_builtin("v8", "Virtual Research V8: two VGA inputs (one per eye), 640x480 LCDs, 60 deg diagonal",
                   640, 480, 60.0, StereoMode::kSideBySide, kDmt640x480at60),
      make_builtin("v8-1280",
                   "Virtual Research V8 re-engineered with 1280x1024 (5:4) panels, 60 deg diagonal", 1280,
                   1024, 60.0, StereoMode::kSideBySide, kDmt1280x1024at60),
      make_builtin("5dt-800",
                   "5DT HMD 800: one input, frame-sequential stereo, 800x600, 40 deg diagonal; 120 Hz input "
                   "for 60 Hz per eye (DMT 800x600@120 reduced blanking)",
                   800, 600, 40.0, StereoMode::kFrameSequential, kDmt800x600at120Rb),
      make_builtin("z800",
                   "eMagin Z800 3DVisor: one input, frame-sequential stereo, 800x600 OLEDs, 40 deg diagonal; "
                   "driven like the 5DT at 120 Hz (DMT 800x600@120 reduced blanking)",
                   800, 600, 40.0, StereoMode::kFrameSequential, kDmt800x600at120Rb),
      make_wide5(),
  };
}

using Json = nlohmann::json;

constexpr const char* kKnownKeys[] = {"name",
                                      "description",
                                      "eye_width",
                                      "eye_height",
                                      "fov_diagonal_deg",
                                      "fov_horizontal_deg",
                                      "fov_vertical_deg",
                                      "stereo",
                                      "refresh_hz",
                                      "modeline",
                                      "ipd_mm",
                                      "foveation",
                                      "display_in_display"};

Status fail(const std::string& source, const std::string& key, const std::string& what) {
  return Error{source + ": " + (key.empty() ? "" : "/" + key + ": ") + what};
}

/// `root[key]` as a number in [low, high]; `parent` (e.g. "foveation") prefixes the key in errors.
Result<double> number_in(const Json& root, const std::string& source, const char* key, double low,
                         double high, const std::string& parent = "") {
  const std::string where = parent.empty() ? std::string(key) : parent + "/" + key;
  const Json& value = root.at(key);
  if (!value.is_number()) return fail(source, where, "must be a number").error();
  const double x = value.get<double>();
  if (!(x >= low && x <= high)) {
    char range[96];
    std::snprintf(range, sizeof range, "%g is outside [%g, %g]", x, low, high);
    return fail(source, where, range).error();
  }
  return x;
}

Result<int> integer_in(const Json& root, const std::string& source, const char* key, int low, int high,
                       const std::string& parent = "") {
  const std::string where = parent.empty() ? std::string(key) : parent + "/" + key;
  const Json& value = root.at(key);
  if (!value.is_number_integer()) return fail(source, where, "must be an integer").error();
  const int64_t x = value.get<int64_t>();
  if (x < low || x > high) {
    return fail(source, where,
                std::to_string(x) + " is outside [" + std::to_string(low) + ", " + std::to_string(high) + "]")
        .error();
  }
  return static_cast<int>(x);
}

Result<std::string> string_at(const Json& root, const std::string& source, const char* key) {
  const Json& value = root.at(key);
  if (!value.is_string()) return fail(source, key, "must be a string").error();
  return value.get<std::string>();
}

/// The keys of an object-valued profile entry: each known, `required` present.
Status check_keys(const Json& object, const std::string& source, const std::string& key,
                  std::initializer_list<const char*> known, std::initializer_list<const char*> required) {
  if (!object.is_object()) return fail(source, key, "must be an object");
  for (const auto& item : object.items()) {
    bool found = false;
    for (const char* name : known) found = found || item.key() == name;
    if (!found) return fail(source, key + "/" + platform::shorten_for_message(item.key()), "unknown key");
  }
  for (const char* name : required) {
    if (!object.contains(name)) return fail(source, key + "/" + name, "missing (required)");
  }
  return {};
}

Status parse_display_in_display(const Json& value, const std::string& source, HmdProfile& p) {
  const std::string key = "display_in_display";
  if (Status s = check_keys(value, source, key, {"inset_fov_horizontal_deg", "inset_fov_vertical_deg"},
                            {"inset_fov_horizontal_deg", "inset_fov_vertical_deg"});
      !s) {
    return s;
  }
  if (p.stereo != StereoMode::kSideBySide) {
    return fail(source, key, "needs side-by-side stereo (each eye's two views in its half of the input)");
  }
  if (p.eye_height % 2 != 0) {
    return fail(source, "eye_height",
                std::to_string(p.eye_height) + " is odd: a display-in-display eye is two views stacked");
  }
  Result<double> h = number_in(value, source, "inset_fov_horizontal_deg", 1.0, 170.0, key);
  if (!h) return h.error();
  Result<double> v = number_in(value, source, "inset_fov_vertical_deg", 1.0, 170.0, key);
  if (!v) return v.error();
  if (!(*h < p.fov.horizontal_deg && *v < p.fov.vertical_deg)) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the inset's %g x %g deg must be narrower than the wide view's %.1f x %.1f deg", *h, *v,
                  p.fov.horizontal_deg, p.fov.vertical_deg);
    return fail(source, key, text);
  }
  p.display_in_display = DisplayInDisplay{{*h, *v}};
  return {};
}

Status parse_foveation(const Json& value, const std::string& source, HmdProfile& p) {
  const std::string key = "foveation";
  if (Status s = check_keys(value, source, key, {"inset_deg", "periphery_divisor", "seam_px"}, {"inset_deg"});
      !s) {
    return s;
  }
  if (p.display_in_display) {
    return fail(source, key, "a display-in-display profile has its inset display instead");
  }
  ProfileFoveation f;
  Result<double> inset = number_in(value, source, "inset_deg", 1.0, 170.0, key);
  if (!inset) return inset.error();
  f.inset_deg = *inset;
  const double narrowest = std::min(p.fov.horizontal_deg, p.fov.vertical_deg);
  if (!(f.inset_deg < narrowest)) {
    char text[128];
    std::snprintf(text, sizeof text, "an inset of %g deg is not smaller than the eye's %.1f deg field",
                  f.inset_deg, narrowest);
    return fail(source, key + "/inset_deg", text);
  }
  if (value.contains("periphery_divisor")) {
    Result<int> divisor = integer_in(value, source, "periphery_divisor", 2, 4, key);
    if (!divisor) return divisor.error();
    if (*divisor == 3) return fail(source, key + "/periphery_divisor", "must be 2 or 4");
    f.periphery_divisor = *divisor;
  }
  if (value.contains("seam_px")) {
    Result<int> seam = integer_in(value, source, "seam_px", 0, 32, key);
    if (!seam) return seam.error();
    f.seam_px = *seam;
  }
  p.foveation = f;
  return {};
}

}  // namespace

int view_width(const HmdProfile& profile) {
  return profile.eye_width;
}
int view_height(const HmdProfile& profile) {
  return profile.display_in_display ? profile.eye_height / 2 : profile.eye_height;
}

std::string_view stereo_mode_name(StereoMode mode) {
  switch (mode) {
    case StereoMode::kSideBySide:
      return "side-by-side";
    case StereoMode::kFrameSequential:
      return "frame-sequential";
    case StereoMode::kMono:
      return "mono";
  }
  return "?";
}

std::optional<StereoMode> parse_stereo_mode(std::string_view name) {
  for (StereoMode mode : {StereoMode::kSideBySide, StereoMode::kFrameSequential, StereoMode::kMono}) {
    if (stereo_mode_name(mode) == name) return mode;
  }
  return std::nullopt;
}

FieldOfView fov_from_diagonal(double diagonal_deg, int width, int height) {
  const double diagonal_pixels = std::hypot(static_cast<double>(width), static_cast<double>(height));
  const double half_tan = std::tan(radians(diagonal_deg) / 2.0);
  return {2.0 * degrees(std::atan(half_tan * width / diagonal_pixels)),
          2.0 * degrees(std::atan(half_tan * height / diagonal_pixels))};
}

int scanout_width(const HmdProfile& profile) {
  return profile.stereo == StereoMode::kSideBySide ? 2 * profile.eye_width : profile.eye_width;
}
int scanout_height(const HmdProfile& profile) {
  return profile.eye_height;
}

std::optional<platform::DisplayTiming> scanout_timing(const HmdProfile& profile) {
  if (!profile.input_timing) return std::nullopt;
  platform::DisplayTiming t = *profile.input_timing;
  if (profile.stereo == StereoMode::kSideBySide) {
    t.pixel_clock_khz *= 2;
    t.hdisplay *= 2;
    t.hsync_start *= 2;
    t.hsync_end *= 2;
    t.htotal *= 2;
  }
  return t;
}

platform::DisplayRequest display_request(const HmdProfile& profile) {
  platform::DisplayRequest request;
  request.width = scanout_width(profile);
  request.height = scanout_height(profile);
  request.refresh_hz = profile.input_refresh_hz;
  request.timing = scanout_timing(profile);
  return request;
}

double per_eye_refresh_hz(const HmdProfile& profile) {
  return profile.stereo == StereoMode::kFrameSequential ? profile.input_refresh_hz / 2.0
                                                        : profile.input_refresh_hz;
}

double pixels_per_degree(const HmdProfile& profile) {
  return profile.eye_width / profile.fov.horizontal_deg;
}

const std::vector<HmdProfile>& builtin_profiles() {
  static const std::vector<HmdProfile> kProfiles = make_builtins();
  return kProfiles;
}

Result<HmdProfile> find_profile(std::string_view name_or_path) {
  if (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".json") {
    return load_profile_json(std::string(name_or_path));
  }
  std::string names;
  for (const HmdProfile& profile : builtin_profiles()) {
    if (profile.name == name_or_path) return profile;
    names += (names.empty() ? "" : ", ") + profile.name;
  }
  return Error{"unknown HMD profile '" + std::string(name_or_path) + "'; built-in profiles: " + names +
               " (or a user profile FILE.json)"};
}

Result<HmdProfile> load_profile_json(const std::string& path) {
  Result<std::string> text = platform::read_file(path, "HMD profile", platform::kMaxProfileFileBytes);
  if (!text) return text.error();
  return parse_profile_json(*text, path);
}

Result<HmdProfile> parse_profile_json(std::string_view json_text, const std::string& source_name) {
  Result<Json> parsed = platform::parse_json_text(json_text, source_name);
  if (!parsed) return parsed.error();
  const Json root = std::move(parsed).value();
  if (!root.is_object()) return Error{source_name + ": the profile must be a JSON object"};
  for (const auto& item : root.items()) {
    bool known = false;
    for (const char* key : kKnownKeys) known = known || item.key() == key;
    if (!known) return fail(source_name, platform::shorten_for_message(item.key()), "unknown key").error();
  }
  for (const char* key : {"name", "eye_width", "eye_height", "stereo"}) {
    if (!root.contains(key)) return fail(source_name, key, "missing (required)").error();
  }
  HmdProfile p;
  p.source = source_name;
  Result<std::string> name = string_at(root, source_name, "name");
  if (!name) return name.error();
  if (name->empty()) return fail(source_name, "name", "must not be empty").error();
  p.name = *name;
  if (root.contains("description")) {
    Result<std::string> description = string_at(root, source_name, "description");
    if (!description) return description.error();
    p.description = *description;
  }
  Result<int> width = integer_in(root, source_name, "eye_width", 16, 4096);
  if (!width) return width.error();
  Result<int> height = integer_in(root, source_name, "eye_height", 16, 4096);
  if (!height) return height.error();
  p.eye_width = *width;
  p.eye_height = *height;

  const bool has_diagonal = root.contains("fov_diagonal_deg");
  const bool has_h = root.contains("fov_horizontal_deg");
  const bool has_v = root.contains("fov_vertical_deg");
  if (has_diagonal && (has_h || has_v)) {
    return fail(source_name, "fov_diagonal_deg",
                "give either the diagonal or horizontal and vertical FOV, not both")
        .error();
  }
  if (has_diagonal) {
    Result<double> diagonal = number_in(root, source_name, "fov_diagonal_deg", 1.0, 170.0);
    if (!diagonal) return diagonal.error();
    p.fov_diagonal_deg = *diagonal;
    p.fov = fov_from_diagonal(*diagonal, p.eye_width, p.eye_height);
  } else if (has_h && has_v) {
    Result<double> h = number_in(root, source_name, "fov_horizontal_deg", 1.0, 170.0);
    if (!h) return h.error();
    Result<double> v = number_in(root, source_name, "fov_vertical_deg", 1.0, 170.0);
    if (!v) return v.error();
    p.fov = {*h, *v};
  } else {
    return fail(source_name, has_h ? "fov_vertical_deg" : (has_v ? "fov_horizontal_deg" : "fov_diagonal_deg"),
                "missing: give fov_diagonal_deg, or fov_horizontal_deg and fov_vertical_deg")
        .error();
  }

  Result<std::string> stereo = string_at(root, source_name, "stereo");
  if (!stereo) return stereo.error();
  const std::optional<StereoMode> mode = parse_stereo_mode(*stereo);
  if (!mode) {
    return fail(source_name, "stereo", "'" + *stereo + "' is not side-by-side, frame-sequential or mono")
        .error();
  }
  p.stereo = *mode;

  if (root.contains("modeline")) {
    Result<std::string> text = string_at(root, source_name, "modeline");
    if (!text) return text.error();
    Result<platform::DisplayTiming> timing = platform::parse_modeline(*text);
    if (!timing) return fail(source_name, "modeline", timing.error().message).error();
    if (timing->hdisplay != p.eye_width || timing->vdisplay != p.eye_height) {
      return fail(source_name, "modeline",
                  "shows " + std::to_string(timing->hdisplay) + "x" + std::to_string(timing->vdisplay) +
                      " but the eye is " + std::to_string(p.eye_width) + "x" + std::to_string(p.eye_height) +
                      " (the modeline is one input's timing)")
          .error();
    }
    p.input_timing = *timing;
    p.input_refresh_hz = timing->refresh_hz();
  }
  if (root.contains("refresh_hz")) {
    Result<double> refresh = number_in(root, source_name, "refresh_hz", 1.0, 500.0);
    if (!refresh) return refresh.error();
    if (p.input_timing && std::abs(*refresh - p.input_refresh_hz) > 1.0) {
      char text[128];
      std::snprintf(text, sizeof text, "%g Hz disagrees with the modeline's %.2f Hz", *refresh,
                    p.input_refresh_hz);
      return fail(source_name, "refresh_hz", text).error();
    }
    p.input_refresh_hz = *refresh;
  }
  if (root.contains("ipd_mm")) {
    Result<double> ipd = number_in(root, source_name, "ipd_mm", 40.0, 90.0);
    if (!ipd) return ipd.error();
    p.ipd_m = *ipd / 1000.0;
  }
  if (root.contains("display_in_display")) {
    Status read = parse_display_in_display(root.at("display_in_display"), source_name, p);
    if (!read) return read.error();
  }
  if (root.contains("foveation")) {
    Status read = parse_foveation(root.at("foveation"), source_name, p);
    if (!read) return read.error();
  }
  return p;
}

std::string describe_profile(const HmdProfile& p) {
  char line[256];
  std::string text = "name: " + p.name + "\n";
  if (!p.description.empty()) text += "description: " + p.description + "\n";
  text += "source: " + p.source + "\n";
  std::snprintf(line, sizeof line, "per-eye pixels: %dx%d\n", p.eye_width, p.eye_height);
  text += line;
  if (p.fov_diagonal_deg > 0.0) {
    std::snprintf(line, sizeof line, "field of view: %.1f deg diagonal -> %.1f x %.1f deg (H x V, derived)\n",
                  p.fov_diagonal_deg, p.fov.horizontal_deg, p.fov.vertical_deg);
  } else {
    std::snprintf(line, sizeof line, "field of view: %.1f x %.1f deg (H x V)\n", p.fov.horizontal_deg,
                  p.fov.vertical_deg);
  }
  text += line;
  std::snprintf(line, sizeof line, "pixel density: %.1f px/deg\n", pixels_per_degree(p));
  text += line;
  text += "stereo: " + std::string(stereo_mode_name(p.stereo)) + "\n";
  std::snprintf(line, sizeof line, "input refresh: %.2f Hz (%.2f Hz per eye)\n", p.input_refresh_hz,
                per_eye_refresh_hz(p));
  text += line;
  std::snprintf(line, sizeof line, "scan-out: %dx%d\n", scanout_width(p), scanout_height(p));
  text += line;
  if (p.input_timing) text += "input timing: " + p.input_timing->modeline() + "\n";
  if (const auto t = scanout_timing(p); t && p.stereo == StereoMode::kSideBySide) {
    text += "scan-out timing: " + t->modeline() + "\n";
  }
  std::snprintf(line, sizeof line, "interpupillary distance: %.1f mm\n", p.ipd_m * 1000.0);
  text += line;
  if (p.display_in_display) {
    std::snprintf(line, sizeof line,
                  "display in display: per eye a %dx%d inset view (%.1f x %.1f deg) above a %dx%d wide view "
                  "(%.1f x %.1f deg)\n",
                  view_width(p), view_height(p), p.display_in_display->inset_fov.horizontal_deg,
                  p.display_in_display->inset_fov.vertical_deg, view_width(p), view_height(p),
                  p.fov.horizontal_deg, p.fov.vertical_deg);
    text += line;
  }
  if (p.foveation) {
    std::snprintf(line, sizeof line,
                  "foveation: %g deg inset at full resolution, periphery 1/%d, %d px seam\n",
                  p.foveation->inset_deg, p.foveation->periphery_divisor, p.foveation->seam_px);
    text += line;
  }
  return text;
}

}  // namespace gazelight::hmd
