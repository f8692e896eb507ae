// A Tracker that plays a trace back (`replay:FILE`). Samples become due at their recorded times
// relative to the moment the tracker was opened (scaled by `speed`); with speed 0 every next() call
// returns the following sample at once. No thread: next() waits for the due time itself, so unlike
// the threaded drivers a ReplayTracker is used from one thread at a time.
#pragma once

#include <memory>
#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/trace.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"

namespace gazelight::hmd::tracking {

struct ReplayOptions {
  /// Playback speed: 1 real time, 2 twice as fast, 0 as fast as next() is called.
  double speed = 1.0;
};

/// Parses the option part of a replay source ("speed=1", "speed=max"); `spec` is everything after
/// "replay:". Returns the path and fills `options`.
Result<std::string> parse_replay_spec(std::string_view spec, ReplayOptions& options);

class ReplayTracker final : public Tracker {
 public:
  /// Loads the trace file; errors name the file and line.
  static Result<std::unique_ptr<ReplayTracker>> open(const std::string& path, const ReplayOptions& options);
  ReplayTracker(PoseTrace trace, std::string source, const ReplayOptions& options);

  const std::string& source() const override { return source_; }
  int sensor_count() const override { return sensor_count_; }
  std::optional<PoseSample> latest(int sensor) const override;
  NextResult next(PoseSample& out, std::chrono::milliseconds timeout) override;
  TrackerHealth health() const override;
  TrackerCounters counters() const override;
  std::string last_problem() const override { return {}; }

 private:
  /// Monotonic time at which trace sample `index` is due (and the time it is stamped with).
  double due_time(std::size_t index) const;

  PoseTrace trace_;
  std::string source_;
  ReplayOptions options_;
  int sensor_count_ = 1;
  double origin_s_ = 0.0;
  std::size_t next_index_ = 0;
};

}  // namespace gazelight::hmd::tracking
