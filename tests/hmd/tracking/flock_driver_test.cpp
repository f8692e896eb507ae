// The Flock of Birds driver against the bird emulator on a real pseudo-terminal pair: decoded poses
// equal the emulated ones (every supported format, scalings 36/72/144, group mode), faults are
// resynchronised and counted, stalls are reported, a pulled cable is reconnected (100 times over),
// non-birds give clear errors, exit puts the flock to sleep. All waits are bounded; nothing asserts
// on timing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <vector>

#include "bird_emulator.hpp"
#include "gazelight/hmd/tracking/flock_of_birds_tracker.hpp"

namespace gazelight::platform {
namespace {

using hmd::tracking::BirdHemisphere;
using hmd::tracking::BirdRecordFormat;
using hmd::tracking::FlockOfBirdsConfig;
using hmd::tracking::FlockOfBirdsTracker;
using hmd::tracking::NextResult;
using hmd::tracking::parse_flock_of_birds_spec;
using hmd::tracking::PoseSample;
using hmd::tracking::TrackerHealth;
using tools::BirdEmulator;
using tools::BirdEmulatorOptions;
using tools::EmulatedPose;
using tools::SentRecord;

constexpr auto kWait = std::chrono::seconds(5);  // generous bound for a loaded machine

std::unique_ptr<BirdEmulator> start_emulator(BirdEmulatorOptions options = {}) {
  std::string error;
  auto emulator = BirdEmulator::start(std::move(options), &error);
  EXPECT_NE(emulator, nullptr) << error;
  return emulator;
}

FlockOfBirdsConfig test_config(const BirdEmulator& emulator) {
  FlockOfBirdsConfig config;
  config.device = emulator.device_path();
  config.reset_hold = std::chrono::milliseconds(0);
  config.reset_settle = std::chrono::milliseconds(0);
  config.autoconfig_settle = std::chrono::milliseconds(10);
  config.answer_timeout = std::chrono::milliseconds(500);
  config.stall_timeout = std::chrono::milliseconds(150);
  return config;
}

std::vector<PoseSample> collect(hmd::tracking::Tracker& tracker, std::size_t count) {
  std::vector<PoseSample> samples;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (samples.size() < count && std::chrono::steady_clock::now() < deadline) {
    PoseSample s;
    if (tracker.next(s, std::chrono::milliseconds(100)) == NextResult::sample) samples.push_back(s);
  }
  return samples;
}

// The emulated pose in gazelight's frame, computed here independently of the driver: positions
// (x forward, y right, z down, inches) → (right, up, back) metres; orientation as the forward and up
// vectors of Rz(azimuth)·Ry(elevation)·Rx(roll) in the bird's axes.
glm::dvec3 to_gazelight(const glm::dvec3& bird) {
  return {bird.y, -bird.z, -bird.x};
}

struct Expected {
  glm::dvec3 position_m;
  glm::dvec3 forward;
  glm::dvec3 up;
};

Expected expected_pose(const EmulatedPose& pose) {
  const double a = glm::radians(pose.angles_deg.x);
  const double e = glm::radians(pose.angles_deg.y);
  const double r = glm::radians(pose.angles_deg.z);
  const glm::dvec3 forward_bird{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), -std::sin(e)};
  // Third column of Rz·Ry·Rx is the sensor's z (down) axis; up is its negative.
  const glm::dvec3 down_bird{std::cos(a) * std::sin(e) * std::cos(r) + std::sin(a) * std::sin(r),
                             std::sin(a) * std::sin(e) * std::cos(r) - std::cos(a) * std::sin(r),
                             std::cos(e) * std::cos(r)};
  return {to_gazelight(pose.position_in) * 0.0254, to_gazelight(forward_bird), to_gazelight(-down_bird)};
}

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)));
}

