// `gazelight run` as a user runs it: a separate process, its exit code, its messages and its files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "gazelight/platform/image_io.hpp"

namespace gazelight::apps::test {
namespace {

using ::testing::HasSubstr;

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A private working directory per test (ctest runs the tests in parallel).
class RunCli : public ::testing::Test {
 protected:
  RunCli() {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("gazelight-run-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~RunCli() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  ProcessResult run(const std::string& arguments) const { return gazelight("run " + arguments); }

  /// The CLI with `arguments` after its name.
  ProcessResult gazelight(const std::string& arguments) const {
    const std::string out = (dir_ / "stdout.txt").string();
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string command = std::string("cd '") + GAZELIGHT_SOURCE_DIR + "' && '" + GAZELIGHT_EXECUTABLE +
                                "' " + arguments + " >'" + out + "' 2>'" + err + "' </dev/null";
    const int status = std::system(command.c_str());
    ProcessResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out);
    result.err = read_text(err);
    return result;
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

TEST_F(RunCli, V8WritesSideBySideFramesOf1280x480AndTheLatencyReports) {
  const ProcessResult r = run("scenes/helicopter.json --hmd v8 --frames 3 --out '" + path("out") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"frame-000000.png", "frame-000002.png"}) {
    Result<platform::RgbaImage> frame = platform::load_image(path("out/") + name);
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    EXPECT_EQ(frame->width, 1280);
    EXPECT_EQ(frame->height, 480);
  }
  EXPECT_FALSE(std::filesystem::exists(path("out/frame-000003.png"))) << "--frames 3 stops after 3";
  const std::string latency = read_text(path("out/latency.txt"));
  for (const char* stage : {"pose", "controllers", "lighting", "raster", "present", "motion-to-photon"}) {
    EXPECT_THAT(latency, HasSubstr(stage));
  }
  EXPECT_THAT(latency, HasSubstr("over 3 presented frames"));
  Result<platform::RgbaImage> chart = platform::load_image(path("out/latency.png"));
  ASSERT_TRUE(chart.ok()) << chart.error().message;
  EXPECT_GT(chart->width, 0);
  EXPECT_THAT(r.out, HasSubstr("side-by-side"));
  EXPECT_THAT(r.err, HasSubstr("IPD 64.0 mm"));
  EXPECT_THAT(r.err, HasSubstr("eyes in xrgb8888")) << "the PNG sink takes XRGB8888 eyes by row copies";
}

TEST_F(RunCli, FrameSequentialProfileWritesOneEyePerFrame) {
  const ProcessResult r =
      run("scenes/tv-room.json --hmd 5dt-800 --frames 2 --sync-code --out '" + path("out") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Result<platform::RgbaImage> frame = platform::load_image(path("out/frame-000001.png"));
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_EQ(frame->width, 800);
  EXPECT_EQ(frame->height, 600);
  // Frame 1 carries the right eye: its sync code is white over the left 75 % of the bottom row.
  const auto bottom = [&](int x) { return frame->rgba[(static_cast<size_t>(599) * 800 + x) * 4]; };
  EXPECT_EQ(bottom(500), 255);
  EXPECT_EQ(bottom(700), 0);
}

// Eye-parallel rendering changes nothing on screen: the PNG frames of --threads 1 and 2 are identical.
TEST_F(RunCli, OneAndTwoThreadsWriteIdenticalFrames) {
  // A small side-by-side HMD keeps the two runs (and their PNG encoding) cheap.
  std::ofstream(path("small-hmd.json")) << R"({"name": "small", "eye_width": 160, "eye_height": 120,
                                              "fov_diagonal_deg": 40, "stereo": "side-by-side"})";
  for (const char* threads : {"1", "2"}) {
    const ProcessResult r =
        run("scenes/helicopter.json --hmd '" + path("small-hmd.json") + "' --frames 2 --threads " + threads +
            " --out '" + path(std::string("threads-") + threads) + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.err, HasSubstr(std::string("render threads: ") + threads));
  }
  for (const char* name : {"frame-000000.png", "frame-000001.png"}) {
    Result<platform::RgbaImage> one = platform::load_image(path("threads-1/") + name);
    Result<platform::RgbaImage> two = platform::load_image(path("threads-2/") + name);
    ASSERT_TRUE(one.ok()) << one.error().message;
    ASSERT_TRUE(two.ok()) << two.error().message;
    ASSERT_EQ(one->rgba.size(), two->rgba.size()) << name;
    EXPECT_TRUE(one->rgba == two->rgba) << name << " differs between --threads 1 and --threads 2";
  }
}

// The Wide5's single input: per eye an inset view above a wide view, the eyes side by side.
TEST_F(RunCli, Wide5WritesFourViewsInOne1600x1200Input) {
  const ProcessResult r = run("helicopter --hmd wide5 --frames 1 --out '" + path("out") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Result<platform::RgbaImage> frame = platform::load_image(path("out/frame-000000.png"));
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  ASSERT_EQ(frame->width, 1600);
  ASSERT_EQ(frame->height, 1200);
  // The inset view magnifies the centre: the left eye's two views differ, and so do the two eyes.
  long views_differ = 0;
  long eyes_differ = 0;
  for (int y = 0; y < 600; y += 3) {
    for (int x = 0; x < 800; x += 3) {
      const auto at = [&](int px, int py) {
        return frame->rgba[(static_cast<size_t>(py) * 1600 + px) * 4 + 1];
      };
      views_differ += at(x, y) != at(x, y + 600) ? 1 : 0;
      eyes_differ += at(x, y) != at(x + 800, y) ? 1 : 0;
    }
  }
  EXPECT_GT(views_differ, 2000);
  EXPECT_GT(eyes_differ, 100);
}

TEST_F(RunCli, FoveationOnADisplayInDisplayHmdIsBadInput) {
  const ProcessResult r = run("helicopter --hmd wide5 --frames 1 --foveation 20 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--foveation 20: HMD 'wide5' is display-in-display"));
  EXPECT_FALSE(std::filesystem::exists(path("out")));
}

// A profile's "foveation" is used unless --foveation says otherwise; "off" is the plain render.
TEST_F(RunCli, AProfilesFoveationIsUsedUnlessTurnedOff) {
  const std::string plain = R"({"name": "small", "eye_width": 160, "eye_height": 120,
                                "fov_diagonal_deg": 40, "stereo": "side-by-side")";
  std::ofstream(path("plain.json")) << plain << "}";
  std::ofstream(path("foveated.json"))
      << plain << R"(, "foveation": {"inset_deg": 10, "periphery_divisor": 4}})";
  const std::pair<const char*, std::string> runs[] = {
      {"plain", "plain.json"}, {"profile", "foveated.json"}, {"off", "foveated.json' --foveation 'off"}};
  for (const auto& [name, hmd] : runs) {
    const ProcessResult r = run("helicopter --frames 1 --hmd '" + path(hmd) + "' --out '" + path(name) + "'");
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
  Result<platform::RgbaImage> plain_frame = platform::load_image(path("plain/frame-000000.png"));
  Result<platform::RgbaImage> profile_frame = platform::load_image(path("profile/frame-000000.png"));
  Result<platform::RgbaImage> off_frame = platform::load_image(path("off/frame-000000.png"));
  ASSERT_TRUE(plain_frame && profile_frame && off_frame);
  EXPECT_TRUE(plain_frame->rgba == off_frame->rgba) << "--foveation off renders at full resolution";
  EXPECT_FALSE(plain_frame->rgba == profile_frame->rgba) << "the profile's foveation was not used";
}

// A name, not a file: the built binary finds the shipped scene through the scenes/ link beside it
// (the current directory, the source tree here, is not searched).
TEST_F(RunCli, ASceneNameFindsTheShippedScene) {
  const ProcessResult r = run("tv-room --frames 1 --out '" + path("out") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("out/frame-000000.png")));
}

TEST_F(RunCli, AnUnknownSceneNameIsBadInputListingTheFoldersAndNames) {
  const ProcessResult r = run("no-such-scene --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("gazelight run: no scene named \"no-such-scene\": looked for no-such-scene.json in"));
  EXPECT_THAT(r.err, HasSubstr("share/gazelight/scenes (installed"));
  EXPECT_THAT(r.err, HasSubstr("helicopter, lit-demo, tv-room"));
  EXPECT_FALSE(std::filesystem::exists(path("out/frame-000000.png")));
}

TEST_F(RunCli, ZeroThreadsIsBadInput) {
  const ProcessResult r = run("scenes/tv-room.json --threads 0 --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--threads: must be a whole number from 1 to"));
  EXPECT_THAT(r.err, HasSubstr(", got 0"));
  EXPECT_LT(r.err.size(), 200u) << "no 309-digit bounds";
}

