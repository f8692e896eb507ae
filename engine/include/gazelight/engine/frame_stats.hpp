// Per-frame latency summaries (p50 / p99 / max of controllers, lighting, raster and total) and the
// displayed RGBA of a colour buffer, shared by `gazelight run`, `gazelight figure` and the tests.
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

/// The buffer read back as 8-bit RGBA rows top to bottom, alpha 255 (what a display shows).
std::vector<uint8_t> displayed_rgba(const raster::ColorBuffer& buffer);

}  // namespace gazelight::engine