// Matches every decoded sample to the sent record it came from; checks values within the
// quantisation tolerance and that consecutive samples come from consecutive intact records of the
// same bird (nothing lost, nothing invented). Returns the matched record indices per sample.
std::vector<std::size_t> match_samples(const std::vector<PoseSample>& samples,
                                       const std::vector<SentRecord>& sent, int bird_count) {
  std::vector<std::size_t> matched;
  for (const PoseSample& s : samples) {
    std::size_t best = sent.size();
    double best_error = 1e9;
    for (std::size_t i = 0; i < sent.size(); ++i) {
      if (sent[i].damaged || sent[i].address - 1 != s.sensor) continue;
      const double error = glm::length(expected_pose(sent[i].pose).position_m - s.position_m);
      if (error < best_error) {
        best_error = error;
        best = i;
      }
    }
    if (best == sent.size()) {
      ADD_FAILURE() << "no sent record for sensor " << s.sensor;
      return matched;
    }
    const SentRecord& record = sent[best];
    const Expected expected = expected_pose(record.pose);
    // 14-bit words: half a step is FS/16384 inches per axis; allow the diagonal and rounding.
    const double position_tolerance = record.full_scale_inches / 16384.0 * 0.0254 * 1.8;
    EXPECT_LT(best_error, position_tolerance)
        << "record " << record.index << " scale " << record.full_scale_inches;
    // Angles: half a step is 0.011°; quaternion/matrix elements 1/16384. 0.05° covers all three.
    EXPECT_LT(angle_deg(s.orientation * glm::dvec3{0, 0, -1}, expected.forward), 0.05)
        << "record " << record.index;
    EXPECT_LT(angle_deg(s.orientation * glm::dvec3{0, 1, 0}, expected.up), 0.05) << "record " << record.index;
    if (!matched.empty()) {
      // The next intact record of any bird after the previous match must be this one.
      std::size_t next = matched.back() + 1;
      while (next < sent.size() && sent[next].damaged) ++next;
      EXPECT_EQ(best, next) << "samples skipped or reordered records (bird count " << bird_count << ")";
    }
    matched.push_back(best);
  }
  return matched;
}

struct FormatCase {
  BirdRecordFormat format;
  double full_scale;
};

// How ctest lists a case: by its values, not its bytes (which would change with every build).
void PrintTo(const FormatCase& c, std::ostream* out) {
  *out << hmd::tracking::bird_format_name(c.format) << " " << c.full_scale;
}

class FlockFormats : public ::testing::TestWithParam<FormatCase> {};

TEST_P(FlockFormats, DecodedPosesEqualEmulatedOnes) {
  const FormatCase param = GetParam();
  BirdEmulatorOptions options;
  options.extended_range = param.full_scale == 144.0;
  auto emulator = start_emulator(options);
  ASSERT_TRUE(emulator);
  FlockOfBirdsConfig config = test_config(*emulator);
  config.format = param.format;
  config.full_scale_inches = param.full_scale;
  auto tracker = FlockOfBirdsTracker::open(config);
  ASSERT_TRUE(tracker) << tracker.error().message;
  EXPECT_FALSE((*tracker)->hardware_reset_done());  // a pty has no RTS line
  const auto samples = collect(**tracker, 40);
  ASSERT_EQ(samples.size(), 40u);
  const auto counters = (*tracker)->counters();
  EXPECT_EQ(counters.faults(), 0u);
  EXPECT_EQ((*tracker)->health(), TrackerHealth::ok);
  tracker->reset();
  match_samples(samples, emulator->sent_records(), 1);
}

INSTANTIATE_TEST_SUITE_P(
    AllFormatsAndScales, FlockFormats,
    ::testing::Values(FormatCase{BirdRecordFormat::position_angles, 36.0},
                      FormatCase{BirdRecordFormat::position_angles, 72.0},
                      FormatCase{BirdRecordFormat::position_angles, 144.0},
                      FormatCase{BirdRecordFormat::position_quaternion, 36.0},
                      FormatCase{BirdRecordFormat::position_quaternion, 72.0},
                      FormatCase{BirdRecordFormat::position_quaternion, 144.0},
                      FormatCase{BirdRecordFormat::position_matrix, 72.0}),
    [](const ::testing::TestParamInfo<FormatCase>& param_info) {
      return std::string(hmd::tracking::bird_format_name(param_info.param.format)).replace(3, 1, "_") + "_" +
             std::to_string(static_cast<int>(param_info.param.full_scale));
    });

