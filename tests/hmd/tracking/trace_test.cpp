// Trace files: CSV and JSON-lines round trips, interpolation, replay, and clear errors naming the
// file and line for truncated or corrupt input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "gazelight/hmd/tracking/replay_tracker.hpp"
#include "gazelight/hmd/tracking/trace.hpp"

namespace gazelight::hmd::tracking {
namespace {

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::path(GAZELIGHT_BINARY_DIR) / "test-artefacts" / "tracking";
  std::filesystem::create_directories(dir);
  return dir;
}

PoseTrace synthetic_trace() {
  PoseTrace trace;
  for (int i = 0; i < 50; ++i) {
    PoseSample s;
    s.time_s = 0.01 * i;
    s.position_m = {0.01 * i, 1.7 - 0.002 * i, 20.0 + 0.001 * i};
    s.orientation = orientation_from_euler({3.0 * i - 60.0, 0.7 * i, 0.2 * i - 3.0});
    s.sensor = i % 2;
    s.fault_count = static_cast<std::uint64_t>(i / 10);
    trace.samples.push_back(s);
  }
  return trace;
}

void expect_same(const PoseTrace& a, const PoseTrace& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_NEAR(a.samples[i].time_s, b.samples[i].time_s, 1e-6);
    EXPECT_LT(glm::length(a.samples[i].position_m - b.samples[i].position_m), 2e-6);
    EXPECT_LT(angle_between_deg(a.samples[i].orientation, b.samples[i].orientation), 1e-4);
    EXPECT_EQ(a.samples[i].sensor, b.samples[i].sensor);
    EXPECT_EQ(a.samples[i].fault_count, b.samples[i].fault_count);
  }
}

TEST(Trace, RoundTripsThroughBothFormats) {
  const PoseTrace trace = synthetic_trace();
  for (const char* name : {"round_trip.csv", "round_trip.jsonl"}) {
    const std::string path = (scratch_dir() / name).string();
    auto format = trace_format_for_path(path);
    ASSERT_TRUE(format);
    ASSERT_TRUE(save_trace(trace, path, *format));
    auto loaded = load_trace(path);
    ASSERT_TRUE(loaded) << loaded.error().message;
    expect_same(trace, *loaded);
  }
}

TEST(Trace, JsonLineIsTheTrackShowFormat) {
  PoseSample s;
  s.position_m = {1.0, 2.0, -3.5};
  s.orientation = orientation_from_euler({90.0, 0.0, 0.0});
  s.fault_count = 3;
  EXPECT_EQ(
      format_sample_json(s, 1.25),
      "{\"t\": 1.250000, \"position\": [1.000000, 2.000000, -3.500000], \"euler_deg\": [90.0000, 0.0000, "
      "0.0000], \"quaternion\": [0.7071068, 0.0000000, -0.7071068, 0.0000000], \"faults\": 3}");
}

TEST(Trace, SampleAtInterpolates) {
  const PoseTrace trace = synthetic_trace();
  const PoseSample mid = trace.sample_at(0.03, 0);  // between sensor-0 samples at 0.02 and 0.04
  EXPECT_NEAR(mid.position_m.x, 0.03, 1e-12);
  const auto expected = glm::slerp(trace.samples[2].orientation, trace.samples[4].orientation, 0.5);
  EXPECT_LT(angle_between_deg(mid.orientation, expected), 1e-9);
  EXPECT_NEAR(trace.sample_at(-5.0, 1).position_m.x, 0.01, 1e-12);  // held at the start
  EXPECT_NEAR(trace.sample_at(99.0, 0).position_m.x, 0.48, 1e-12);  // held at the end
}

void expect_error(std::string_view text, std::string_view expected_part, const char* name = "bad.csv") {
  auto trace = parse_trace(text, name);
  ASSERT_FALSE(trace) << "accepted: " << text;
  EXPECT_NE(trace.error().message.find(expected_part), std::string::npos) << trace.error().message;
}

TEST(Trace, CorruptCsvNamesFileAndLine) {
  const std::string head = "# comment\nt,x,y,z,qw,qx,qy,qz\n0.00,0,0,0,1,0,0,0\n";
  expect_error(head + "0.01,0,0,0,1,0", "bad.csv:4: expected 8 fields, got 6 (truncated line?)");
  expect_error(head + "0.01,0,0,zero,1,0,0,0\n", "bad.csv:4: field 4 is not a number: \"zero\"");
  expect_error(head + "0.01,0,0,0,2,0,0,0\n", "bad.csv:4: quaternion is not unit length");
  expect_error(head + "-0.5,0,0,0,1,0,0,0\n", "bad.csv:4: time goes backwards");
  expect_error(head + "0.01,0,0,0,1,0,0,0,7\n", "bad.csv:4: expected 8 fields, got 9");
  expect_error(head + "0.01,nan,0,0,1,0,0,0\n", "bad.csv:4: value is not a finite number");
  expect_error("time,x,y\n", "bad.csv:1: expected the header line");
  expect_error("# only a comment\n", "bad.csv: the trace is empty");
  expect_error("t,x,y,z,qw,qx,qy,qz\n", "bad.csv: the trace has no samples");
}

