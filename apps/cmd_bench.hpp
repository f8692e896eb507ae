// `gazelight bench`: the frame-latency harness, gazelight against Mesa on the same frames.
#pragma once

#include <string>
#include <vector>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight bench` (declared in cli_app.cpp).
struct BenchOptions {
  std::string scene = "helicopter";
  std::string hmd = "v8";
  int threads = 1;
  int frames = 200;
  int warmup = 30;
  int rounds = 2;
  std::string json_path;
  std::string chart_path;
  std::string cpus;
  bool skip_mesa = false;
  /// False (--lod off): gazelight draws every object at full detail (Mesa always does).
  bool level_of_detail = true;
  /// --foveation INSET_DEG[:DIVISOR[:SEAM_PX]]: gazelight's eyes foveated; empty: full resolution.
  std::string foveation;
  /// Tracker latency section: --latency (the scene's head path replayed and the bird emulator) or
  /// the --tracker sources.
  bool latency = false;
  std::vector<std::string> trackers;
  int latency_frames = 120;
  /// Live video section (--video DEVICE): the device on the scene's screen texture, paced frames.
  std::string video;
  /// --soak S: instead of the timed rows, the frame loop for S seconds (bench_soak.hpp).
  double soak_s = 0.0;
  /// Hidden: gazelight's last measured stereo frame as PNG (gazelight-bench-mesa's --image writes
  /// Mesa's, to compare them).
  std::string image_path;
  /// Hidden: gazelight's rows with standard GL lighting (every controller intensity 1, no head
  /// lamp), so that a test can find the pixels view-dependent lighting changes.
  bool standard_lighting = false;
};

/// Runs the benchmark; returns the exit code.
int run_bench(const BenchOptions& options);

}  // namespace gazelight::apps
