#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "gazelight/hmd/profile.hpp"

namespace gazelight::hmd {
namespace {

double half_tan(double deg) {
  return std::tan(deg * std::numbers::pi / 360.0);
}

TEST(HmdProfile, BuiltinsAreTheDocumentedHmds) {
  std::vector<std::string> names;
  for (const HmdProfile& p : builtin_profiles()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"v8", "v8-1280", "5dt-800", "z800", "wide5"}));
}

// The Wide5: one 1600x1200 input of four 800x600 views, each eye an inset view above a wide one.
TEST(HmdProfile, Wide5IsTwoViewsPerEyeInOneInput) {
  Result<HmdProfile> p = find_profile("wide5");
  ASSERT_TRUE(p.ok()) << p.error().message;
  ASSERT_TRUE(p->display_in_display.has_value());
  EXPECT_EQ(view_width(*p), 800);
  EXPECT_EQ(view_height(*p), 600);
  EXPECT_EQ(scanout_width(*p), 1600);
  EXPECT_EQ(scanout_height(*p), 1200);
  EXPECT_DOUBLE_EQ(p->fov.horizontal_deg, 150.0);
  EXPECT_DOUBLE_EQ(p->display_in_display->inset_fov.horizontal_deg, 90.0);
  // Square pixels in the 4:3 inset view: tan(v/2) = 3/4 tan(h/2).
  EXPECT_NEAR(half_tan(p->display_in_display->inset_fov.vertical_deg), 0.75 * half_tan(90.0), 1e-9);
  const std::optional<platform::DisplayTiming> t = scanout_timing(*p);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->hdisplay, 1600);
  EXPECT_EQ(t->vdisplay, 1200);
  EXPECT_EQ(t->pixel_clock_khz, 162000);  // DMT 1600x1200@60
  EXPECT_NEAR(t->refresh_hz(), 60.0, 0.01);
  EXPECT_NE(describe_profile(*p).find("display in display: per eye a 800x600 inset view"), std::string::npos);
  EXPECT_FALSE(p->foveation.has_value());
}

TEST(HmdProfile, UserProfilesMayAskForFoveationOrTwoViewsPerEye) {
  Result<HmdProfile> foveated = parse_profile_json(
      R"({"name": "f", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "side-by-side",
          "foveation": {"inset_deg": 24, "periphery_divisor": 4, "seam_px": 6}})",
      "f.json");
  ASSERT_TRUE(foveated.ok()) << foveated.error().message;
  ASSERT_TRUE(foveated->foveation.has_value());
  EXPECT_DOUBLE_EQ(foveated->foveation->inset_deg, 24.0);
  EXPECT_EQ(foveated->foveation->periphery_divisor, 4);
  EXPECT_EQ(foveated->foveation->seam_px, 6);
  EXPECT_NE(describe_profile(*foveated).find("foveation: 24 deg inset"), std::string::npos);
  Result<HmdProfile> defaults = parse_profile_json(
      R"({"name": "d", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "side-by-side",
          "foveation": {"inset_deg": 20}})",
      "d.json");
  ASSERT_TRUE(defaults.ok()) << defaults.error().message;
  EXPECT_EQ(defaults->foveation->periphery_divisor, 2);
  EXPECT_EQ(defaults->foveation->seam_px, 4);
  Result<HmdProfile> two_views = parse_profile_json(
      R"({"name": "w", "eye_width": 400, "eye_height": 600, "fov_horizontal_deg": 120, "fov_vertical_deg": 100,
          "stereo": "side-by-side",
          "display_in_display": {"inset_fov_horizontal_deg": 60, "inset_fov_vertical_deg": 46}})",
      "w.json");
  ASSERT_TRUE(two_views.ok()) << two_views.error().message;
  EXPECT_EQ(view_height(*two_views), 300);
  EXPECT_DOUBLE_EQ(two_views->display_in_display->inset_fov.vertical_deg, 46.0);
}

// The H×V values quoted in the HMD facts (derived there from the diagonal and 4:3 panels).
TEST(HmdProfile, FourByThreeFovMatchesQuotedValues) {
  const HmdProfile v8 = find_profile("v8").value();
  EXPECT_NEAR(v8.fov.horizontal_deg, 49.6, 0.05);
  EXPECT_NEAR(v8.fov.vertical_deg, 38.2, 0.05);
  const HmdProfile dt = find_profile("5dt-800").value();
  EXPECT_NEAR(dt.fov.horizontal_deg, 32.5, 0.05);
  EXPECT_NEAR(dt.fov.vertical_deg, 24.6, 0.05);
  // Pixel density quoted for the V8: about 12.9 px/deg.
  EXPECT_NEAR(pixels_per_degree(v8), 12.9, 0.05);
}

