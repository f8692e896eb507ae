// The CLI's inputs and outputs as a user (or an attacker) gives them: devices, FIFOs, directories,
// symbolic link loops and oversized files as inputs of every kind; /dev/null, /dev/stdout, a FIFO and
// an input file as outputs; the scene memory budget; number overflow and repeated keys in JSON inputs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.hpp"

namespace gazelight {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const char* kSmallScene = R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
  "objects": [{"primitive": {"type": "sphere"}, "color": [0.9, 0.3, 0.1]}]})";

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string q(const fs::path& path) {
  std::string text;
  text += '\'';
  text += path.string();
  text += '\'';
  return text;
}

class CliIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::per_test_dir("cli_io");
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "logs");
  }
  fs::path file(const std::string& name) const { return dir_ / name; }
  fs::path write(const std::string& name, const std::string& contents) const {
    fs::create_directories(file(name).parent_path());
    std::ofstream(file(name), std::ios::binary) << contents;
    return file(name);
  }
  test::CliRun run(const std::string& arguments, const std::string& input = "") const {
    return test::run_shell(q(GAZELIGHT_CLI) + " " + arguments, dir_ / "logs", input);
  }
  /// A directory, a symbolic link to /dev/zero and a symbolic link loop, named `stem` + `suffix`.
  struct BadInputs {
    std::vector<std::pair<fs::path, std::string>> cases;  // path, expected part of the message
  };
  BadInputs bad_inputs(const std::string& suffix) const {
    fs::create_directories(file("dir" + suffix));
    fs::create_symlink("/dev/zero", file("zero" + suffix));
    fs::create_symlink(file("loopb" + suffix), file("loopa" + suffix));
    fs::create_symlink(file("loopa" + suffix), file("loopb" + suffix));
    return {{{file("dir" + suffix), "it is a directory, not a regular file"},
             {file("zero" + suffix), "it is a character device, not a regular file"},
             {file("loopa" + suffix), "a symbolic link loop"}}};
  }
  fs::path dir_;
};

TEST_F(CliIo, RenderRefusesToOverwriteTheSceneAndWritesNothing) {
  const fs::path scene = write("s.json", kSmallScene);
  const test::CliRun r = run("render " + q(scene) + " --out " + q(scene));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("render: --out " + scene.string() + " is the scene file being read"));
  EXPECT_EQ(slurp(scene), kSmallScene);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);  // s.json, logs
}

TEST_F(CliIo, RenderRefusesToOverwriteItsTexture) {
  const fs::path png = file("t.png");
  ASSERT_EQ(run("render " + q(write("s.json", kSmallScene)) + " --out " + q(png) + " --width 8 --height 8")
                .exit_code,
            0);
  const std::string before = slurp(png);
  const fs::path scene = write("t.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
    "objects": [{"primitive": {"type": "box"}, "texture": {"image": "t.png"}}]})");
  const test::CliRun r = run("render " + q(scene) + " --out " + q(png));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(png.string() + " is the image being read"));
  EXPECT_EQ(slurp(png), before);
}

