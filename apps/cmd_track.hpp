// `gazelight track show|record SOURCE`: live poses from a head tracker, and recording traces.
#pragma once

#include <string>

#include "exit_codes.hpp"

namespace gazelight::apps {

/// The options of `gazelight track show` (declared in cli_app.cpp).
struct TrackShowOptions {
  std::string source;
  bool json = false;
  long count = 0;  // 0: until interrupted
  double timeout_s = 5.0;
};

/// The options of `gazelight track record` (declared in cli_app.cpp).
struct TrackRecordOptions {
  std::string source;
  std::string out;
  /// "csv" or "jsonl"; empty: from --out's extension (needed for a name without one, /dev/stdout).
  std::string format;
  long count = 0;
  double seconds = 0.0;
  double timeout_s = 5.0;
};

/// Each returns the exit code.
int run_track_show(const TrackShowOptions& options);
int run_track_record(const TrackRecordOptions& options);

}  // namespace gazelight::apps
