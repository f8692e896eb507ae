// `gazelight track`: live poses from a head tracker, and recording traces for replay.
//   gazelight track show SOURCE [--json] [--count N] [--timeout S]
//   gazelight track record SOURCE --out FILE (--count N | --seconds S) [--timeout S]
// SOURCE is fob:DEVICE[,options], usb:VID:PID|BUS-PORT[,options] (docs/tracking.md) or
// replay:FILE[,speed=1|max].
#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>

#include <gazelight/hmd/tracking/trace.hpp>
#include <gazelight/hmd/tracking/tracker.hpp>
#include <gazelight/platform/file_output.hpp>

#include "cmd_track.hpp"
#include "run_tracker_source.hpp"

namespace gazelight::apps {
namespace {

using hmd::tracking::NextResult;
using hmd::tracking::PoseSample;
using hmd::tracking::Tracker;

std::atomic<bool> g_interrupted{false};

void on_interrupt(int /*signal*/) {
  g_interrupted.store(true);
}

// Ctrl-C ends the loop normally, so the tracker's destructor puts the bird to sleep.
class InterruptScope {
 public:
  InterruptScope() {
    g_interrupted.store(false);
    previous_ = std::signal(SIGINT, on_interrupt);
  }
  ~InterruptScope() { std::signal(SIGINT, previous_); }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  void (*previous_)(int) = nullptr;
};

OpenedTracker open_source(const std::string& spec) {
  return open_tracker_source(spec, TrackerUse::kInspect);
}

std::chrono::milliseconds wait_slice() {
  return std::chrono::milliseconds(100);
}

// Waits for the next sample; false (with a message) when the source ended, failed or stayed quiet.
bool next_sample(Tracker& tracker, PoseSample& out, double timeout_s, bool& ended, std::string& message) {
  const double deadline = hmd::tracking::monotonic_seconds() + timeout_s;
  while (!g_interrupted.load()) {
    const NextResult result = tracker.next(out, wait_slice());
    if (result == NextResult::sample) return true;
    if (result == NextResult::ended) {
      ended = true;
      const std::string problem = tracker.last_problem();
      if (tracker.health() == hmd::tracking::TrackerHealth::failed) message = problem;
      return false;
    }
    if (hmd::tracking::monotonic_seconds() > deadline) {
      message = tracker.source() + ": no sample for " + std::to_string(timeout_s) + " s (health " +
                hmd::tracking::health_name(tracker.health()) + ")";
      if (const std::string problem = tracker.last_problem(); !problem.empty()) message += ": " + problem;
      return false;
    }
  }
  return false;
}

}  // namespace

int run_track_show(const TrackShowOptions& options) {
  OpenedTracker opened = open_source(options.source);
  if (!opened.tracker) {
    std::fprintf(stderr, "gazelight track show: %s\n", opened.error.c_str());
    return opened.exit_code;
  }
  Tracker& tracker = *opened.tracker;
  if (!options.json && !opened.description.empty()) {
    std::printf("%s: %s\n", tracker.source().c_str(), opened.description.c_str());
  }
  const InterruptScope interrupt_scope;
  double first_time = 0.0;
  double last_print = -1.0;
  long shown = 0;
  long since_print = 0;
  for (long n = 0; options.count == 0 || n < options.count; ++n) {
    PoseSample sample;
    bool ended = false;
    std::string message;
    if (!next_sample(tracker, sample, options.timeout_s, ended, message)) {
      if (g_interrupted.load()) break;
      if (ended && message.empty()) {
        if (options.count != 0)
          std::fprintf(stderr, "gazelight track show: %s ended after %ld samples\n", tracker.source().c_str(),
                       n);
        break;
      }
      std::fprintf(stderr, "gazelight track show: %s\n", message.c_str());
      return kExitFailure;
    }
    if (n == 0) first_time = sample.time_s;
    const double t = sample.time_s - first_time;
    if (options.json) {
      std::printf("%s\n", hmd::tracking::format_sample_json(sample, t).c_str());
      std::fflush(stdout);
      ++shown;
      continue;
    }
    // Human output: about ten lines a second, with the rate and the age of the newest sample.
    ++since_print;
    const double now = hmd::tracking::monotonic_seconds();
    if (last_print >= 0.0 && now - last_print < 0.1 && n + 1 != options.count) continue;
    const double rate = last_print >= 0.0 ? static_cast<double>(since_print) / (now - last_print) : 0.0;
    const auto latest = tracker.latest(sample.sensor);
    const double age_ms = latest ? (now - latest->time_s) * 1000.0 : 0.0;
    const auto euler = hmd::tracking::euler_from_orientation(sample.orientation);
    std::printf(
        "t %9.3f s  sensor %d  pos %8.4f %8.4f %8.4f m  az %7.2f el %6.2f roll %7.2f deg  rate %6.1f Hz  "
        "age %6.1f ms  faults %llu  %s\n",
        t, sample.sensor, sample.position_m.x, sample.position_m.y, sample.position_m.z, euler.azimuth,
        euler.elevation, euler.roll, rate, age_ms,
        static_cast<unsigned long long>(tracker.counters().faults()),
        hmd::tracking::health_name(tracker.health()));
    std::fflush(stdout);
    last_print = now;
    since_print = 0;
    ++shown;
  }
  return kExitOk;
}

int run_track_record(const TrackRecordOptions& options) {
  if ((options.count > 0) == (options.seconds > 0.0)) {
    std::fprintf(stderr, "gazelight track record: give exactly one of --count N or --seconds S\n");
    return kExitBadInput;
  }
  Result<hmd::tracking::TraceFormat> format = hmd::tracking::TraceFormat::csv;
  if (options.format == "csv") {
    format = hmd::tracking::TraceFormat::csv;
  } else if (options.format == "jsonl") {
    format = hmd::tracking::TraceFormat::json_lines;
  } else if (options.format.empty()) {
    format = hmd::tracking::trace_format_for_path(options.out);
  } else {
    format = Error{"--format '" + options.format + "': expected csv or jsonl"};
  }
  if (!format) {
    std::fprintf(stderr, "gazelight track record: %s%s\n", format.error().message.c_str(),
                 options.format.empty() ? ", or --format csv|jsonl" : "");
    return kExitBadInput;
  }
  OpenedTracker opened = open_source(options.source);
  if (!opened.tracker) {
    std::fprintf(stderr, "gazelight track record: %s\n", opened.error.c_str());
    return opened.exit_code;
  }
  Tracker& tracker = *opened.tracker;
  // Checked once the source is open, so a replay's own trace counts as an input: an output that
  // is a directory or the trace being replayed is bad input, not a failed write.
  if (Result<platform::OutputTarget> target = platform::check_output_path(options.out); !target) {
    std::fprintf(stderr, "gazelight track record: %s\n", target.error().message.c_str());
    return kExitBadInput;
  }
  auto writer = hmd::tracking::TraceWriter::create(options.out, *format);
  if (!writer) {
    std::fprintf(stderr, "gazelight track record: %s\n", writer.error().message.c_str());
    return kExitFailure;
  }
  const InterruptScope interrupt_scope;
  const double started = hmd::tracking::monotonic_seconds();
  double first_time = 0.0;
  long recorded = 0;
  for (;;) {
    if (options.count > 0 && recorded >= options.count) break;
    if (options.seconds > 0.0 &&
        hmd::tracking::monotonic_seconds() - started > options.seconds + options.timeout_s) {
      break;
    }
    PoseSample sample;
    bool ended = false;
    std::string message;
    if (!next_sample(tracker, sample, options.timeout_s, ended, message)) {
      if (g_interrupted.load() || (ended && message.empty())) break;
      std::fprintf(stderr, "gazelight track record: %s (%ld samples kept in %s)\n", message.c_str(), recorded,
                   writer->written_path().c_str());
      return kExitFailure;
    }
    if (recorded == 0) first_time = sample.time_s;
    const double t = sample.time_s - first_time;
    if (options.seconds > 0.0 && t > options.seconds) break;
    if (Status s = writer->append(sample, t); !s) {
      std::fprintf(stderr, "gazelight track record: %s\n", s.error().message.c_str());
      return kExitFailure;
    }
    ++recorded;
  }
  if (Status s = writer->finish(); !s) {
    std::fprintf(stderr, "gazelight track record: %s\n", s.error().message.c_str());
    return kExitFailure;
  }
  const auto counters = tracker.counters();
  std::fprintf(stderr,
               "gazelight track record: %ld samples from %s to %s (faults %llu, reconnections %llu)\n",
               recorded, tracker.source().c_str(), options.out.c_str(),
               static_cast<unsigned long long>(counters.faults()),
               static_cast<unsigned long long>(counters.reconnects));
  return recorded > 0 ? kExitOk : kExitFailure;
}

}  // namespace gazelight::apps