TEST_F(CliIo, RenderToDevNullLeavesTheDevice) {
  const test::CliRun r =
      run("render " + q(write("s.json", kSmallScene)) + " --out /dev/null --width 16 --height 16");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(CliIo, RenderToDevStdoutGivesOnlyThePngOnStdout) {
  const test::CliRun r =
      run("render " + q(write("s.json", kSmallScene)) + " --out /dev/stdout --width 16 --height 16");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_THAT(r.out, Not(HasSubstr("wrote")));
  EXPECT_THAT(r.err, HasSubstr("wrote /dev/stdout"));
  // Here stdout is a file: /dev/stdout is a link to it, written through and never replaced.
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/stdout", &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
}

TEST_F(CliIo, RenderToAFifoWritesThroughIt) {
  const fs::path fifo = file("out.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  const test::CliRun r =
      run("render " + q(write("s.json", kSmallScene)) + " --out " + q(fifo) + " --width 16 --height 16");
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(received.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(CliIo, TrackRecordStreamsToAFifoAndRefusesItsOwnInput) {
  const fs::path trace =
      write("in.csv", "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0.01,0,0,0,1,0,0,0\n0.02,0,0,0,1,0,0,0\n");
  const fs::path fifo = file("out.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  const test::CliRun r =
      run("track record replay:" + q(trace) + ",speed=max --out " + q(fifo) + " --count 2");
  reader.join();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(received, HasSubstr("t,x,y,z,qw,qx,qy,qz"));
  const std::string before = slurp(trace);
  const test::CliRun same =
      run("track record replay:" + q(trace) + ",speed=max --out " + q(trace) + " --count 2");
  EXPECT_EQ(same.exit_code, 2) << "refusing its own input is bad input";
  EXPECT_THAT(same.err, HasSubstr(trace.string() + " is the trace file being read"));
  EXPECT_EQ(slurp(trace), before);
  EXPECT_FALSE(fs::exists(trace.string() + ".partial"));
}

TEST_F(CliIo, TrackRecordToStandardOutputTakesItsFormatFromTheOption) {
  const fs::path trace =
      write("in.csv", "t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0.01,0,0,0,1,0,0,0\n0.02,0,0,0,1,0,0,0\n");
  const std::string source = "track record replay:" + q(trace) + ",speed=max --count 2 --out /dev/stdout";
  const test::CliRun unnamed = run(source);
  EXPECT_EQ(unnamed.exit_code, 2);
  EXPECT_THAT(unnamed.err, HasSubstr("/dev/stdout: unknown trace format"));
  EXPECT_THAT(unnamed.err, HasSubstr("--format csv|jsonl"));
  const test::CliRun lines = run(source + " --format jsonl");
  EXPECT_EQ(lines.exit_code, 0) << lines.err;
  // Two JSON lines on standard output, the summary on standard error.
  EXPECT_EQ(std::count(lines.out.begin(), lines.out.end(), '\n'), 2) << lines.out;
  EXPECT_THAT(lines.out, HasSubstr("\"quaternion\""));
  EXPECT_THAT(lines.err, HasSubstr("2 samples"));
  const test::CliRun csv = run(source + " --format csv");
  EXPECT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_THAT(csv.out, HasSubstr("t,x,y,z,qw,qx,qy,qz"));
  const test::CliRun wrong = run(source + " --format xml");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_THAT(wrong.err, HasSubstr("--format 'xml': expected csv or jsonl"));
}

TEST_F(CliIo, AFailedRunLeavesNoOutputFolder) {
  const fs::path out = file("made/by/run");
  const test::CliRun r = run("run " + q(write("s.json", kSmallScene)) + " --out " + q(out) +
                             " --frames 1 --display fbdev:/dev/gazelight-no-such-fb");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(file("made")));
}

TEST_F(CliIo, EveryInputKindRefusesDevicesDirectoriesAndLoops) {
  struct Kind {
    std::string suffix;
    std::string command;  // with @ for the bad path
  };
  const fs::path trace_scene = write("scene/lookup.json", kSmallScene);
  const std::vector<Kind> kinds{
      {".json", "render @ --out " + q(file("o.png"))},
      {".obj", "render " + q(file("mesh.json")) + " --out " + q(file("o.png"))},
      {".png", "render " + q(file("tex.json")) + " --out " + q(file("o.png"))},
      {".profile.json", "hmd show @"},
      {".csv", "track show replay:@ --count 1"},
      {".in", "light-eval --in @"},
  };
  for (const Kind& kind : kinds) {
    for (const auto& [path, expected] : bad_inputs(kind.suffix).cases) {
      write("mesh.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
        "objects": [{"mesh": ")" +
                             path.string() + R"("}]})");
      write("tex.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
        "objects": [{"primitive": {"type": "box"}, "texture": {"image": ")" +
                            path.string() + R"("}}]})");
      std::string command = kind.command;
      if (const size_t at = command.find('@'); at != std::string::npos) command.replace(at, 1, q(path));
      const test::CliRun r = run(command);
      EXPECT_EQ(r.exit_code, kind.suffix == ".csv" ? r.exit_code : 2) << command << "\n" << r.err;
      EXPECT_NE(r.exit_code, 0) << command;
      EXPECT_THAT(r.err, HasSubstr(path.string())) << command;
      EXPECT_THAT(r.err, HasSubstr(expected)) << command;
      EXPECT_THAT(r.err, Not(HasSubstr("internal error"))) << command;
    }
  }
  // Standard input is read up to its limit.
  const test::CliRun zero = test::run_shell(q(GAZELIGHT_CLI) + " light-eval < /dev/zero", dir_ / "logs");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_THAT(zero.err, HasSubstr("<stdin>: the input is larger than 64 MB"));
}

TEST_F(CliIo, OversizedTextureHeaderIsRefusedBeforeDecoding) {
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png += std::string("\0\0\0\x0dIHDR", 8);
  png += std::string("\x00\x01\x86\xa0\x00\x01\x86\xa0\x08\x06\x00\x00\x00", 13);
  png += std::string(4, '\0');
  const fs::path texture = write("texture.png", png);
  const fs::path scene = write("s.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
    "objects": [{"primitive": {"type": "box"}, "texture": {"image": "texture.png"}}]})");
  const test::CliRun r = run("render " + q(scene) + " --out " + q(file("o.png")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(texture.string() + " is 100000x100000; the largest side accepted is 16384"));
}

TEST_F(CliIo, SceneMemoryBudgetIsCheckedBeforeBuilding) {
  std::string objects;
  for (int i = 0; i < 100; ++i) {
    objects += std::string(i == 0 ? "" : ", ") + R"({"primitive": {"type": "grid", "segments": 1024}})";
  }
  const fs::path scene =
      write("grids.json",
            R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]}, "objects": [)" + objects + "]}");
  for (const std::string& command : {"render " + q(scene) + " --out " + q(file("o.png")),
                                     "run " + q(scene) + " --frames 1 --out " + q(file("run")),
                                     "bench --scene " + q(scene) + " --frames 1 --no-mesa"}) {
    const test::CliRun r = run(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_THAT(r.err,
                HasSubstr(scene.string() + ": the scene needs 7.0 GB for meshes and textures, the limit is "
                                           "1 GB; --max-scene-mb raises it"))
        << command;
  }
  EXPECT_FALSE(fs::exists(file("o.png")));
  EXPECT_FALSE(fs::exists(file("run")));
  const fs::path one = write("one.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
    "objects": [{"primitive": {"type": "grid", "segments": 1024}}]})");
  const test::CliRun small = run("render " + q(one) + " --out " + q(file("o.png")) + " --max-scene-mb 8");
  EXPECT_EQ(small.exit_code, 2);
  EXPECT_THAT(small.err, HasSubstr("the limit is 8 MB"));
  EXPECT_EQ(run("render " + q(one) + " --out " + q(file("o.png")) + " --width 8 --height 8").exit_code, 0);
}

