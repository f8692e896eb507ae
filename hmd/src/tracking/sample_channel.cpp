#include "gazelight/hmd/tracking/sample_channel.hpp"

#include <algorithm>

namespace gazelight::hmd::tracking {

SampleChannel::SampleChannel(std::size_t capacity) : ring_(std::max<std::size_t>(capacity, 1)) {}

void SampleChannel::publish(const PoseSample& sample) {
  {
    const std::lock_guard lock(mutex_);
    if (closed_) return;
    if (queued_ == ring_.size()) {
      // Keep the newest: a consumer that fell behind loses history, never freshness.
      read_index_ = (read_index_ + 1) % ring_.size();
      --queued_;
      ++dropped_;
    }
    ring_[(read_index_ + queued_) % ring_.size()] = sample;
    ++queued_;
    ++published_;
    if (sample.sensor >= 0 && sample.sensor < kMaxSensors)
      latest_[static_cast<std::size_t>(sample.sensor)] = sample;
  }
  ready_.notify_all();
}

std::optional<PoseSample> SampleChannel::latest(int sensor) const {
  if (sensor < 0 || sensor >= kMaxSensors) return std::nullopt;
  const std::lock_guard lock(mutex_);
  return latest_[static_cast<std::size_t>(sensor)];
}

NextResult SampleChannel::wait_next(PoseSample& out, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [this] { return queued_ > 0 || closed_; })) return NextResult::timeout;
  if (queued_ == 0) return NextResult::ended;
  out = ring_[read_index_];
  read_index_ = (read_index_ + 1) % ring_.size();
  --queued_;
  return NextResult::sample;
}

void SampleChannel::close() {
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::uint64_t SampleChannel::published() const {
  const std::lock_guard lock(mutex_);
  return published_;
}

std::uint64_t SampleChannel::dropped() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace gazelight::hmd::tracking
