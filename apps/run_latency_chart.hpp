// The latency summary of `gazelight run` as a picture: per-stage p50/p99 bars and a motion-to-photon
// histogram, drawn with plain pixel writes and a built-in 3×5 pixel font (no font files needed).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gazelight/engine/frame_stats.hpp"

namespace gazelight::apps {

struct LatencyChart {
  int width = 0;
  int height = 0;
  /// RGBA rows top to bottom.
  std::vector<uint8_t> rgba;
};

LatencyChart draw_latency_chart(std::span<const engine::FrameReport> frames);

}  // namespace gazelight::apps