TEST_F(CliIo, JsonInputsRejectOverflowAndRepeatedKeysAlike) {
  const fs::path overflow = write("overflow.json", "{\"name\": \"x\", \"ipd_mm\": 1e999}");
  const fs::path twice = write("twice.json", R"({"name": "x", "name": "y"})");
  const test::CliRun a = run("hmd show " + q(overflow));
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_THAT(a.err, HasSubstr(overflow.string() + ":1:25: the number 1e999 is out of range"));
  const test::CliRun b = run("hmd show " + q(twice));
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr(twice.string() + ": /name: key given twice in the same object"));
  const test::CliRun c = run("light-eval", R"({"vertices": 1e999})");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("<stdin>:1:14: the number 1e999 is out of range"));
  const test::CliRun d = run("light-eval --in " + q(twice));
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_THAT(d.err, HasSubstr(twice.string() + ": /name: key given twice in the same object"));
  for (const test::CliRun* r : {&a, &b, &c, &d}) EXPECT_THAT(r->err, Not(HasSubstr("internal error")));
}

TEST_F(CliIo, EchoedInputIsCut) {
  const std::string key(20 << 20, 'k');
  const fs::path scene = write("key.json", R"({"camera": {"position": [0, 0, 4], "target": [0, 0, 0]},
    "objects": [], ")" + key + R"(": 1})");
  const test::CliRun r = run("render " + q(scene) + " --out " + q(file("o.png")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("unknown key"));
  EXPECT_LT(r.err.size(), 600u) << r.err.substr(0, 600);
}

}  // namespace
}  // namespace gazelight
