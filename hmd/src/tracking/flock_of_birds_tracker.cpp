#include "gazelight/hmd/tracking/flock_of_birds_tracker.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "source_options.hpp"

namespace gazelight::hmd::tracking {
namespace {

// Command bytes (Ascension Flock of Birds RS-232 commands; docs/tracking.md lists the sources).
constexpr std::uint8_t kPoint = 'B';
constexpr std::uint8_t kStream = '@';
constexpr std::uint8_t kSleep = 'G';
constexpr std::uint8_t kHemisphere = 'L';
constexpr std::uint8_t kChange = 'P';
constexpr std::uint8_t kParamPositionScaling = 3;
constexpr std::uint8_t kParamGroupMode = 35;
constexpr std::uint8_t kParamFbbAutoConfig = 50;
constexpr std::uint8_t kFbbAddressBase = 0xF0;
constexpr std::chrono::milliseconds kWriteTimeout{200};

std::array<std::uint8_t, 2> hemisphere_bytes(BirdHemisphere h) {
  switch (h) {
    case BirdHemisphere::forward:
      return {0x00, 0x00};
    case BirdHemisphere::aft:
      return {0x00, 0x01};
    case BirdHemisphere::lower:
      return {0x0C, 0x00};
    case BirdHemisphere::upper:
      return {0x0C, 0x01};
    case BirdHemisphere::right:
      return {0x06, 0x00};
    case BirdHemisphere::left:
      return {0x06, 0x01};
  }
  return {0x00, 0x00};
}

std::string hex_preview(std::span<const std::uint8_t> bytes) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size() && i < 12; ++i) {
    char text[4];
    std::snprintf(text, sizeof text, "%02x", bytes[i]);
    if (!out.empty()) out += ' ';
    out += text;
  }
  if (bytes.size() > 12) out += " ...";
  return out;
}

double to_seconds(std::chrono::milliseconds ms) {
  return std::chrono::duration<double>(ms).count();
}

}  // namespace

Result<FlockOfBirdsConfig> parse_flock_of_birds_spec(std::string_view spec) {
  FlockOfBirdsConfig config;
  SourceSpec parts = split_source_spec(spec);
  config.device = std::string(parts.device);
  const std::string where = "fob:" + std::string(spec);
  if (config.device.empty()) return Error{where + ": missing device (fob:/dev/ttyUSB0[,options])"};
  SourceOption option;
  while (take_source_option(parts.options, option)) {
    const std::string_view key = option.key;
    const std::string_view value = option.value;
    const auto bad = [&](const char* allowed) { return invalid_source_option(where, option, allowed); };
    if (key == "baud") {
      if (!parse_source_int(value, config.baud)) return bad("a baud rate such as 38400 or 115200");
    } else if (key == "hemisphere") {
      static constexpr std::array<std::pair<std::string_view, BirdHemisphere>, 6> kNames{{
          {"forward", BirdHemisphere::forward},
          {"aft", BirdHemisphere::aft},
          {"upper", BirdHemisphere::upper},
          {"lower", BirdHemisphere::lower},
          {"left", BirdHemisphere::left},
          {"right", BirdHemisphere::right},
      }};
      bool found = false;
      for (const auto& [name, hemisphere] : kNames) {
        if (name == value) {
          config.hemisphere = hemisphere;
          found = true;
        }
      }
      if (!found) return bad("forward, aft, upper, lower, left or right");
    } else if (key == "range") {
      if (value == "36" || value == "standard") {
        config.full_scale_inches = 36.0;
      } else if (value == "72") {
        config.full_scale_inches = 72.0;
      } else if (value == "144" || value == "ert") {
        config.full_scale_inches = 144.0;
      } else {
        return bad("36, 72, 144, standard or ert");
      }
    } else if (key == "mode") {
      const auto format = hmd::tracking::bird_format_from_name(value);
      if (!format ||
          (*format != BirdRecordFormat::position_angles && *format != BirdRecordFormat::position_quaternion &&
           *format != BirdRecordFormat::position_matrix)) {
        return bad("pos-angles, pos-quat or pos-matrix");
      }
      config.format = *format;
    } else if (key == "birds") {
      if (!parse_source_int(value, config.bird_count) || config.bird_count < 1 || config.bird_count > 14) {
        return bad("1 to 14");
      }
    } else if (key == "report") {
      if (value == "stream") {
        config.stream = true;
      } else if (value == "point") {
        config.stream = false;
      } else {
        return bad("stream or point");
      }
    } else if (key == "stall_ms") {
      int ms = 0;
      if (!parse_source_int(value, ms) || ms < 10 || ms > 60000) return bad("10 to 60000 milliseconds");
      config.stall_timeout = std::chrono::milliseconds(ms);
    } else if (key == "reconnect_ms") {
      int ms = 0;
      if (!parse_source_int(value, ms) || (ms != 0 && (ms < 10 || ms > 60000))) {
        return bad("0 (never reconnect) or 10 to 60000 milliseconds");
      }
      config.reconnect_interval = std::chrono::milliseconds(ms);
    } else {
      return Error{where + ": unknown option \"" + std::string(option.text) +
                   "\" (known: baud, hemisphere, range, mode, birds, report, stall_ms, reconnect_ms)"};
    }
  }
  return config;
}