// Every number option names itself and its range, and refuses NaN, infinities and fractions.
TEST_F(RunCli, NumberOptionsRefuseNanInfinityAndFractionsInTheirOwnWords) {
  const struct {
    const char* arguments;
    const char* message;
  } cases[] = {
      {"run scenes/tv-room.json --frames nan",
       "--frames: must be a whole number from 0 to 100000000, got nan"},
      {"run scenes/tv-room.json --frames 2.5",
       "--frames: must be a whole number from 0 to 100000000, got 2.5"},
      {"render scenes/demo.json --out x.png --width inf",
       "--width: must be a whole number from 1 to 4096, got inf"},
      {"bench --frames 1e9", "--frames: must be a whole number from 1 to 100000, got 1e9"},
      {"track show replay:x.csv --timeout nan", "--timeout: must be a number above 0, got nan"},
      {"track record replay:x.csv --out y.csv --seconds -1", "--seconds: must be a number above 0, got -1"},
  };
  for (const auto& c : cases) {
    const ProcessResult r = gazelight(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.arguments;
  }
}

TEST_F(RunCli, AnUnknownSubcommandIsNamed) {
  const ProcessResult r = gazelight("nosuch helicopter");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("unknown subcommand \"nosuch\" (expected one of render,"));
  EXPECT_THAT(r.err, HasSubstr("run"));
}

