// The Mesa rows of `gazelight bench` are measured by gazelight-bench-mesa (bench_mesa_main.cpp), a
// program installed next to gazelight: only it links OSMesa, so the CLI does not load Mesa and LLVM.
// One run per row and round, its frame times read from a pipe, one number in ms per line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::apps {

inline constexpr const char* kMesaProgramFile = "gazelight-bench-mesa";

struct MesaProgramRun {
  /// The row's name, for messages ("Mesa softpipe").
  std::string row_name;
  /// GALLIUM_DRIVER, and LP_NUM_THREADS (−1: not set).
  std::string driver;
  int lp_threads = -1;
  std::string scene_path;
  std::string hmd;
  int warmup_frames = 0;
  /// Measured frames are frames first_frame … first_frame + frames − 1 of the head path.
  int first_frame = 0;
  int frames = 0;
};

/// gazelight-bench-mesa next to this executable; the error says where it was looked for and how to
/// get it (or that this build has no OSMesa).
Result<std::filesystem::path> find_mesa_program();

/// Runs the program at `program` for one row's share of frames and returns their times in ms.
Result<std::vector<double>> run_mesa_program(const std::filesystem::path& program, const MesaProgramRun& run);

}  // namespace gazelight::apps