FlockOfBirdsTracker::FlockOfBirdsTracker(const FlockOfBirdsConfig& config, platform::SerialPort port)
    : config_(config),
      source_("fob:" + config.device),
      port_(std::move(port)),
      framer_(config.format, config.bird_count > 1) {}

Result<std::unique_ptr<FlockOfBirdsTracker>> FlockOfBirdsTracker::open(const FlockOfBirdsConfig& config) {
  if (config.bird_count < 1 || config.bird_count > 14) {
    return Error{"fob:" + config.device + ": bird count must be 1 to 14"};
  }
  auto port = platform::SerialPort::open(config.device, config.baud);
  if (!port) return port.error();
  auto tracker = std::make_unique<FlockOfBirdsTracker>(config, std::move(port.value()));
  if (Status s = tracker->configure(); !s) return s.error();
  if (Status s = tracker->probe(); !s) return s.error();
  if (config.stream) {
    if (Status s = tracker->send({kStream}); !s) return s.error();
  }
  tracker->reader_ = std::thread([t = tracker.get()] { t->reader_loop(); });
  return tracker;
}

FlockOfBirdsTracker::~FlockOfBirdsTracker() {
  stop_.store(true);
  if (reader_.joinable()) reader_.join();
  // Stop streaming, then put the flock to sleep. Best effort: the device may be gone.
  (void)send({kPoint});
  (void)send({kSleep});
  channel_.close();
  const std::lock_guard lock(state_mutex_);
  health_ = TrackerHealth::stopped;
}

Status FlockOfBirdsTracker::send(std::initializer_list<std::uint8_t> bytes) {
  const std::vector<std::uint8_t> buffer(bytes);  // commands are sent outside the record path
  return port_.write_all(buffer, kWriteTimeout);
}

Status FlockOfBirdsTracker::configure() {
  // RTS high holds the bird in reset. Pseudo-terminals and some adapters lack the line: then the
  // flock is not reset, only stopped (POINT) in case it is still streaming from an earlier session.
  const Error stopped{source_ + ": stopped while configuring"};
  if (port_.set_rts(true)) {
    if (!pause(config_.reset_hold)) return stopped;
    if (Status s = port_.set_rts(false); !s) return s;
    if (!pause(config_.reset_settle)) return stopped;
    hardware_reset_done_ = true;
  }
  if (Status s = send({kPoint}); !s) return s;
  if (!pause(std::chrono::milliseconds(20))) return stopped;
  (void)port_.discard_input();

  const bool group = config_.bird_count > 1;
  if (group) {
    if (Status s = send({kChange, kParamFbbAutoConfig, static_cast<std::uint8_t>(config_.bird_count)}); !s)
      return s;
    if (!pause(config_.autoconfig_settle)) return stopped;
  }
  const auto hemisphere = hemisphere_bytes(config_.hemisphere);
  for (int address = 1; address <= config_.bird_count; ++address) {
    // With several birds every data-specification command needs the RS-232-to-FBB prefix.
    const auto prefix = static_cast<std::uint8_t>(kFbbAddressBase + address);
    const auto with_prefix = [&](std::initializer_list<std::uint8_t> command) -> Status {
      if (group) {
        if (Status s = send({prefix}); !s) return s;
      }
      return send(command);
    };
    if (Status s = with_prefix({kHemisphere, hemisphere[0], hemisphere[1]}); !s) return s;
    if (config_.full_scale_inches == 36.0 || config_.full_scale_inches == 72.0) {
      const std::uint8_t scale = config_.full_scale_inches == 72.0 ? 1 : 0;
      if (Status s = with_prefix({kChange, kParamPositionScaling, scale, 0}); !s) return s;
    }
    if (Status s = with_prefix({hmd::tracking::bird_format_command(config_.format)}); !s) return s;
  }
  if (group) {
    if (Status s = send({kChange, kParamGroupMode, 1}); !s) return s;
  }
  return {};
}

