// The hand-off between a tracker's reader thread and its consumers: a fixed-capacity queue of
// samples in arrival order plus the newest sample of each sensor. publish() never allocates, so a
// reader thread can call it per record.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/hmd/tracking/tracker.hpp"

namespace gazelight::hmd::tracking {

class SampleChannel {
 public:
  /// Sensors beyond this are not tracked by latest() (the Flock of Birds addresses at most 14).
  static constexpr int kMaxSensors = 16;

  explicit SampleChannel(std::size_t capacity = 256);

  /// Appends a sample; when the queue is full the oldest queued sample is dropped and counted.
  void publish(const PoseSample& sample);
  /// Newest published sample of `sensor`.
  std::optional<PoseSample> latest(int sensor) const;
  /// Oldest unread sample, waiting up to `timeout`; `ended` once closed and drained.
  NextResult wait_next(PoseSample& out, std::chrono::milliseconds timeout);
  /// No more samples will be published; wakes waiters.
  void close();

  std::uint64_t published() const;
  std::uint64_t dropped() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<PoseSample> ring_;
  std::size_t read_index_ = 0;
  std::size_t queued_ = 0;
  std::array<std::optional<PoseSample>, kMaxSensors> latest_{};
  std::uint64_t published_ = 0;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace gazelight::hmd::tracking
