// `gazelight render` as a user runs it: a separate process, its exit code, its messages and the files
// it leaves behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "cli_run.hpp"
#include "gazelight/platform/image_io.hpp"
#include "scene_test_support.hpp"

namespace gazelight::scene {
namespace {

using ::testing::HasSubstr;

using ProcessResult = gazelight::test::CliRun;

/// Runs `gazelight <arguments>` with stdout and stderr captured in `logs`.
ProcessResult run_gazelight(const std::string& arguments, const test::TempDir& logs) {
  return gazelight::test::run_shell(std::string("'") + GAZELIGHT_EXECUTABLE + "' " + arguments, logs.path());
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

/// Names of the files in `dir`, to check that nothing (not even a temporary file) was left.
std::set<std::string> files_in(const std::filesystem::path& dir) {
  std::set<std::string> names;
  if (std::filesystem::exists(dir)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      names.insert(entry.path().filename().string());
    }
  }
  return names;
}

const char* kSmallScene = R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
  "background": [0.2, 0.4, 0.6],
  "objects": [{"primitive": {"type": "sphere"}, "color": [0.9, 0.3, 0.1]}]})";

TEST(SceneCli, RendersAPngOfTheRequestedSize) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string scene = dir.write("s.json", kSmallScene);
  const std::string png = dir.file("out/nested/frame.png");
  const ProcessResult run =
      run_gazelight("render " + quoted(scene) + " --out " + quoted(png) + " --width 80 --height 60", logs);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("wrote " + png));
  EXPECT_EQ(run.err, "");
  Result<platform::RgbaImage> image = platform::load_image(png);
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, 80);
  EXPECT_EQ(image->height, 60);
  // Corner: background (0.2, 0.4, 0.6); centre: the sphere.
  EXPECT_EQ(image->rgba[0], 51);
  EXPECT_EQ(image->rgba[1], 102);
  EXPECT_EQ(image->rgba[2], 153);
  EXPECT_EQ(image->rgba[3], 255);
  const size_t centre = (30 * 80 + 40) * 4;
  EXPECT_EQ(image->rgba[centre], 230);
  EXPECT_EQ(image->rgba[centre + 1], 77);
  EXPECT_EQ(files_in(dir.path() / "out/nested"), (std::set<std::string>{"frame.png"}));
}

TEST(SceneCli, DefaultsTo640x480) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string scene = dir.write("s.json", kSmallScene);
  const ProcessResult run =
      run_gazelight("render " + quoted(scene) + " --out " + quoted(dir.file("f.png")), logs);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  Result<platform::RgbaImage> image = platform::load_image(dir.file("f.png"));
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, 640);
  EXPECT_EQ(image->height, 480);
}

TEST(SceneCli, Rgb565OutputShowsTheQuantisation) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string scene = dir.write("s.json", kSmallScene);
  for (const std::string format : {"rgb565", "xrgb8888", "rgba8888"}) {
    const std::string png = dir.file(format + ".png");
    const ProcessResult run = run_gazelight(
        "render " + quoted(scene) + " --out " + quoted(png) + " --width 40 --height 30 --format " + format,
        logs);
    ASSERT_EQ(run.exit_code, 0) << format << ": " << run.err;
    Result<platform::RgbaImage> image = platform::load_image(png);
    ASSERT_TRUE(image.ok());
    // Background red 0.2 → 51 in 8 bits; RGB565 keeps 5 bits (51·31/255 → 6) and expands by bit
    // replication: (6 << 3) | (6 >> 2) = 49.
    EXPECT_EQ(image->rgba[0], format == "rgb565" ? 49 : 51) << format;
    bool every_565_value_expanded = true;
    for (size_t i = 0; i < image->rgba.size(); i += 4) {
      const uint8_t r = image->rgba[i];
      const uint8_t g = image->rgba[i + 1];
      every_565_value_expanded = every_565_value_expanded && (r >> 5) == (r & 7) && (g >> 6) == (g & 3);
      EXPECT_EQ(image->rgba[i + 3], 255);
    }
    EXPECT_EQ(every_565_value_expanded, format == "rgb565") << format;
  }
}