TEST(FlockDriver, GroupModeWithTwoBirds) {
  BirdEmulatorOptions options;
  options.bird_count = 2;
  auto emulator = start_emulator(options);
  ASSERT_TRUE(emulator);
  FlockOfBirdsConfig config = test_config(*emulator);
  config.bird_count = 2;
  config.format = BirdRecordFormat::position_quaternion;
  config.full_scale_inches = 72.0;
  auto tracker = FlockOfBirdsTracker::open(config);
  ASSERT_TRUE(tracker) << tracker.error().message;
  EXPECT_EQ((*tracker)->sensor_count(), 2);
  const auto samples = collect(**tracker, 40);
  ASSERT_EQ(samples.size(), 40u);
  EXPECT_TRUE(emulator->group_mode());
  tracker->reset();
  const auto sent = emulator->sent_records();
  match_samples(samples, sent, 2);
  const auto from_second =
      std::count_if(samples.begin(), samples.end(), [](const PoseSample& s) { return s.sensor == 1; });
  EXPECT_EQ(from_second, 20);
  // Each bird was configured through its FBB address prefix.
  const auto bytes = emulator->received_bytes();
  EXPECT_NE(std::find(bytes.begin(), bytes.end(), 0xF1), bytes.end());
  EXPECT_NE(std::find(bytes.begin(), bytes.end(), 0xF2), bytes.end());
  // Every record from the second bird on was sent in group mode, each scaled to 72 inches.
  EXPECT_GE(std::count_if(sent.begin(), sent.end(), [](const SentRecord& r) { return r.group_mode; }), 40);
  for (const SentRecord& r : sent) {
    if (r.group_mode) {
      EXPECT_EQ(r.full_scale_inches, 72.0) << "bird " << r.address << " not scaled";
    }
  }
}

TEST(FlockDriver, ResynchronisesAfterGarbageAndDroppedBytesAndCountsEachFault) {
  auto emulator = start_emulator();
  ASSERT_TRUE(emulator);
  auto tracker = FlockOfBirdsTracker::open(test_config(*emulator));
  ASSERT_TRUE(tracker) << tracker.error().message;
  std::vector<PoseSample> samples = collect(**tracker, 10);
  // One fault of each kind, each followed by clean records. The emulator applies an injection to the
  // next record it sends, and records sent before it may still be queued in the pty: read until the
  // driver has met the fault before collecting, or on a loaded machine the next fault could be
  // injected right behind it and both fall into one resynchronisation.
  uint64_t faults_injected = 0;
  const auto inject_and_collect = [&](auto inject) {
    inject();
    ++faults_injected;
    const auto deadline = std::chrono::steady_clock::now() + kWait;
    while ((*tracker)->counters().framing_faults < faults_injected &&
           std::chrono::steady_clock::now() < deadline) {
      PoseSample s;
      if ((*tracker)->next(s, std::chrono::milliseconds(100)) == NextResult::sample) samples.push_back(s);
    }
    const auto more = collect(**tracker, 10);
    samples.insert(samples.end(), more.begin(), more.end());
  };
  inject_and_collect([&] { emulator->inject_garbage({0x13, 0x85, 0x22, 0x7F, 0xC0, 0x01}); });
  inject_and_collect([&] { emulator->drop_bytes_from_next_record(3, 1); });
  inject_and_collect([&] { emulator->drop_bytes_from_next_record(0, 1); });  // the phasing byte
  inject_and_collect([&] { emulator->inject_garbage({0x00, 0x7F, 0x01, 0x02}); });
  ASSERT_GE(samples.size(), 50u);
  const auto counters = (*tracker)->counters();
  tracker->reset();
  EXPECT_EQ(counters.framing_faults, 4u);
  EXPECT_GT(counters.discarded_bytes, 0u);
  EXPECT_EQ(counters.rejected_records, 0u);
  EXPECT_EQ(samples.back().fault_count, 4u);
  const auto sent = emulator->sent_records();
  // match_samples checks that the record right after each fault was decoded (consecutive intact).
  match_samples(samples, sent, 1);
  EXPECT_EQ(std::count_if(sent.begin(), sent.end(), [](const SentRecord& r) { return r.damaged; }), 2);
}

TEST(FlockDriver, StallIsReportedAndRecovers) {
  auto emulator = start_emulator();
  ASSERT_TRUE(emulator);
  auto opened = FlockOfBirdsTracker::open(test_config(*emulator));
  ASSERT_TRUE(opened) << opened.error().message;
  auto& tracker = **opened;
  ASSERT_EQ(collect(tracker, 5).size(), 5u);
  emulator->set_stalled(true);
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (tracker.health() != TrackerHealth::stalled && std::chrono::steady_clock::now() < deadline) {
    PoseSample s;
    (void)tracker.next(s, std::chrono::milliseconds(50));  // drain; returns on timeout, never hangs
  }
  ASSERT_EQ(tracker.health(), TrackerHealth::stalled);
  EXPECT_EQ(tracker.counters().stalls, 1u);
  EXPECT_NE(tracker.last_problem().find(emulator->device_path()), std::string::npos)
      << tracker.last_problem();
  EXPECT_NE(tracker.last_problem().find("no record"), std::string::npos);
  PoseSample s;
  EXPECT_EQ(tracker.next(s, std::chrono::milliseconds(50)), NextResult::timeout);
  EXPECT_TRUE(tracker.latest(0).has_value());  // the last pose is still there, with its old time

  emulator->set_stalled(false);
  ASSERT_EQ(collect(tracker, 3).size(), 3u);
  EXPECT_EQ(tracker.health(), TrackerHealth::ok);
  EXPECT_EQ(tracker.counters().stalls, 1u);
}

