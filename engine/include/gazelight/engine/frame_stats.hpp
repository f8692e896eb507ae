// Per-frame latency reports: the stage times of one eye's render (FrameTimings, frame_loop.hpp) and of
// one presented frame of `gazelight run` (FrameReport: pose → scene → controllers → lighting → raster
// → present, and the motion-to-photon estimate), their p50 / p99 / max summaries, and the displayed
// RGBA of a colour buffer, shared by `gazelight run`, `gazelight figure` and the tests.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine {

struct Percentiles {
  double p50 = 0.0, p99 = 0.0, max = 0.0;
};

/// Nearest-rank percentiles of `values` (all zero when empty).
Percentiles percentiles(std::vector<double> values);

/// A text table: one row per stage (controllers, lighting, raster, total) with p50, p99 and max in
/// milliseconds over `frames`.
std::string latency_summary(std::span<const FrameTimings> frames);

/// One presented frame (one present() of the presenter: both eyes side-by-side, one eye
/// frame-sequential). Stage times are summed over the eyes the frame carries, in milliseconds.
struct FrameReport {
  /// Refresh the frame went out at (the display's counter).
  uint64_t refresh_index = 0;
  /// Eyes rendered into it (1 or 2).
  uint32_t eyes = 0;
  /// Latching the head pose (tracker read and prediction) before each eye.
  double pose_ms = 0.0;
  /// Scene-graph update (transforms and animation).
  double scene_ms = 0.0;
  double controllers_ms = 0.0;
  double lighting_ms = 0.0;
  double raster_ms = 0.0;
  /// The presenter: copy or conversion into the back buffer, then waiting for the refresh.
  double present_ms = 0.0;
  /// Newest tracker sample behind the frame's oldest eye pose → the time the display reported for
  /// the refresh (flip event, pacer tick, or the end of the write for the PNG sink).
  double motion_to_photon_ms = 0.0;
  /// How far the first eye's pose was predicted beyond its newest sample (after the clamp).
  double prediction_ms = 0.0;

  /// Everything between the first latch and the present returning.
  double total_ms() const {
    return pose_ms + scene_ms + controllers_ms + lighting_ms + raster_ms + present_ms;
  }
};

/// The newest `capacity` frame reports; older ones are overwritten. All memory is allocated by the
/// constructor: add() never allocates, so the frame loop can log every frame.
class FrameReportLog {
 public:
  explicit FrameReportLog(size_t capacity);

  void add(const FrameReport& report);
  /// Reports held (at most the capacity).
  size_t size() const { return count_; }
  /// Reports ever added.
  uint64_t total_added() const { return added_; }
  /// Report `i` of those held, oldest first.
  const FrameReport& operator[](size_t i) const;
  /// The held reports, oldest first (allocates: for the end-of-run summary).
  std::vector<FrameReport> ordered() const;

 private:
  std::vector<FrameReport> ring_;
  size_t next_ = 0;
  size_t count_ = 0;
  uint64_t added_ = 0;
};

/// A text table over `frames`: one row per stage (pose, scene, controllers, lighting, raster,
/// present, frame total) and the motion-to-photon estimate, with p50, p99 and max in milliseconds.
std::string frame_report_summary(std::span<const FrameReport> frames);

/// Counts of `values` (milliseconds) in `bins` equal bins from 0 to `max_ms`; larger values land in
/// the last bin.
std::vector<uint32_t> histogram(std::span<const double> values, double max_ms, size_t bins);

/// The buffer read back as 8-bit RGBA rows top to bottom, alpha 255 (what a display shows).
std::vector<uint8_t> displayed_rgba(const raster::ColorBuffer& buffer);

}  // namespace gazelight::engine
