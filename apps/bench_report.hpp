// The results of `gazelight bench`: per-stage latency percentiles, the renderer comparison table,
// its JSON form and a bar chart of it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::apps {

/// Nearest-rank percentiles of a set of milliseconds.
struct Percentiles {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
  size_t count = 0;
};
Percentiles percentiles(std::vector<double> values);

/// One stage of gazelight's stereo frame.
struct StageRow {
  std::string stage;
  Percentiles ms;
};

/// One renderer's stereo frame time, and the gazelight row it is compared with.
struct RendererRow {
  std::string name;
  bool is_gazelight = false;
  /// Empty when it ran; otherwise why not.
  std::string failure;
  Percentiles ms;
  /// For Mesa rows: the gazelight row measured against it and gazelight p50 / this row's p50.
  std::string compared_with;
  double ratio = 0.0;
};

/// Tracker latency of one source (`gazelight bench --latency`), milliseconds per stereo frame.
struct TrackerLatencyRow {
  /// The tracker source measured.
  std::string source;
  /// Empty when it ran; otherwise why not, naming the source.
  std::string failure;
  /// Newest sample's driver stamp → the frame latched its pose (the sample's age when taken).
  Percentiles sample_to_latch;
  /// Pose latched → present returned (rendering both eyes and the side-by-side copy).
  Percentiles latch_to_present;
  /// Newest sample's stamp → present returned, per frame.
  Percentiles sample_to_present;
  /// Threads that rendered the eyes.
  int render_threads = 1;
  /// The source's fault count at the end (framing faults, rejected records, stalls, I/O errors).
  uint64_t faults = 0;
};

struct BenchReport {
  std::string scene;
  std::string hmd;
  int eye_width = 0;
  int eye_height = 0;
  int threads = 1;
  int warmup_frames = 0;
  int frames = 0;
  int rounds = 0;
  std::string cpus;
  /// Stage rows per gazelight configuration (1 thread, N threads).
  std::vector<std::vector<StageRow>> stages;
  std::vector<std::string> stage_titles;
  bool allocations_counted = false;
  double allocations_per_frame = 0.0;
  uint64_t allocations_total = 0;
  std::vector<RendererRow> renderers;
  /// Empty unless the latency section ran.
  std::vector<TrackerLatencyRow> tracker_latency;
  double refresh_hz = 60.0;
};

std::string format_report(const BenchReport& report);
std::string report_json(const BenchReport& report);
/// Horizontal bars, one per renderer row and then two per tracker latency row (sample → latch,
/// latch → present), length ∝ p50 (p99 as a thin mark), as RGBA pixels.
Status write_report_chart(const BenchReport& report, const std::string& path);

}  // namespace gazelight::apps