TEST(FlockDriver, DestroyingWhileStalledDoesNotHang) {
  auto emulator = start_emulator();
  ASSERT_TRUE(emulator);
  auto tracker = FlockOfBirdsTracker::open(test_config(*emulator));
  ASSERT_TRUE(tracker) << tracker.error().message;
  emulator->set_stalled(true);
  PoseSample s;
  (void)(*tracker)->next(s, std::chrono::milliseconds(10));
  tracker->reset();  // joins the reader thread; a hang here would trip the ctest timeout
  // Shutdown still stops streaming and puts the flock to sleep.
  EXPECT_TRUE(emulator->wait_for_sleep(kWait));
  EXPECT_FALSE(emulator->streaming());
  const auto bytes = emulator->received_bytes();
  ASSERT_GE(bytes.size(), 2u);
  EXPECT_EQ(bytes[bytes.size() - 2], 'B');
  EXPECT_EQ(bytes.back(), 'G');
}

// A pose for every index up to 31,000 records with its own position, so samples from many
// connections can be matched to their records (default_emulated_pose repeats after 4,096).
EmulatedPose unique_pose(int /*address*/, std::uint64_t index) {
  const double i = static_cast<double>(index);
  EmulatedPose pose;
  pose.position_in = {-30.0 + std::fmod(0.31 * i, 60.0),
                      -25.0 + std::fmod(0.31 * std::floor(i / 194.0), 50.0),
                      -8.0 + 10.0 * std::cos(0.037 * i)};
  pose.angles_deg = {170.0 * std::sin(0.021 * i), 80.0 * std::sin(0.013 * i + 0.3),
                     150.0 * std::cos(0.017 * i)};
  return pose;
}

