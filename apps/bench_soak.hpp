// `gazelight bench --soak SECONDS`: the frame loop run for a long time (two render threads, the
// scene's head path looped, no output files) while the process's resident memory, open file
// descriptors, threads and heap allocations are sampled, to show that a long session leaks none.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/hmd/profile.hpp"

namespace gazelight::apps {

/// What the process holds at one moment, from /proc/self.
struct ProcessUsage {
  int64_t resident_kb = 0;
  int open_files = 0;
  int threads = 0;
};

/// The calling process's usage now. Fields it cannot read stay 0.
ProcessUsage current_process_usage();

struct SoakRequest {
  /// The scene file (already resolved from a name).
  std::string scene_path;
  hmd::HmdProfile profile;
  double seconds = 60.0;
  int threads = 2;
  /// Progress on stderr (a terminal).
  bool progress = false;
};

/// A soak's samples: one after the first (warm-up) frame, then one per second of running.
struct SoakResult {
  std::vector<double> elapsed_s;
  std::vector<ProcessUsage> usage;
  uint64_t frames = 0;
  /// Heap allocations after the warm-up frame (0 when counting is unavailable: sanitizer builds).
  uint64_t allocations = 0;
  bool allocations_counted = false;
};

/// Runs the soak. Fails, naming the scene, when it cannot be loaded or rendered.
Result<SoakResult> run_soak(const SoakRequest& request);

/// The soak as a table: usage at the start and the end and its largest value, and the verdict.
std::string soak_report(const SoakRequest& request, const SoakResult& result);

}  // namespace gazelight::apps