TEST_F(RunCli, ReplayTrackerDrivesTheHead) {
  const ProcessResult r =
      run("scenes/helicopter.json --tracker replay:scenes/head-paths/office_lookaround.csv "
          "--frames 4 --display png:'" +
          path("frames") + "',every=2 --out '" + path("out") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(path("frames/frame-000002.png")));
  EXPECT_FALSE(std::filesystem::exists(path("frames/frame-000001.png"))) << "every=2";
  EXPECT_THAT(r.err, HasSubstr("replay:"));
  EXPECT_THAT(read_text(path("out/latency.txt")), HasSubstr("over 4 presented frames"));
}

TEST_F(RunCli, UnknownHmdIsBadInput) {
  const ProcessResult r = run("scenes/helicopter.json --hmd vr9000 --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--hmd 'vr9000'"));
  EXPECT_THAT(r.err, HasSubstr("v8"));  // lists the profiles there are
}

TEST_F(RunCli, BrokenHmdFileIsBadInput) {
  std::ofstream(path("lab.json")) << R"({"eye_width": 640)";
  const ProcessResult r =
      run("scenes/helicopter.json --hmd '" + path("lab.json") + "' --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("lab.json"));
}

TEST_F(RunCli, UnknownDisplayKindIsBadInput) {
  const ProcessResult r =
      run("scenes/helicopter.json --display vga:0 --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown display kind 'vga'"));
}

TEST_F(RunCli, MissingFramebufferIsBadInputNamingTheDevice) {
  const ProcessResult r =
      run("scenes/helicopter.json --display fbdev:/dev/fb-gazelight-missing --frames 1 --out '" +
          path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("/dev/fb-gazelight-missing"));
}

TEST_F(RunCli, UnknownTrackerIsBadInput) {
  const ProcessResult r =
      run("scenes/helicopter.json --tracker polhemus:/dev/ttyS0 --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--tracker 'polhemus:/dev/ttyS0'"));
  EXPECT_THAT(r.err, HasSubstr("replay:FILE"));
}

TEST_F(RunCli, MissingReplayFileIsBadInputNamingTheFile) {
  const ProcessResult r = run("scenes/helicopter.json --tracker replay:" + path("nope.csv") +
                              " --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("nope.csv"));
}

TEST_F(RunCli, BadStereoModeIsBadInput) {
  const ProcessResult r =
      run("scenes/helicopter.json --stereo anaglyph --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--stereo 'anaglyph'"));
}

// Live video: a device that is not there is bad input naming it, before anything is written.
TEST_F(RunCli, MissingVideoDeviceIsBadInputNamingItAndWritesNothing) {
  const ProcessResult r =
      run("scenes/tv-room.json --video /dev/video-gazelight-missing --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/dev/video-gazelight-missing"));
  EXPECT_FALSE(std::filesystem::exists(path("out"))) << "nothing half-written";
}

TEST_F(RunCli, SceneVideoTextureOpensItsDeviceOnlyWhenRun) {
  std::ofstream(path("live.json")) << R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
    "objects": [{"name": "tv", "primitive": {"type": "grid"}, "transform": {"rotate_deg": [90, 0, 0]},
                 "texture": "v4l2:/dev/video-gazelight-absent"}],
    "scene_graph": {"luminous": [{"object": "tv"}], "head_lamp": {}}})";
  const ProcessResult r = run("'" + path("live.json") + "' --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/dev/video-gazelight-absent"));
  EXPECT_FALSE(std::filesystem::exists(path("out")));
}

TEST_F(RunCli, VideoOnASceneWithoutAScreenIsBadInput) {
  std::ofstream(path("dark.json")) << R"({"camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
    "objects": [{"name": "box", "primitive": {"type": "box"}}]})";
  const ProcessResult r =
      run("'" + path("dark.json") + "' --video /dev/video0 --frames 1 --out '" + path("out") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--video /dev/video0: "));
  EXPECT_THAT(r.err, HasSubstr("no luminous screen"));
}

}  // namespace
}  // namespace gazelight::apps::test