TEST(SceneCli, BadSceneExitsWithTwoAndLeavesNoFile) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string scene =
      dir.write("broken.json", "{\"camera\": {\"position\": [0, 0, 4],\n \"target\": }");
  const std::filesystem::path out_dir = dir.path() / "out";
  std::filesystem::create_directories(out_dir);
  const ProcessResult run =
      run_gazelight("render " + quoted(scene) + " --out " + quoted((out_dir / "x.png").string()), logs);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr(scene + ":2:"));
  EXPECT_THAT(run.err, HasSubstr("malformed JSON"));
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(files_in(out_dir).empty()) << "neither the PNG nor a temporary file may be left";
}

TEST(SceneCli, BadValuesAndAssetsExitWithTwo) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string bad_value =
      dir.write("value.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
                        "objects": [{"primitive": {"type": "sphere", "segments": -1}}]})");
  const std::string bad_obj =
      dir.write("obj.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
                                                        "objects": [{"mesh": "m.obj"}]})");
  dir.write("m.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  const std::string bad_png =
      dir.write("png.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
      "objects": [{"primitive": {"type": "box"}, "texture": {"image": "t.png"}}]})");
  dir.write("t.png", "\x89PNG\r\n\x1a\n truncated");
  const std::string png = dir.file("never.png");
  struct Case {
    std::string scene;
    std::string message;
  };
  for (const Case& c :
       {Case{bad_value, bad_value + ": /objects/0/primitive/segments: expected an integer >= 3, got -1"},
        Case{bad_obj,
             ": /objects/0/mesh: " + dir.file("m.obj") + ":3: vertex position index 3 is out of range"},
        Case{bad_png, ": /objects/0/texture/image: " + dir.file("t.png") + ": "},
        Case{dir.file("missing.json"), dir.file("missing.json") + ": cannot open scene file"}}) {
    const ProcessResult run = run_gazelight("render " + quoted(c.scene) + " --out " + quoted(png), logs);
    EXPECT_EQ(run.exit_code, 2) << c.scene;
    EXPECT_THAT(run.err, HasSubstr(c.message));
    EXPECT_FALSE(std::filesystem::exists(png));
  }
  for (const std::string& name : files_in(dir.path())) {
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
  }
}

TEST(SceneCli, BadOptionsExitWithTwo) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string scene = dir.write("s.json", kSmallScene);
  const std::string png = dir.file("never.png");
  for (const std::string options : {"--width 0", "--height 5000", "--format bgr233", "--width wide"}) {
    const ProcessResult run =
        run_gazelight("render " + quoted(scene) + " --out " + quoted(png) + " " + options, logs);
    EXPECT_EQ(run.exit_code, 2) << options;
    EXPECT_NE(run.err, "") << options;
    EXPECT_FALSE(std::filesystem::exists(png)) << options;
  }
  const ProcessResult no_out = run_gazelight("render " + quoted(scene), logs);
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_THAT(no_out.err, HasSubstr("--out"));
}

TEST(SceneCli, DirectoryAsOutputIsRefused) {
  const test::TempDir logs;
  const test::TempDir dir;
  const std::string scene = dir.write("s.json", kSmallScene);
  // The output path is an existing directory: refused before rendering, nothing is written.
  std::filesystem::create_directories(dir.path() / "taken.png");
  const ProcessResult run =
      run_gazelight("render " + quoted(scene) + " --out " + quoted(dir.file("taken.png")), logs);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--out " + dir.file("taken.png") + " is a directory"));
  EXPECT_EQ(files_in(dir.path()), (std::set<std::string>{"s.json", "taken.png"}));
}

TEST(SceneCli, HelpDescribesTheCommand) {
  const test::TempDir logs;
  const ProcessResult run = run_gazelight("render --help", logs);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, HasSubstr("--format"));
  EXPECT_THAT(run.out, HasSubstr("docs/scene-format.md"));
}

}  // namespace
}  // namespace gazelight::scene