Status FlockOfBirdsTracker::probe() {
  (void)port_.discard_input();
  if (Status s = send({kPoint}); !s) return s;
  std::array<std::uint8_t, 256> buffer{};
  std::vector<std::uint8_t> received;  // for the error message only
  int records = 0;
  const double deadline = hmd::tracking::monotonic_seconds() + to_seconds(config_.answer_timeout);
  while (records < config_.bird_count) {
    if (stop_.load()) return Error{source_ + ": stopped while probing"};
    const double left = deadline - hmd::tracking::monotonic_seconds();
    if (left <= 0.0) break;
    const auto wait =
        std::min(config_.poll_slice, std::chrono::milliseconds(static_cast<int>(left * 1000.0) + 1));
    auto n = port_.read(buffer, wait);
    if (!n) return Error{source_ + ": " + n.error().message};
    const double now = hmd::tracking::monotonic_seconds();
    for (std::size_t i = 0; i < *n; ++i) {
      if (received.size() < 64) received.push_back(buffer[i]);
      if (auto record = framer_.push(buffer[i]); record && handle_record(*record, now)) ++records;
    }
  }
  if (records >= config_.bird_count) return {};
  const std::string format(hmd::tracking::bird_format_name(config_.format));
  const std::string timeout = std::to_string(config_.answer_timeout.count()) + " ms";
  if (received.empty()) {
    return Error{source_ + ": no answer to a POINT request within " + timeout +
                 ": is a Flock of Birds connected, powered on (fly switch) and set to " +
                 std::to_string(config_.baud) + " baud?"};
  }
  return Error{source_ + ": answered, but not with Flock of Birds " + format + " records (" +
               std::to_string(records) + " of " + std::to_string(config_.bird_count) +
               " expected records within " + timeout + "; first bytes: " + hex_preview(received) +
               "): not a bird, a different baud rate, or a different bird count?"};
}

bool FlockOfBirdsTracker::handle_record(std::span<const std::uint8_t> record, double arrival_s) {
  const bool group = config_.bird_count > 1;
  auto measurement =
      hmd::tracking::decode_bird_record(record, config_.format, group, config_.full_scale_inches);
  Result<PoseSample> pose = measurement ? hmd::tracking::bird_measurement_to_pose(*measurement)
                                        : Result<PoseSample>(measurement.error());
  if (pose && group && (measurement->address < 1 || measurement->address > config_.bird_count)) {
    pose = Error{"group-mode record from bird address " + std::to_string(measurement->address) +
                 ", expected 1 to " + std::to_string(config_.bird_count)};
  }
  const std::lock_guard lock(state_mutex_);
  counters_.framing_faults = framer_.sync_losses();
  counters_.discarded_bytes = framer_.discarded_bytes();
  if (!pose) {
    ++counters_.rejected_records;
    last_problem_ = source_ + ": rejected a record: " + pose.error().message;
    return false;
  }
  PoseSample sample = *pose;
  sample.time_s = arrival_s;
  sample.fault_count = counters_.faults();
  ++counters_.samples;
  health_ = TrackerHealth::ok;
  channel_.publish(sample);
  return true;
}

void FlockOfBirdsTracker::note_problem(const std::string& text) {
  const std::lock_guard lock(state_mutex_);
  last_problem_ = text;
}

bool FlockOfBirdsTracker::pause(std::chrono::milliseconds duration) const {
  const auto until = std::chrono::steady_clock::now() + duration;
  while (!stop_.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= until) return true;
    std::this_thread::sleep_for(
        std::min<std::chrono::steady_clock::duration>(until - now, config_.poll_slice));
  }
  return false;
}

void FlockOfBirdsTracker::reader_loop() {
  for (;;) {
    if (stream_records()) break;  // stopped
    if (config_.reconnect_interval.count() == 0 || !reconnect()) break;
  }
  channel_.close();
}