TEST(Trace, CorruptJsonLinesNameFileAndLine) {
  const std::string first = R"({"t": 0.0, "position": [0, 0, 0], "quaternion": [1, 0, 0, 0], "faults": 0})"
                            "\n";
  expect_error(first + R"({"t": 0.01, "position": [0, 0)", "bad.jsonl:2: not a JSON object (truncated line?)",
               "bad.jsonl");
  expect_error(first + R"({"t": 0.01, "position": [0, 0, 0]})",
               "bad.jsonl:2: \"quaternion\" must be an array of 4", "bad.jsonl");
  expect_error(first + R"({"t": "soon", "position": [0, 0, 0], "quaternion": [1, 0, 0, 0]})",
               "bad.jsonl:2: \"t\" must be a number", "bad.jsonl");
  expect_error(first + R"({"t": 0.01, "position": [0, 0, 0], "quaternion": [1, 0, 0, 0], "faults": -1})",
               "bad.jsonl:2: \"faults\" must be a non-negative integer", "bad.jsonl");
}

TEST(Trace, MissingFileAndUnknownExtension) {
  auto missing = load_trace("/nonexistent/dir/trace.csv");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/nonexistent/dir/trace.csv: cannot open"), std::string::npos);
  auto format = trace_format_for_path("trace.txt");
  ASSERT_FALSE(format);
  EXPECT_NE(format.error().message.find("trace.txt"), std::string::npos);
}

TEST(Trace, TruncatedFileOnDisk) {
  const PoseTrace trace = synthetic_trace();
  const std::string path = (scratch_dir() / "truncated.csv").string();
  ASSERT_TRUE(save_trace(trace, path, TraceFormat::csv));
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 20);  // cut the last line short
  auto loaded = load_trace(path);
  ASSERT_FALSE(loaded);
  EXPECT_NE(loaded.error().message.find(path + ":53:"), std::string::npos) << loaded.error().message;
}

TEST(Replay, UnpacedReplayDeliversEverySampleThenEnds) {
  ReplayOptions options;
  options.speed = 0.0;
  ReplayTracker tracker(synthetic_trace(), "replay:test", options);
  EXPECT_EQ(tracker.sensor_count(), 2);
  EXPECT_EQ(tracker.health(), TrackerHealth::starting);
  PoseSample s;
  for (int i = 0; i < 50; ++i) {
    ASSERT_EQ(tracker.next(s, std::chrono::milliseconds(0)), NextResult::sample);
    EXPECT_NEAR(s.time_s, 0.01 * i, 1e-12);
  }
  EXPECT_EQ(tracker.next(s, std::chrono::milliseconds(0)), NextResult::ended);
  EXPECT_EQ(tracker.health(), TrackerHealth::ended);
  ASSERT_TRUE(tracker.latest(1));
  EXPECT_NEAR(tracker.latest(1)->time_s, 0.49, 1e-12);
}

TEST(Replay, PacedReplayWaitsBoundedly) {
  PoseTrace trace;
  PoseSample a;
  trace.samples.push_back(a);
  a.time_s = 100.0;  // due in 100 s
  trace.samples.push_back(a);
  ReplayTracker tracker(trace, "replay:test", ReplayOptions{});
  PoseSample s;
  EXPECT_EQ(tracker.next(s, std::chrono::milliseconds(100)), NextResult::sample);
  EXPECT_EQ(tracker.next(s, std::chrono::milliseconds(20)), NextResult::timeout);
}

TEST(Replay, SpecOptions) {
  ReplayOptions options;
  auto path = parse_replay_spec("dir/a.csv,speed=max", options);
  ASSERT_TRUE(path);
  EXPECT_EQ(*path, "dir/a.csv");
  EXPECT_EQ(options.speed, 0.0);
  EXPECT_FALSE(parse_replay_spec("a.csv,speed=fast", options));
  EXPECT_FALSE(parse_replay_spec("a.csv,loop", options));
  EXPECT_FALSE(parse_replay_spec("", options));
}

TEST(HeadPath, ShippedOfficeLookaroundIsUsable) {
  const std::string path = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/head-paths/office_lookaround.csv";
  auto trace = load_trace(path);
  ASSERT_TRUE(trace) << trace.error().message;
  EXPECT_NEAR(trace->end_time() - trace->start_time(), 10.0, 0.5);
  double highest = -90.0;
  double leftmost = 0.0;
  double rightmost = 0.0;
  for (const PoseSample& s : trace->samples) {
    const EulerDegrees e = euler_from_orientation(s.orientation);
    highest = std::max(highest, e.elevation);
    leftmost = std::min(leftmost, e.azimuth);
    rightmost = std::max(rightmost, e.azimuth);
    EXPECT_NEAR(s.position_m.z, 20.0, 0.5);  // standing about 20 m from the facade at z = 0
    EXPECT_NEAR(s.position_m.y, 1.7, 0.2);
  }
  EXPECT_GT(highest, 30.0);  // looks up
  EXPECT_LT(leftmost, -20.0);
  EXPECT_GT(rightmost, 20.0);
}

}  // namespace
}  // namespace gazelight::hmd::tracking
