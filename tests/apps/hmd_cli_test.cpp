// `gazelight hmd list | show | test-pattern` as a user runs them: every built-in profile listed and
// described alike, a user profile file described from the file, bad files and names refused with
// exit 2 naming them, and the wiring check's cards (left red, right blue) written as PNG frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"
#include "gazelight/platform/image_io.hpp"

namespace {

using gazelight::test::CliRun;

CliRun hmd(const std::string& arguments) {
  return gazelight::test::run_shell(std::string(GAZELIGHT_CLI) + " hmd " + arguments,
                                    gazelight::test::per_test_dir("hmd-cli"));
}

struct BuiltIn {
  const char* name;
  const char* pixels;
  const char* stereo;
  const char* scan_out;
};

constexpr BuiltIn kBuiltIns[] = {{"v8", "640x480", "side-by-side", "1280x480"},
                                 {"v8-1280", "1280x1024", "side-by-side", "2560x1024"},
                                 {"5dt-800", "800x600", "frame-sequential", "800x600"},
                                 {"z800", "800x600", "frame-sequential", "800x600"},
                                 {"wide5", "800x1200", "side-by-side", "1600x1200"}};

TEST(HmdCli, ListAndShowAgreeOnEveryBuiltInProfile) {
  const CliRun list = hmd("list");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  for (const BuiltIn& profile : kBuiltIns) {
    const std::string row = list.out.substr(list.out.find(std::string(profile.name) + " "));
    EXPECT_NE(row.substr(0, row.find('\n')).find(profile.pixels), std::string::npos) << row;
    const CliRun show = hmd(std::string("show ") + profile.name);
    ASSERT_EQ(show.exit_code, 0) << show.err;
    EXPECT_NE(show.out.find(std::string("name: ") + profile.name + "\n"), std::string::npos) << show.out;
    EXPECT_NE(show.out.find(std::string("per-eye pixels: ") + profile.pixels), std::string::npos) << show.out;
    EXPECT_NE(show.out.find(std::string("stereo: ") + profile.stereo), std::string::npos) << show.out;
    EXPECT_NE(show.out.find(std::string("scan-out: ") + profile.scan_out), std::string::npos) << show.out;
    EXPECT_NE(show.out.find("source: built-in"), std::string::npos) << show.out;
  }
}

TEST(HmdCli, AUserProfileFileAndBadOnes) {
  const std::filesystem::path dir = gazelight::test::per_test_dir("hmd-cli");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string lab = write("lab.json", R"({"name": "lab-hmd", "eye_width": 800, "eye_height": 600,
      "fov_diagonal_deg": 40, "stereo": "frame-sequential",
      "modeline": "73.25 800 848 880 960 600 603 607 636 +hsync -vsync", "ipd_mm": 63})");
  const CliRun show = hmd("show '" + lab + "'");
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_NE(show.out.find("name: lab-hmd"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("per-eye pixels: 800x600"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find("interpupillary distance: 63.0 mm"), std::string::npos) << show.out;
  EXPECT_NE(show.out.find(lab), std::string::npos) << "the source names the file: " << show.out;

  const std::pair<std::string, std::string> bad[] = {
      {write("typo.json", R"({"name": "x", "eye_width": 800, "eye_height": 600, "fov_diagonal_deg": 40,
                              "stereo": "sbs"})"),
       "/stereo"},
      {write("twice.json", R"({"name": "a", "name": "b"})"), "/name: key given twice"},
      {write("broken.json", "{\"name\": "), "broken.json"},
      {(dir / "missing.json").string(), "missing.json"},
  };
  for (const auto& [file, expected] : bad) {
    const CliRun run = hmd("show '" + file + "'");
    EXPECT_EQ(run.exit_code, 2) << file << ": " << run.err;
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  }
  const CliRun unknown = hmd("show no-such-hmd");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no-such-hmd"), std::string::npos) << unknown.err;
}

TEST(HmdCli, TestPatternWritesARedLeftAndABlueRightCard) {
  const std::filesystem::path out = gazelight::test::per_test_dir("hmd-cli") / "pattern";
  const CliRun run = hmd("test-pattern --hmd v8 --display 'png:" + out.string() + "' --frames 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    if (entry.path().extension() != ".png") continue;
    ++frames;
    gazelight::Result<gazelight::platform::RgbaImage> image =
        gazelight::platform::load_image(entry.path().string());
    ASSERT_TRUE(image) << image.error().message;
    ASSERT_EQ(image->width, 1280);
    ASSERT_EQ(image->height, 480);
    // Mean red and blue of each half: the left card is red, the right one blue.
    double sums[2][2] = {};
    for (int y = 0; y < image->height; ++y) {
      for (int x = 0; x < image->width; ++x) {
        const uint8_t* p = image->rgba.data() + (static_cast<size_t>(y) * image->width + x) * 4;
        sums[x < 640 ? 0 : 1][0] += p[0];
        sums[x < 640 ? 0 : 1][1] += p[2];
      }
    }
    EXPECT_GT(sums[0][0], 2.0 * sums[0][1]) << entry.path() << ": the left card is red";
    EXPECT_GT(sums[1][1], 2.0 * sums[1][0]) << entry.path() << ": the right card is blue";
  }
  EXPECT_GE(frames, 1) << "no PNG frame in " << out;
}

}  // namespace
