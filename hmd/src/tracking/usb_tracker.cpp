#include "gazelight/hmd/tracking/usb_tracker.hpp"

#include "usb_connection.hpp"

namespace gazelight::hmd::tracking {
namespace {

double to_seconds(std::chrono::milliseconds ms) {
  return std::chrono::duration<double>(ms).count();
}

}  // namespace

UsbTracker::UsbTracker(const UsbTrackerConfig& config, std::unique_ptr<UsbReportDecoder> decoder)
    : config_(config), source_(config.source()), decoder_(std::move(decoder)) {}

Result<std::unique_ptr<UsbTracker>> UsbTracker::open(const UsbTrackerConfig& config) {
  auto tracker = std::make_unique<UsbTracker>(config, make_usb_report_decoder(config));
  if (Status s = tracker->connect(); !s) return s.error();
  tracker->reader_ = std::thread([t = tracker.get()] { t->reader_loop(); });
  return tracker;
}

UsbTracker::~UsbTracker() {
  stop_.store(true);
  if (reader_.joinable()) reader_.join();
  connection_.reset();  // releases the interface: the kernel driver comes back
  channel_.close();
  const std::lock_guard lock(state_mutex_);
  health_ = TrackerHealth::stopped;
}

Status UsbTracker::connect() {
  auto connection = UsbConnection::open(config_, *this);
  if (!connection) return connection.error();
  connection_ = std::move(connection.value());
  decoder_->reset();
  last_sequence_.reset();  // a re-plugged device may restart its counter
  const std::lock_guard lock(state_mutex_);
  description_ = connection_->description();
  return {};
}

void UsbTracker::on_report(std::span<const std::uint8_t> report, double arrival_s) {
  auto decoded = decoder_->decode(report, arrival_s);
  const std::lock_guard lock(state_mutex_);
  if (!decoded) {
    ++counters_.rejected_records;
    last_problem_ = source_ + ": rejected a " + std::to_string(report.size()) +
                    "-byte report: " + decoded.error().message;
    return;
  }
  if (decoded->sequence) {
    const std::uint32_t modulus = decoded->sequence_modulus;
    if (last_sequence_ && modulus > 0) {
      const std::uint32_t expected = (*last_sequence_ + 1) % modulus;
      const std::uint32_t gap = (*decoded->sequence + modulus - expected) % modulus;
      if (gap != 0) {
        ++counters_.framing_faults;
        // A huge "gap" is a repeated or reordered report, not lost ones.
        if (gap < modulus / 2) usb_counters_.lost_reports += gap;
        last_problem_ = source_ + ": report sequence jumped from " + std::to_string(*last_sequence_) +
                        " to " + std::to_string(*decoded->sequence);
      }
    }
    last_sequence_ = decoded->sequence;
  }
  if (decoded->device_fault) ++usb_counters_.device_faults;
  PoseSample sample = decoded->pose;
  sample.fault_count = counters_.faults();
  if (sample.sensor >= sensor_count_.load()) sensor_count_.store(sample.sensor + 1);
  ++counters_.samples;
  health_ = TrackerHealth::ok;
  channel_.publish(sample);
}

void UsbTracker::on_zero_length_transfer() {
  const std::lock_guard lock(state_mutex_);
  ++usb_counters_.zero_length_transfers;
}

void UsbTracker::on_transfer_error(const char* what) {
  const std::lock_guard lock(state_mutex_);
  ++counters_.io_errors;
  last_problem_ = source_ + ": " + what;
}

void UsbTracker::reader_loop() {
  const double stall_s = to_seconds(config_.stall_timeout);
  double last_samples_change_s = monotonic_seconds();
  std::uint64_t seen_samples = 0;
  bool stalled = false;
  double next_attempt_s = 0.0;
  while (!stop_.load()) {
    if (!connection_) {
      const double now = monotonic_seconds();
      if (now < next_attempt_s) {
        std::this_thread::sleep_for(std::min(config_.poll_slice, config_.reconnect_interval));
        continue;
      }
      next_attempt_s = now + to_seconds(config_.reconnect_interval);
      if (Status s = connect(); !s) continue;  // still away: the unplug message stays
      const std::lock_guard lock(state_mutex_);
      ++counters_.reconnects;
      health_ = TrackerHealth::starting;
      last_problem_ = source_ + ": reconnected (" + description_ + ")";
      last_samples_change_s = now;
      stalled = false;
      continue;
    }
    connection_->handle_events(config_.poll_slice);
    const double now = monotonic_seconds();
    if (connection_->gone()) {
      const std::string reason = connection_->gone_reason();
      connection_.reset();
      const std::lock_guard lock(state_mutex_);
      ++counters_.disconnects;
      health_ = TrackerHealth::reconnecting;
      last_problem_ = source_ + ": " + reason + "; looking for it again every " +
                      std::to_string(config_.reconnect_interval.count()) + " ms";
      next_attempt_s = now + to_seconds(config_.reconnect_interval);
      continue;
    }
    const std::lock_guard lock(state_mutex_);
    if (counters_.samples != seen_samples) {
      seen_samples = counters_.samples;
      last_samples_change_s = now;
      stalled = false;
    } else if (!stalled && now - last_samples_change_s > stall_s) {
      stalled = true;
      ++counters_.stalls;
      health_ = TrackerHealth::stalled;
      last_problem_ = source_ + ": no report for " + std::to_string(config_.stall_timeout.count()) +
                      " ms (tracker stalled: the device stopped sending)";
    }
  }
}

std::optional<PoseSample> UsbTracker::latest(int sensor) const {
  return channel_.latest(sensor);
}

NextResult UsbTracker::next(PoseSample& out, std::chrono::milliseconds timeout) {
  return channel_.wait_next(out, timeout);
}

TrackerHealth UsbTracker::health() const {
  const std::lock_guard lock(state_mutex_);
  return health_;
}

TrackerCounters UsbTracker::counters() const {
  const std::lock_guard lock(state_mutex_);
  TrackerCounters counters = counters_;
  counters.dropped_samples = channel_.dropped();
  return counters;
}

UsbTrackerCounters UsbTracker::usb_counters() const {
  const std::lock_guard lock(state_mutex_);
  return usb_counters_;
}

std::string UsbTracker::last_problem() const {
  const std::lock_guard lock(state_mutex_);
  return last_problem_;
}

std::string UsbTracker::device_description() const {
  const std::lock_guard lock(state_mutex_);
  return description_;
}

}  // namespace gazelight::hmd::tracking
