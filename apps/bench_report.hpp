// The results of `gazelight bench`: per-stage latency percentiles, the renderer comparison table,
// its JSON form and a bar chart of it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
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

/// The live video texture section (`gazelight bench --video DEVICE`): frames paced at the HMD's
/// refresh, each taking the newest camera frame into the scene's screen texture first.
struct VideoTextureRow {
  /// The capture node measured.
  std::string device;
  /// Empty when it ran; otherwise why not, naming the device.
  std::string failure;
  /// The negotiated capture format ("YUYV") and size, and the rate the driver accepted (0: none set).
  std::string fourcc;
  int width = 0;
  int height = 0;
  double capture_rate_hz = 0.0;
  /// "video texture" (RunVideoSources::update(): take + convert + mean luminance) first, then the
  /// stages of the stereo frame as in BenchReport::stages, ms per stereo frame.
  std::vector<StageRow> stages;
  /// The "video texture" stage over the frames that showed a new video frame only (the conversion's
  /// cost; a repeated frame's update takes nothing from the exchange).
  Percentiles update_new_frames;
  /// Capture stamp of the video frame shown → present returned: over every frame, and over the
  /// frames that showed a new video frame (its age when first shown).
  Percentiles age_every_frame;
  Percentiles age_new_frames;
  uint64_t new_frames = 0;
  uint64_t repeated_frames = 0;
  /// Heap allocations in the measured frames, any thread (the capture thread's included).
  uint64_t allocations = 0;
  int render_threads = 1;
  /// The capture's counters at the end.
  uint64_t captured_frames = 0;
  uint64_t corrupt_frames = 0;
  uint64_t faults = 0;
};

/// `row` marked as not measured, with why (RendererRow, TrackerLatencyRow, VideoTextureRow).
template <typename Row>
Row failed_row(Row row, const std::string& why) {
  row.failure = why;
  return row;
}

/// What gazelight's stereo frames drew (the one-thread series), means per stereo frame.
struct FrameWorkRow {
  /// "on", "off" (--lod off) or "none" (the scene has no levels).
  std::string level_of_detail;
  /// The --foveation settings as "INSET:DIVISOR:SEAM", or empty (full resolution).
  std::string foveation;
  /// Each eye two views (a display-in-display HMD): the inset's and the wide one.
  bool display_in_display = false;
  /// Scene objects of both eyes, and of them those wholly outside the eye's view (not drawn).
  double objects = 0.0;
  double objects_outside_view = 0.0;
  double triangles_submitted = 0.0;
  /// Of the triangles submitted: facing away (culled), of no area once snapped to the subpixel
  /// grid (degenerate), outside the clip volume (clipped away), covering no pixel centre of the
  /// viewport and scissor (empty); the rest are rasterized.
  double triangles_culled = 0.0;
  double triangles_empty = 0.0;
  double triangles_degenerate = 0.0;
  double triangles_clipped_away = 0.0;
  double triangles_rasterized = 0.0;
  double fragments_written = 0.0;
  /// Objects at each level in the full-resolution selection, both eyes.
  std::array<double, 4> objects_at_level{};
};

/// With --foveation: the foveated eyes against full-resolution renders of the same frames.
struct FoveationCheckRow {
  int frames = 0;
  /// Both eyes of every checked frame: the inset's interior pixels and how many differ.
  uint64_t inset_pixels = 0;
  uint64_t inset_differing = 0;
  /// Over the pixels outside the insets.
  double periphery_psnr_db = 0.0;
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
  /// Empty unless the video section ran (one row per --video device).
  std::vector<VideoTextureRow> video;
  FrameWorkRow work;
  std::optional<FoveationCheckRow> foveation_check;
};

std::string format_report(const BenchReport& report);
std::string report_json(const BenchReport& report);
/// Horizontal bars, one per renderer row, then two per tracker latency row (sample → latch,
/// latch → present) and two per video row (video texture, frame age), length ∝ p50 (p99 as a thin
/// mark), as RGBA pixels.
Status write_report_chart(const BenchReport& report, const std::string& path);

}  // namespace gazelight::apps
