// The one interface every head tracker implements (Flock of Birds, USB trackers, replayed traces):
// timestamped poses, a health state and fault counters.
//
// Threaded drivers deliver samples through a SampleChannel (sample_channel.hpp); a render loop
// calls latest() as late as possible before each eye (late latching), a recorder calls next() to see
// every sample in order.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "gazelight/hmd/tracking/pose.hpp"

namespace gazelight::hmd::tracking {

enum class TrackerHealth : std::uint8_t {
  starting,      ///< opened, no sample yet
  ok,            ///< samples arriving
  stalled,       ///< no sample for longer than the driver's stall timeout; may recover by itself
  failed,        ///< the device failed for good (I/O error, no reconnection); last_problem() says why
  reconnecting,  ///< the device went away (unplugged, hung up); the driver is looking for it again
  ended,         ///< a finite source (replay) has delivered everything
  stopped,       ///< shut down
};

const char* health_name(TrackerHealth health);

/// Counters since the tracker was opened. A driver fills those that apply to it.
struct TrackerCounters {
  std::uint64_t samples = 0;           ///< poses delivered
  std::uint64_t framing_faults = 0;    ///< times the byte stream lost record sync (garbage, lost bytes)
  std::uint64_t discarded_bytes = 0;   ///< bytes thrown away while resynchronising
  std::uint64_t rejected_records = 0;  ///< complete records that failed a plausibility check
  std::uint64_t stalls = 0;            ///< times the tracker went quiet past the stall timeout
  std::uint64_t io_errors = 0;         ///< failed reads or writes
  std::uint64_t dropped_samples = 0;   ///< samples overwritten before next() read them (consumer slow)
  std::uint64_t disconnects = 0;  ///< times the device went away (unplugged, hung up, stopped responding)
  std::uint64_t reconnects = 0;   ///< times it was opened and answering again afterwards

  /// Everything that indicates the device or link misbehaved (dropped_samples is the consumer's doing).
  std::uint64_t faults() const { return framing_faults + rejected_records + stalls + io_errors; }
};

enum class NextResult : std::uint8_t {
  sample,   ///< `out` holds the next sample
  timeout,  ///< nothing arrived within the timeout
  ended,    ///< no more samples will come (replay finished, tracker failed or stopped)
};

class Tracker {
 public:
  virtual ~Tracker() = default;
  Tracker() = default;
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  /// The source as the user named it, e.g. "fob:/dev/ttyUSB0" or "replay:path.csv".
  virtual const std::string& source() const = 0;
  /// Number of sensors (birds) reporting; samples carry sensor indices 0 … count−1.
  virtual int sensor_count() const = 0;
  /// Newest sample of `sensor`, without waiting; empty before the first one. Never blocks for I/O.
  virtual std::optional<PoseSample> latest(int sensor) const = 0;
  /// The sample after the one the previous next() returned (any sensor, in arrival order), waiting at
  /// most `timeout`. A consumer that falls far behind loses the oldest samples (dropped_samples).
  virtual NextResult next(PoseSample& out, std::chrono::milliseconds timeout) = 0;
  virtual TrackerHealth health() const = 0;
  virtual TrackerCounters counters() const = 0;
  /// The most recent fault or failure, in words naming the device; empty when there was none.
  virtual std::string last_problem() const = 0;
};

}  // namespace gazelight::hmd::tracking
