// Head-motion traces: timestamped poses in a file, recorded from any tracker and replayed, and the
// format of the demos' scripted head paths. Two text formats (docs/tracking.md):
//
// CSV (.csv): an optional "# ..." comment block, the header line `t,x,y,z,qw,qx,qy,qz` (optionally
//   followed by `,sensor,faults`), then one sample a line. t in seconds, position in metres,
//   orientation as a unit quaternion w, x, y, z (body → tracker frame).
// JSON lines (.jsonl, .json, .ndjson): one object a line, exactly what `gazelight track show --json`
//   prints: {"t": s, "position": [x,y,z], "euler_deg": [az,el,roll], "quaternion": [w,x,y,z],
//   "faults": n} (plus "sensor": i for sensors other than 0). euler_deg is informative; on reading the
//   quaternion is authoritative and euler_deg is ignored.
//
// Reading checks every line: field count, numbers, finite values, a unit quaternion (|q| within 1 %,
// then normalised), non-decreasing time. Errors name the file and the line.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/tracking/pose.hpp"
#include "gazelight/platform/file_output.hpp"

namespace gazelight::hmd::tracking {

enum class TraceFormat : std::uint8_t { csv, json_lines };

/// Format from the file name's extension; fails naming the path for an unknown extension.
Result<TraceFormat> trace_format_for_path(std::string_view path);

struct PoseTrace {
  /// In time order (non-decreasing t).
  std::vector<PoseSample> samples;

  double start_time() const { return samples.empty() ? 0.0 : samples.front().time_s; }
  double end_time() const { return samples.empty() ? 0.0 : samples.back().time_s; }
  /// Pose of `sensor` at time t: linear position and slerped orientation between the neighbouring
  /// samples, held at the ends. The trace must contain a sample of that sensor.
  PoseSample sample_at(double t, int sensor = 0) const;
};

/// Parses trace text; `name` (usually the path) prefixes every error as "name:line: ...".
/// The format is told by the first non-blank, non-comment character: '{' means JSON lines.
Result<PoseTrace> parse_trace(std::string_view text, std::string_view name);
/// Reads and parses a trace file.
Result<PoseTrace> load_trace(const std::string& path);

/// One sample as a JSON line (no newline), with `t` in place of the sample's own time.
std::string format_sample_json(const PoseSample& sample, double t);
/// One sample as a CSV line (no newline) with the sensor,faults columns, `t` as above.
std::string format_sample_csv(const PoseSample& sample, double t);
/// The CSV header block (comment plus column line, newline-terminated).
std::string csv_trace_header();

/// Writes samples to a file as they come (a recording may be cut short and stays readable up to
/// the last full line). A regular file (or a new one) is written to PATH.partial and renamed to
/// PATH on finish() (a recording cut short leaves PATH.partial); a character device or FIFO
/// (/dev/stdout, a pipe) gets each line as it comes; an input being read is refused
/// (platform/file_output.hpp).
class TraceWriter {
 public:
  static Result<TraceWriter> create(const std::string& path, TraceFormat format);

  /// Appends one sample with trace time `t`.
  Status append(const PoseSample& sample, double t);
  /// Flushes, closes and moves the file into place.
  Status finish();
  /// Where the samples go until finish(): PATH.partial, or PATH itself for a device or FIFO.
  const std::string& written_path() const { return file_.written_path(); }

 private:
  TraceWriter(platform::OutputFile file, TraceFormat format);

  platform::OutputFile file_;
  bool open_ = true;
  TraceFormat format_ = TraceFormat::csv;
};

/// Writes a whole trace (times as stored) atomically.
Status save_trace(const PoseTrace& trace, const std::string& path, TraceFormat format);

}  // namespace gazelight::hmd::tracking