bool FlockOfBirdsTracker::reconnect() {
  const std::string every = std::to_string(config_.reconnect_interval.count()) + " ms";
  while (pause(config_.reconnect_interval)) {
    auto reopened = platform::SerialPort::open(config_.device, config_.baud);
    if (!reopened) {
      note_problem(reopened.error().message + "; trying again every " + every);
      continue;
    }
    port_ = std::move(reopened.value());
    framer_.reset();  // a partial record from before the gap is not a sync loss
    Status ready = configure();
    if (ready) ready = probe();
    if (ready && config_.stream) ready = send({kStream});
    if (!ready) {
      port_.close();
      if (stop_.load()) return false;
      note_problem(ready.error().message + "; trying again every " + every);
      continue;
    }
    const std::lock_guard lock(state_mutex_);
    ++counters_.reconnects;
    last_problem_ = source_ + ": reconnected after the port failed";
    return true;
  }
  return false;
}

bool FlockOfBirdsTracker::stream_records() {
  std::array<std::uint8_t, 512> buffer{};
  const double stall_s = to_seconds(config_.stall_timeout);
  double last_record_s = hmd::tracking::monotonic_seconds();
  double request_s = 0.0;
  bool request_pending = false;
  int records_for_request = 0;
  bool stalled = false;
  std::uint64_t seen_sync_losses = framer_.sync_losses();

  while (!stop_.load()) {
    if (!config_.stream && !request_pending) {
      if (Status s = send({kPoint}); !s) {
        const std::lock_guard lock(state_mutex_);
        ++counters_.io_errors;
        last_problem_ = s.error().message;
      }
      request_pending = true;
      request_s = hmd::tracking::monotonic_seconds();
      records_for_request = 0;
    }
    auto n = port_.read(buffer, config_.poll_slice);
    const double now = hmd::tracking::monotonic_seconds();
    if (!n) {
      port_.close();  // a re-plugged adapter can only be opened once this end lets go
      const std::lock_guard lock(state_mutex_);
      ++counters_.io_errors;
      ++counters_.disconnects;
      if (config_.reconnect_interval.count() > 0) {
        health_ = TrackerHealth::reconnecting;
        last_problem_ = n.error().message + "; reopening it every " +
                        std::to_string(config_.reconnect_interval.count()) + " ms";
      } else {
        health_ = TrackerHealth::failed;
        last_problem_ = n.error().message;
      }
      return false;
    }
    for (std::size_t i = 0; i < *n; ++i) {
      const auto record = framer_.push(buffer[i]);
      if (!record) continue;
      if (handle_record(*record, now)) {
        last_record_s = now;
        if (++records_for_request >= config_.bird_count) request_pending = false;
      }
    }
    if (framer_.sync_losses() != seen_sync_losses) {
      seen_sync_losses = framer_.sync_losses();
      const std::lock_guard lock(state_mutex_);
      counters_.framing_faults = framer_.sync_losses();
      counters_.discarded_bytes = framer_.discarded_bytes();
      last_problem_ = source_ + ": lost record sync (garbage or lost bytes on the line); " +
                      std::to_string(framer_.discarded_bytes()) + " bytes discarded so far";
    }
    if (now - last_record_s > stall_s) {
      if (!stalled) {
        stalled = true;
        const std::lock_guard lock(state_mutex_);
        ++counters_.stalls;
        health_ = TrackerHealth::stalled;
        last_problem_ = source_ + ": no record for " + std::to_string(config_.stall_timeout.count()) +
                        " ms (tracker stalled: cable, power, or the bird stopped streaming)";
      }
      // POINT mode: the request or its answer may have been lost; ask again once per stall period.
      if (!config_.stream && now - request_s > stall_s) request_pending = false;
    } else {
      stalled = false;
    }
  }
  return true;
}

std::optional<PoseSample> FlockOfBirdsTracker::latest(int sensor) const {
  return channel_.latest(sensor);
}

NextResult FlockOfBirdsTracker::next(PoseSample& out, std::chrono::milliseconds timeout) {
  return channel_.wait_next(out, timeout);
}

TrackerHealth FlockOfBirdsTracker::health() const {
  const std::lock_guard lock(state_mutex_);
  return health_;
}

TrackerCounters FlockOfBirdsTracker::counters() const {
  const std::lock_guard lock(state_mutex_);
  TrackerCounters counters = counters_;
  counters.dropped_samples = channel_.dropped();
  return counters;
}

std::string FlockOfBirdsTracker::last_problem() const {
  const std::lock_guard lock(state_mutex_);
  return last_problem_;
}

}  // namespace gazelight::hmd::tracking
