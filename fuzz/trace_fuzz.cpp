// Head-motion traces, CSV and JSON lines (the first non-comment character picks the format), and
// the replay of a trace that parses: poses sampled before, inside and after it.
#include "fuzz_target.hpp"
#include "gazelight/hmd/tracking/trace.hpp"

GAZELIGHT_FUZZ_TARGET(trace) {
  auto trace = gazelight::hmd::tracking::parse_trace(gazelight::fuzz::as_text(data, size), "fuzz-trace");
  if (!trace || trace->samples.empty()) return 0;
  const int sensor = trace->samples.front().sensor;
  const double start = trace->start_time();
  const double end = trace->end_time();
  for (const double t : {start - 1.0, start, 0.5 * (start + end), end, end + 1.0}) {
    (void)trace->sample_at(t, sensor);
  }
  return 0;
}
