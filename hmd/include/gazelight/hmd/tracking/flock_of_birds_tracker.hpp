// The Ascension Flock of Birds over RS-232 as a hmd::tracking::Tracker (`fob:` sources).
//
// Opening resets the flock (RTS pulse, when the port has an RTS line), configures each bird
// (hemisphere, position scaling, record format; FBB addressing and group mode when there are several
// birds), checks with one POINT request that a bird answers, then starts a reader thread that
// decodes records (resynchronising on the phasing bit), stamps them with the monotonic clock and
// hands them over through a SampleChannel. In STREAM mode the bird sends continuously; in POINT
// mode the thread requests each record. No record for `stall_timeout` → health `stalled` (counted;
// it recovers when records return). When the port fails (a USB serial adapter unplugged, the far end
// of a pty closed, an I/O error) the health turns `reconnecting`: the thread reopens the device path
// every `reconnect_interval`, configures and probes the flock again as at opening, and resumes — a
// re-plugged adapter or a power-cycled bird costs only the gap. Destruction stops the thread (it
// never waits longer than `poll_slice` for the device), stops streaming (POINT) and puts the flock
// to sleep (SLEEP).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/flock_of_birds_records.hpp"
#include "gazelight/hmd/tracking/sample_channel.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"
#include "gazelight/platform/serial_port.hpp"

namespace gazelight::hmd::tracking {

enum class BirdHemisphere : std::uint8_t { forward, aft, upper, lower, left, right };

struct FlockOfBirdsConfig {
  std::string device;
  int baud = 38400;
  BirdHemisphere hemisphere = BirdHemisphere::forward;
  /// Position full scale in inches: 36 (standard), 72 (CHANGE position scaling = 1) or 144 (the
  /// extended range transmitter, whose scale is fixed: no command is sent).
  double full_scale_inches = 36.0;
  hmd::tracking::BirdRecordFormat format = hmd::tracking::BirdRecordFormat::position_angles;
  /// STREAM mode (the bird sends continuously); false: POINT mode (one request per record).
  bool stream = true;
  /// Birds on the Fast Bird Bus, addresses 1 … bird_count. More than one: FBB auto-configuration
  /// and group mode (each record carries its bird's address).
  int bird_count = 1;

  std::chrono::milliseconds reset_hold{200};         ///< RTS held high
  std::chrono::milliseconds reset_settle{1000};      ///< after releasing RTS, before commands
  std::chrono::milliseconds autoconfig_settle{600};  ///< after FBB auto-configuration
  std::chrono::milliseconds answer_timeout{1000};    ///< for the POINT probe when opening
  std::chrono::milliseconds stall_timeout{250};      ///< no record for this long → stalled
  std::chrono::milliseconds poll_slice{20};          ///< reader thread's longest wait on the port
  /// After the port fails, how often the device is reopened; 0: never (the tracker fails).
  std::chrono::milliseconds reconnect_interval{250};
};

/// Parses the part of a source after "fob:": DEVICE[,baud=N][,hemisphere=forward|aft|upper|lower|
/// left|right][,range=36|72|144|standard|ert][,mode=pos-angles|pos-quat|pos-matrix][,birds=N]
/// [,report=stream|point][,stall_ms=N][,reconnect_ms=N]. Errors name the option and the allowed
/// values.
Result<FlockOfBirdsConfig> parse_flock_of_birds_spec(std::string_view spec);

class FlockOfBirdsTracker final : public hmd::tracking::Tracker {
 public:
  /// Opens, configures and probes the flock; fails with a message naming the device when it cannot
  /// be opened or does not answer like a Flock of Birds.
  static Result<std::unique_ptr<FlockOfBirdsTracker>> open(const FlockOfBirdsConfig& config);
  ~FlockOfBirdsTracker() override;

  const std::string& source() const override { return source_; }
  int sensor_count() const override { return config_.bird_count; }
  std::optional<hmd::tracking::PoseSample> latest(int sensor) const override;
  hmd::tracking::NextResult next(hmd::tracking::PoseSample& out, std::chrono::milliseconds timeout) override;
  hmd::tracking::TrackerHealth health() const override;
  hmd::tracking::TrackerCounters counters() const override;
  std::string last_problem() const override;

  /// Whether the port let the driver pulse RTS (pseudo-terminals do not).
  bool hardware_reset_done() const { return hardware_reset_done_.load(); }

  FlockOfBirdsTracker(const FlockOfBirdsConfig& config, platform::SerialPort port);

 private:
  Status configure();
  Status probe();
  void reader_loop();
  /// Reads and publishes records until stopped (true) or the port fails (false).
  bool stream_records();
  /// Reopens, reconfigures and probes the device until it answers (true) or the tracker is
  /// stopped (false).
  bool reconnect();
  /// Sleeps for `duration` in `poll_slice` steps; false when stopped meanwhile.
  bool pause(std::chrono::milliseconds duration) const;
  /// Decodes one framed record and publishes it; false when the record was rejected.
  bool handle_record(std::span<const std::uint8_t> record, double arrival_s);
  void note_problem(const std::string& text);
  Status send(std::initializer_list<std::uint8_t> bytes);

  FlockOfBirdsConfig config_;
  std::string source_;
  platform::SerialPort port_;
  hmd::tracking::BirdRecordFramer framer_;
  hmd::tracking::SampleChannel channel_;
  std::atomic<bool> hardware_reset_done_{false};  // set again by a reconnection

  mutable std::mutex state_mutex_;  // guards the three members below
  hmd::tracking::TrackerCounters counters_;
  hmd::tracking::TrackerHealth health_ = hmd::tracking::TrackerHealth::starting;
  std::string last_problem_;

  std::atomic<bool> stop_{false};
  std::thread reader_;
};

}  // namespace gazelight::hmd::tracking
