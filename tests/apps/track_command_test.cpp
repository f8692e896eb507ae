// `gazelight track show` / `record` end to end: the JSON line format, record → replay round trip,
// the emulator behind fob:, and errors with exit codes.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bird_emulator.hpp"
#include "cli_run.hpp"
#include "gazelight/hmd/tracking/trace.hpp"

namespace {

using gazelight::test::CliRun;

// Runs the CLI (killed after 30 s, so that a hang fails the test rather than stalling it).
CliRun run_cli(const std::string& args) {
  return gazelight::test::run_shell(std::string("timeout 30 ") + GAZELIGHT_CLI + " " + args,
                                    gazelight::test::per_test_dir("track-cli"));
}

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    lines.push_back(nlohmann::json::parse(text.substr(pos, end - pos)));
    pos = end == std::string::npos ? text.size() : end + 1;
  }
  return lines;
}

std::string head_path() {
  return std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/head-paths/office_lookaround.csv";
}

std::string scratch(const char* name) {
  const auto dir = std::filesystem::path(GAZELIGHT_BINARY_DIR) / "test-artefacts" / "tracking";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(TrackCommand, ShowJsonPrintsExactlyTheIssueFields) {
  const CliRun run = run_cli("track show replay:" + head_path() + ",speed=max --json --count 5");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = json_lines(run.out);
  ASSERT_EQ(lines.size(), 5u);
  for (const auto& line : lines) {
    ASSERT_EQ(line.size(), 5u) << line.dump();
    EXPECT_TRUE(line["t"].is_number());
    EXPECT_EQ(line["position"].size(), 3u);
    EXPECT_EQ(line["euler_deg"].size(), 3u);
    EXPECT_EQ(line["quaternion"].size(), 4u);
    EXPECT_TRUE(line["faults"].is_number_unsigned());
  }
  EXPECT_DOUBLE_EQ(lines[0]["t"].get<double>(), 0.0);
  EXPECT_NEAR(lines[4]["t"].get<double>(), 0.04, 1e-9);
  EXPECT_NEAR(lines[0]["position"][2].get<double>(), 20.0, 0.1);
  EXPECT_NEAR(lines[0]["euler_deg"][1].get<double>(), 5.0, 1e-3);  // the path starts 5° up
}

TEST(TrackCommand, RecordFromTheEmulatorThenReplay) {
  std::string error;
  auto emulator = gazelight::tools::BirdEmulator::start({}, &error);
  ASSERT_NE(emulator, nullptr) << error;
  const std::string out = scratch("recorded.jsonl");
  const CliRun record =
      run_cli("track record fob:" + emulator->device_path() + ",mode=pos-quat --out " + out + " --count 30");
  ASSERT_EQ(record.exit_code, 0) << record.err;
  EXPECT_TRUE(emulator->wait_for_sleep(std::chrono::seconds(5))) << "the bird was not put to sleep on exit";
  auto recorded = gazelight::hmd::tracking::load_trace(out);
  ASSERT_TRUE(recorded) << recorded.error().message;
  ASSERT_EQ(recorded->samples.size(), 30u);

  const CliRun replay = run_cli("track show replay:" + out + ",speed=max --json --count 30");
  ASSERT_EQ(replay.exit_code, 0);
  const auto lines = json_lines(replay.out);
  ASSERT_EQ(lines.size(), 30u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& s = recorded->samples[i];
    EXPECT_NEAR(lines[i]["position"][0].get<double>(), s.position_m.x, 1e-6);
    EXPECT_NEAR(lines[i]["quaternion"][0].get<double>(),
                s.orientation.w < 0 ? -s.orientation.w : s.orientation.w, 1e-6);
    EXPECT_NEAR(lines[i]["t"].get<double>(), s.time_s - recorded->samples[0].time_s, 1e-6);
  }
}

TEST(TrackCommand, ShowFromTheEmulator) {
  std::string error;
  auto emulator = gazelight::tools::BirdEmulator::start({}, &error);
  ASSERT_NE(emulator, nullptr) << error;
  const CliRun run = run_cli("track show fob:" + emulator->device_path() + ",range=72 --json --count 10");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(json_lines(run.out).size(), 10u);
}

TEST(TrackCommand, ErrorsNameTheProblem) {
  CliRun run = run_cli("track show replay:/nonexistent/path.csv --count 1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("/nonexistent/path.csv: cannot open"), std::string::npos) << run.err;

  run = run_cli("track show serial:/dev/ttyS0 --count 1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unknown tracker source"), std::string::npos) << run.err;

  run = run_cli("track show fob:/dev/ttyS0,range=12 --count 1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("range=12 is not valid"), std::string::npos) << run.err;

  gazelight::tools::BirdEmulatorOptions silent;
  silent.personality = gazelight::tools::EmulatorPersonality::silent;
  std::string error;
  auto emulator = gazelight::tools::BirdEmulator::start(silent, &error);
  ASSERT_NE(emulator, nullptr) << error;
  run = run_cli("track show fob:" + emulator->device_path() + " --count 1");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(emulator->device_path() + ": no answer"), std::string::npos) << run.err;

  const std::string corrupt = scratch("corrupt.csv");
  FILE* f = std::fopen(corrupt.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fputs("t,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0.01,0,0\n", f);
  std::fclose(f);
  run = run_cli("track record replay:" + corrupt + " --out " + scratch("never.csv") + " --count 2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(corrupt + ":3: expected 8 fields, got 3"), std::string::npos) << run.err;

  run = run_cli("track record replay:" + head_path() + " --out " + scratch("x.csv"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("exactly one of --count"), std::string::npos) << run.err;
}

}  // namespace