// A stable device path for one test: a symlink the emulator re-points at each new pty.
std::string link_path_for(const std::string& name) {
  const auto path =
      std::filesystem::temp_directory_path() / ("gazelight-bird-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove(path);
  return path.string();
}

// Drains next() until the tracker reports `health` (bounded), then what is still queued; returns
// the samples drained.
std::vector<PoseSample> drain_until(hmd::tracking::Tracker& tracker, TrackerHealth health) {
  std::vector<PoseSample> drained;
  const auto deadline = std::chrono::steady_clock::now() + kWait;
  while (tracker.health() != health && std::chrono::steady_clock::now() < deadline) {
    PoseSample s;
    if (tracker.next(s, std::chrono::milliseconds(20)) == NextResult::sample) drained.push_back(s);
  }
  // What the driver published before the change is still queued: it belongs to the time before.
  PoseSample s;
  while (tracker.next(s, std::chrono::milliseconds(0)) == NextResult::sample) drained.push_back(s);
  return drained;
}

// Pulls and re-plugs the emulated cable `cycles` times. After each re-plug the pose stream must be
// back, from the new connection, with consecutive records (nothing lost but what was in flight
// when the cable went); the counters count every disconnect and reconnection.
void unplug_and_replug(bool stream, int cycles) {
  BirdEmulatorOptions options;
  options.pose_source = unique_pose;
  options.link_path = link_path_for(stream ? "stream" : "point");
  auto emulator = start_emulator(options);
  ASSERT_TRUE(emulator);
  FlockOfBirdsConfig config = test_config(*emulator);
  config.stream = stream;
  config.reconnect_interval = std::chrono::milliseconds(20);
  auto opened = FlockOfBirdsTracker::open(config);
  ASSERT_TRUE(opened) << opened.error().message;
  auto& tracker = **opened;
  std::vector<std::vector<PoseSample>> segments{collect(tracker, 5)};
  ASSERT_EQ(segments.back().size(), 5u);
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    emulator->unplug();
    std::vector<PoseSample> tail = drain_until(tracker, TrackerHealth::reconnecting);
    segments.back().insert(segments.back().end(), tail.begin(), tail.end());
    ASSERT_EQ(tracker.health(), TrackerHealth::reconnecting)
        << "cycle " << cycle << ": " << tracker.last_problem();
    EXPECT_NE(tracker.last_problem().find(emulator->device_path()), std::string::npos)
        << tracker.last_problem();
    EXPECT_EQ(tracker.counters().disconnects, static_cast<std::uint64_t>(cycle));
    std::string error;
    ASSERT_TRUE(emulator->replug(&error)) << error;
    segments.push_back(collect(tracker, 5));
    ASSERT_EQ(segments.back().size(), 5u)
        << "cycle " << cycle << ": no pose stream after the re-plug ("
        << hmd::tracking::health_name(tracker.health()) << "): " << tracker.last_problem();
    EXPECT_EQ(tracker.health(), TrackerHealth::ok) << "cycle " << cycle;
  }
  const auto counters = tracker.counters();
  opened->reset();
  EXPECT_EQ(counters.disconnects, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(counters.reconnects, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(counters.rejected_records, 0u);
  const auto sent = emulator->sent_records();
  for (std::size_t c = 0; c < segments.size(); ++c) {
    const std::vector<std::size_t> matched = match_samples(segments[c], sent, 1);
    ASSERT_EQ(matched.size(), segments[c].size()) << "connection " << c;
    for (const std::size_t index : matched) {
      EXPECT_EQ(sent[index].connection, static_cast<int>(c))
          << "a sample of connection " << c << " came from another";
    }
  }
}

TEST(FlockDriver, StreamComesBackAfterEachOf100CablePulls) {
  unplug_and_replug(true, 100);
}

TEST(FlockDriver, PointModeComesBackAfterCablePulls) {
  unplug_and_replug(false, 5);
}

TEST(FlockDriver, WithoutReconnectionAPulledCableFailsTheTracker) {
  BirdEmulatorOptions options;
  options.link_path = link_path_for("no-reconnect");
  auto emulator = start_emulator(options);
  ASSERT_TRUE(emulator);
  FlockOfBirdsConfig config = test_config(*emulator);
  config.reconnect_interval = std::chrono::milliseconds(0);
  auto opened = FlockOfBirdsTracker::open(config);
  ASSERT_TRUE(opened) << opened.error().message;
  auto& tracker = **opened;
  ASSERT_EQ(collect(tracker, 3).size(), 3u);
  emulator->unplug();
  (void)drain_until(tracker, TrackerHealth::failed);
  ASSERT_EQ(tracker.health(), TrackerHealth::failed);
  EXPECT_NE(tracker.last_problem().find("hung up"), std::string::npos) << tracker.last_problem();
  // The stream has ended: next() says so instead of waiting.
  PoseSample s;
  NextResult result = NextResult::sample;
  for (int i = 0; i < 1000 && result == NextResult::sample; ++i)
    result = tracker.next(s, std::chrono::milliseconds(100));
  EXPECT_EQ(result, NextResult::ended);
  ASSERT_TRUE(emulator->replug());
  EXPECT_EQ(tracker.health(), TrackerHealth::failed);
  EXPECT_EQ(tracker.counters().reconnects, 0u);
}

TEST(FlockDriver, PointModeRequestsEachRecord) {
  auto emulator = start_emulator();
  ASSERT_TRUE(emulator);
  FlockOfBirdsConfig config = test_config(*emulator);
  config.stream = false;
  config.hemisphere = BirdHemisphere::upper;
  auto tracker = FlockOfBirdsTracker::open(config);
  ASSERT_TRUE(tracker) << tracker.error().message;
  const auto samples = collect(**tracker, 20);
  ASSERT_EQ(samples.size(), 20u);
  EXPECT_FALSE(emulator->streaming());
  tracker->reset();
  match_samples(samples, emulator->sent_records(), 1);
  const auto bytes = emulator->received_bytes();
  EXPECT_EQ(std::find(bytes.begin(), bytes.end(), '@'), bytes.end()) << "POINT mode must not start streaming";
  const std::vector<std::uint8_t> upper{'L', 0x0C, 0x01};
  EXPECT_NE(std::search(bytes.begin(), bytes.end(), upper.begin(), upper.end()), bytes.end());
}

TEST(FlockDriver, SilentDeviceIsNotABird) {
  BirdEmulatorOptions options;
  options.personality = tools::EmulatorPersonality::silent;
  auto emulator = start_emulator(options);
  ASSERT_TRUE(emulator);
  auto tracker = FlockOfBirdsTracker::open(test_config(*emulator));
  ASSERT_FALSE(tracker);
  const std::string& message = tracker.error().message;
  EXPECT_NE(message.find(emulator->device_path()), std::string::npos) << message;
  EXPECT_NE(message.find("no answer"), std::string::npos) << message;
}

TEST(FlockDriver, ChatteringDeviceIsNotABird) {
  BirdEmulatorOptions options;
  options.personality = tools::EmulatorPersonality::chatter;
  auto emulator = start_emulator(options);
  ASSERT_TRUE(emulator);
  auto tracker = FlockOfBirdsTracker::open(test_config(*emulator));
  ASSERT_FALSE(tracker);
  const std::string& message = tracker.error().message;
  EXPECT_NE(message.find(emulator->device_path()), std::string::npos) << message;
  EXPECT_NE(message.find("not with Flock of Birds"), std::string::npos) << message;
  EXPECT_NE(message.find("24 47 50"), std::string::npos) << "shows the bytes it got: " << message;  // "$GP"
}

TEST(FlockDriver, MissingDeviceAndNonTerminal) {
  FlockOfBirdsConfig config;
  config.device = "/dev/does-not-exist-gazelight";
  auto missing = FlockOfBirdsTracker::open(config);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/dev/does-not-exist-gazelight"), std::string::npos);
  config.device = "/dev/null";
  auto not_tty = FlockOfBirdsTracker::open(config);
  ASSERT_FALSE(not_tty);
  EXPECT_NE(not_tty.error().message.find("/dev/null: not a serial device"), std::string::npos)
      << not_tty.error().message;
}

TEST(FlockDriver, SpecParsing) {
  auto config = parse_flock_of_birds_spec(
      "/dev/ttyUSB0,baud=115200,hemisphere=upper,range=ert,mode=pos-quat,birds=2,report=point,stall_ms=400");
  ASSERT_TRUE(config) << config.error().message;
  EXPECT_EQ(config->device, "/dev/ttyUSB0");
  EXPECT_EQ(config->baud, 115200);
  EXPECT_EQ(config->hemisphere, BirdHemisphere::upper);
  EXPECT_EQ(config->full_scale_inches, 144.0);
  EXPECT_EQ(config->format, BirdRecordFormat::position_quaternion);
  EXPECT_EQ(config->bird_count, 2);
  EXPECT_FALSE(config->stream);
  EXPECT_EQ(config->stall_timeout, std::chrono::milliseconds(400));
  EXPECT_EQ(config->reconnect_interval, std::chrono::milliseconds(250));
  auto never = parse_flock_of_birds_spec("/dev/ttyS0,reconnect_ms=0");
  ASSERT_TRUE(never) << never.error().message;
  EXPECT_EQ(never->reconnect_interval, std::chrono::milliseconds(0));
  auto bad_reconnect = parse_flock_of_birds_spec("/dev/ttyS0,reconnect_ms=5");
  ASSERT_FALSE(bad_reconnect);
  EXPECT_NE(bad_reconnect.error().message.find("reconnect_ms=5 is not valid"), std::string::npos)
      << bad_reconnect.error().message;
  auto defaults = parse_flock_of_birds_spec("/dev/ttyS0");
  ASSERT_TRUE(defaults);
  EXPECT_EQ(defaults->baud, 38400);
  EXPECT_EQ(defaults->full_scale_inches, 36.0);
  EXPECT_EQ(defaults->format, BirdRecordFormat::position_angles);

  auto bad = parse_flock_of_birds_spec("/dev/ttyS0,range=99");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("range=99 is not valid"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(parse_flock_of_birds_spec("/dev/ttyS0,mode=angles"));
  EXPECT_FALSE(parse_flock_of_birds_spec("/dev/ttyS0,birds=15"));
  EXPECT_FALSE(parse_flock_of_birds_spec("/dev/ttyS0,colour=blue"));
  EXPECT_FALSE(parse_flock_of_birds_spec(""));
  FlockOfBirdsConfig odd;
  odd.device = "/dev/null";
  odd.baud = 12345;
  auto odd_baud = FlockOfBirdsTracker::open(odd);
  ASSERT_FALSE(odd_baud);
  EXPECT_NE(odd_baud.error().message.find("unsupported baud rate 12345"), std::string::npos);
}

}  // namespace
}  // namespace gazelight::platform