TEST(HmdProfile, FiveByFourFovKeepsPanelAspectAndDiagonal) {
  const HmdProfile p = find_profile("v8-1280").value();
  const double th = half_tan(p.fov.horizontal_deg);
  const double tv = half_tan(p.fov.vertical_deg);
  EXPECT_NEAR(th / tv, 1280.0 / 1024.0, 1e-9);
  EXPECT_NEAR(th * th + tv * tv, half_tan(60.0) * half_tan(60.0), 1e-9);
  EXPECT_LT(p.fov.horizontal_deg, find_profile("v8").value().fov.horizontal_deg);  // 5:4 is narrower than 4:3
}

TEST(HmdProfile, ScanoutSizesFollowStereoMode) {
  const HmdProfile v8 = find_profile("v8").value();
  EXPECT_EQ(scanout_width(v8), 1280);
  EXPECT_EQ(scanout_height(v8), 480);
  const HmdProfile z800 = find_profile("z800").value();
  EXPECT_EQ(scanout_width(z800), 800);
  EXPECT_EQ(scanout_height(z800), 600);
  EXPECT_NEAR(per_eye_refresh_hz(z800), 60.0, 0.1);
  EXPECT_NEAR(z800.input_refresh_hz, 119.97, 0.05);
}

TEST(HmdProfile, SideBySideScanoutTimingDoublesLine) {
  const HmdProfile v8 = find_profile("v8").value();
  const platform::DisplayTiming eye = *v8.input_timing;
  const platform::DisplayTiming wide = *scanout_timing(v8);
  EXPECT_EQ(wide.hdisplay, 2 * eye.hdisplay);
  EXPECT_EQ(wide.htotal, 2 * eye.htotal);
  EXPECT_EQ(wide.vtotal, eye.vtotal);
  EXPECT_NEAR(wide.refresh_hz(), eye.refresh_hz(), 1e-9);
  EXPECT_NEAR(eye.refresh_hz(), 59.94, 0.01);
  const platform::DisplayRequest request = display_request(v8);
  EXPECT_EQ(request.width, 1280);
  ASSERT_TRUE(request.timing.has_value());
  EXPECT_EQ(request.timing->hdisplay, 1280);
}

TEST(HmdProfile, UnknownNameListsBuiltins) {
  Result<HmdProfile> p = find_profile("v9");
  ASSERT_FALSE(p.ok());
  EXPECT_NE(p.error().message.find("v8, v8-1280, 5dt-800, z800"), std::string::npos) << p.error().message;
}

TEST(HmdProfile, UserProfileWithDiagonalAndModeline) {
  Result<HmdProfile> p = parse_profile_json(R"({
    "name": "lab", "eye_width": 800, "eye_height": 600, "fov_diagonal_deg": 40,
    "stereo": "frame-sequential", "modeline": "73.25 800 848 880 960 600 603 607 636 +hsync -vsync",
    "ipd_mm": 61})",
                                            "lab.json");
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->name, "lab");
  EXPECT_EQ(p->stereo, StereoMode::kFrameSequential);
  EXPECT_NEAR(p->ipd_m, 0.061, 1e-12);
  EXPECT_NEAR(p->fov.horizontal_deg, find_profile("5dt-800")->fov.horizontal_deg, 1e-12);
  EXPECT_EQ(*p->input_timing, *find_profile("5dt-800")->input_timing);
  EXPECT_NEAR(p->input_refresh_hz, p->input_timing->refresh_hz(), 1e-12);
}

TEST(HmdProfile, UserProfileWithHorizontalAndVertical) {
  Result<HmdProfile> p = parse_profile_json(
      R"({"name": "wide", "eye_width": 1024, "eye_height": 768, "fov_horizontal_deg": 70,
          "fov_vertical_deg": 55, "stereo": "mono", "refresh_hz": 75})",
      "wide.json");
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->fov.horizontal_deg, 70.0);
  EXPECT_EQ(p->fov.vertical_deg, 55.0);
  EXPECT_EQ(p->input_refresh_hz, 75.0);
  EXPECT_FALSE(p->input_timing.has_value());
  EXPECT_NEAR(p->ipd_m, 0.064, 1e-12);  // default
}

