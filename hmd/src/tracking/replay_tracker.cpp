#include "gazelight/hmd/tracking/replay_tracker.hpp"

#include <algorithm>
#include <charconv>
#include <thread>

#include "source_options.hpp"

namespace gazelight::hmd::tracking {

Result<std::string> parse_replay_spec(std::string_view spec, ReplayOptions& options) {
  // Paths containing commas are not supported: the first comma starts the options.
  SourceSpec parts = split_source_spec(spec);
  std::string path(parts.device);
  if (path.empty()) return Error{"replay source needs a file: replay:FILE[,speed=1|max]"};
  SourceOption option;
  while (take_source_option(parts.options, option)) {
    const std::string_view key = option.key;
    const std::string_view value = option.value;
    if (key == "speed") {
      if (value == "max") {
        options.speed = 0.0;
        continue;
      }
      double speed = 0.0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), speed);
      if (ec != std::errc{} || ptr != value.data() + value.size() || !(speed > 0.0) || speed > 1000.0) {
        return Error{"replay:" + std::string(spec) +
                     ": speed must be a number in (0, 1000] or \"max\", got \"" + std::string(value) + "\""};
      }
      options.speed = speed;
    } else {
      return Error{"replay:" + std::string(spec) + ": unknown option \"" + std::string(option.text) +
                   "\" (known: speed=1|max)"};
    }
  }
  return path;
}

Result<std::unique_ptr<ReplayTracker>> ReplayTracker::open(const std::string& path,
                                                           const ReplayOptions& options) {
  auto trace = load_trace(path);
  if (!trace) return trace.error();
  return std::make_unique<ReplayTracker>(std::move(trace.value()), "replay:" + path, options);
}

ReplayTracker::ReplayTracker(PoseTrace trace, std::string source, const ReplayOptions& options)
    : trace_(std::move(trace)),
      source_(std::move(source)),
      options_(options),
      origin_s_(monotonic_seconds()) {
  for (const PoseSample& s : trace_.samples) sensor_count_ = std::max(sensor_count_, s.sensor + 1);
}

double ReplayTracker::due_time(std::size_t index) const {
  const double trace_time = trace_.samples[index].time_s - trace_.start_time();
  if (options_.speed <= 0.0) return trace_.samples[index].time_s;
  return origin_s_ + trace_time / options_.speed;
}

std::optional<PoseSample> ReplayTracker::latest(int sensor) const {
  // Paced: whatever is due by now. Unpaced: whatever next() has handed out.
  std::size_t end = next_index_;
  if (options_.speed > 0.0) {
    const double now = monotonic_seconds();
    while (end < trace_.samples.size() && due_time(end) <= now) ++end;
  }
  for (std::size_t i = end; i > 0; --i) {
    const PoseSample& s = trace_.samples[i - 1];
    if (s.sensor == sensor) {
      PoseSample out = s;
      out.time_s = due_time(i - 1);
      return out;
    }
  }
  return std::nullopt;
}

NextResult ReplayTracker::next(PoseSample& out, std::chrono::milliseconds timeout) {
  if (next_index_ >= trace_.samples.size()) return NextResult::ended;
  if (options_.speed > 0.0) {
    const double wait = due_time(next_index_) - monotonic_seconds();
    const double limit = std::chrono::duration<double>(timeout).count();
    if (wait > limit) {
      std::this_thread::sleep_for(timeout);
      return NextResult::timeout;
    }
    if (wait > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  }
  out = trace_.samples[next_index_];
  out.time_s = due_time(next_index_);
  ++next_index_;
  return NextResult::sample;
}

TrackerHealth ReplayTracker::health() const {
  if (next_index_ >= trace_.samples.size()) return TrackerHealth::ended;
  return next_index_ == 0 ? TrackerHealth::starting : TrackerHealth::ok;
}

TrackerCounters ReplayTracker::counters() const {
  TrackerCounters counters;
  counters.samples = next_index_;
  return counters;
}

}  // namespace gazelight::hmd::tracking
