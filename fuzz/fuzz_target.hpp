// What every fuzz target of fuzz/ shares: the entry point macro, the input as text, and a scratch
// folder for parsers that only read files.
//
// GAZELIGHT_FUZZ_TARGET(name) { ... } is libFuzzer's LLVMFuzzerTestOneInput in the fuzz build
// (GAZELIGHT_FUZZ); compiled into the regression test (tests/fuzz, GAZELIGHT_FUZZ_REPLAY) it
// registers the body under `name` instead, so every build replays fuzz/corpus/<name>/ and
// fuzz/regressions/<name>/ through the same code.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <system_error>

namespace gazelight::fuzz {

using TargetFunction = int (*)(const uint8_t* data, size_t size);

/// The targets compiled into this program, by name (the regression test's table).
inline std::map<std::string, TargetFunction>& registered_targets() {
  static std::map<std::string, TargetFunction> targets;
  return targets;
}

inline bool register_target(const char* name, TargetFunction function) {
  registered_targets()[name] = function;
  return true;
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A folder of this process's own (removed at exit), for entry points that read files.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("gazelight-fuzz-" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(path);
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(scratch_dir(), ignored);
    });
    return path;
  }();
  return dir;
}

/// Writes `bytes` to `path` (replacing it); aborts when that fails, which is no finding of the parser.
inline void write_scratch_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) std::abort();
}

}  // namespace gazelight::fuzz

#if defined(GAZELIGHT_FUZZ_REPLAY)
#define GAZELIGHT_FUZZ_TARGET(name)                                     \
  static int gazelight_fuzz_##name(const uint8_t* data, size_t size);   \
  [[maybe_unused]] static const bool gazelight_fuzz_registered_##name = \
      ::gazelight::fuzz::register_target(#name, gazelight_fuzz_##name); \
  static int gazelight_fuzz_##name(const uint8_t* data, size_t size)
#else
#define GAZELIGHT_FUZZ_TARGET(name) extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
#endif