struct BadProfile {
  const char* json;
  const char* expected;  // part of the error message
};

class HmdProfileErrors : public ::testing::TestWithParam<BadProfile> {};

TEST_P(HmdProfileErrors, NameFileKeyAndProblem) {
  Result<HmdProfile> p = parse_profile_json(GetParam().json, "bad.json");
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message.rfind("bad.json:", 0), 0u) << p.error().message;
  EXPECT_NE(p.error().message.find(GetParam().expected), std::string::npos) << p.error().message;
}

INSTANTIATE_TEST_SUITE_P(
    All, HmdProfileErrors,
    ::testing::Values(
        BadProfile{R"({"name": "x", "eye_width": 640, "eye_height": 480, "stereo": "mono"})",
                   "fov_diagonal_deg: missing"},
        BadProfile{R"({"eye_width": 640})", "/name: missing"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "sbs"})",
            "/stereo: 'sbs' is not"},
        BadProfile{
            R"({"name": "x", "eye_width": 640.5, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono"})",
            "/eye_width: must be an integer"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "fov_vertical_deg": 30})",
            "not both"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 200, "stereo": "mono"})",
            "/fov_diagonal_deg: 200 is outside"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "ipd": 64})",
            "/ipd: unknown key"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "modeline": "40 800 840 968 1056 600 601 605 628"})",
            "shows 800x600 but the eye is 640x480"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "modeline": "25.175 640 656 752 800 480 490 492 525", "refresh_hz": 75})",
            "disagrees"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "foveation": {"inset_deg": 50}})",
            "/foveation/inset_deg: an inset of 50 deg is not smaller than the eye's 38.2 deg field"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "foveation": {"inset_deg": 20, "periphery_divisor": 3}})",
            "/foveation/periphery_divisor: must be 2 or 4"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "foveation": {"inset_deg": 20, "seam": 3}})",
            "/foveation/seam: unknown key"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "foveation": {"seam_px": 3}})",
            "/foveation/inset_deg: missing"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "mono",
                       "foveation": 20})",
            "/foveation: must be an object"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60,
                "stereo": "frame-sequential",
                "display_in_display": {"inset_fov_horizontal_deg": 20, "inset_fov_vertical_deg": 15}})",
            "/display_in_display: needs side-by-side stereo"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 481, "fov_diagonal_deg": 60, "stereo": "side-by-side",
                "display_in_display": {"inset_fov_horizontal_deg": 20, "inset_fov_vertical_deg": 15}})",
            "/eye_height: 481 is odd"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "side-by-side",
                "display_in_display": {"inset_fov_horizontal_deg": 70, "inset_fov_vertical_deg": 15}})",
            "/display_in_display: the inset's 70 x 15 deg must be narrower than the wide view's"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "side-by-side",
                "display_in_display": {"inset_fov_horizontal_deg": 20, "inset_fov_vertical_deg": 15},
                "foveation": {"inset_deg": 10}})",
            "/foveation: a display-in-display profile has its inset display instead"},
        BadProfile{
            R"({"name": "x", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "side-by-side",
                "display_in_display": {"inset_fov_horizontal_deg": 20}})",
            "/display_in_display/inset_fov_vertical_deg: missing"},
        BadProfile{R"({"name": "x", )", "bad.json:1:15: malformed JSON"},
        BadProfile{R"([1, 2])", "must be a JSON object"}));

TEST(HmdProfile, LoadFromFileAndMissingFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "gazelight-hmd-profile-test.json").string();
  {
    std::ofstream out(path);
    out << R"({"name": "file", "eye_width": 640, "eye_height": 480, "fov_diagonal_deg": 60, "stereo": "side-by-side"})";
  }
  Result<HmdProfile> p = find_profile(path);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->source, path);
  EXPECT_EQ(scanout_width(*p), 1280);
  std::filesystem::remove(path);
  Result<HmdProfile> missing = find_profile(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(path), std::string::npos);
}

TEST(HmdProfile, DescriptionNamesTheFacts) {
  const std::string text = describe_profile(find_profile("v8").value());
  EXPECT_NE(text.find("640x480"), std::string::npos) << text;
  EXPECT_NE(text.find("side-by-side"), std::string::npos) << text;
  EXPECT_NE(text.find("scan-out: 1280x480"), std::string::npos) << text;
  EXPECT_NE(text.find("25.175 640 656 752 800 480 490 492 525 -hsync -vsync"), std::string::npos) << text;
}

}  // namespace
}  // namespace gazelight::hmd
