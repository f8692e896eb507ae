// Reading input files with a size limit: the one reader of every file the CLI reads (scenes, OBJ
// and MTL files, images, HMD profiles, traces, JSON documents). Only regular files are read where
// a file is named; a directory, a device, a FIFO or a socket is refused by name, as is a symbolic
// link loop, and a file larger than its kind's limit is refused before it is read. Standard input
// is read up to the same limits. Every regular file read is remembered (device and inode), so
// that an output can refuse to replace a file being read (file_output.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "gazelight/core/result.hpp"

namespace gazelight::platform {

inline constexpr std::size_t kMiB = std::size_t{1} << 20;

/// Size limits per kind of input (docs/architecture.md, "Inputs and outputs").
inline constexpr std::size_t kMaxSceneFileBytes = 64 * kMiB;   // a scene's JSON text
inline constexpr std::size_t kMaxObjFileBytes = 256 * kMiB;    // an OBJ mesh
inline constexpr std::size_t kMaxMtlFileBytes = 16 * kMiB;     // an MTL material library
inline constexpr std::size_t kMaxImageFileBytes = 256 * kMiB;  // a texture or other image
inline constexpr std::size_t kMaxProfileFileBytes = 1 * kMiB;  // an HMD profile
inline constexpr std::size_t kMaxTraceFileBytes = 256 * kMiB;  // a head trace / head path
inline constexpr std::size_t kMaxJsonInputBytes = 64 * kMiB;   // a JSON document (file or stdin)
/// vdl-eval's request, read as it is parsed (10^6 lights take about 120 MB of text).
inline constexpr std::size_t kMaxStreamedJsonInputBytes = 256 * kMiB;

/// "64 MB", "1.5 GB": a byte count for messages (1 MB = 2^20 bytes).
std::string format_bytes(std::uintmax_t bytes);

/// Opens `path` for reading: a regular file, at most `max_bytes` long. Errors name the path and
/// `what` ("scene file", "OBJ file"): "<path>: cannot open <what>: <why>" with `why` the system's
/// reason, "a directory, not a regular file" (or a character device, ...), "a symbolic link loop
/// (too many levels of symbolic links)", or "<path>: the <what> is 70 MB; the largest accepted is
/// 64 MB". The file is remembered as an input (is_input_file()).
Result<std::uintmax_t> check_input_file(const std::string& path, std::string_view what,
                                        std::size_t max_bytes);

/// The whole contents of regular file `path`, with the checks of check_input_file().
Result<std::string> read_file(const std::string& path, std::string_view what, std::size_t max_bytes);

/// The rest of `stream` (standard input), at most `max_bytes`: more is refused as
/// "<name>: the <what> is larger than 64 MB".
Result<std::string> read_stream(std::FILE* stream, const std::string& name, std::string_view what,
                                std::size_t max_bytes);

/// Remembers `path` (when it is a regular file) as an input of this process, as `what`.
void note_input_file(const std::string& path, std::string_view what);

/// When `path` is the same file (device and inode) as an input read by this process: what that
/// input is ("scene file"); otherwise empty.
std::string input_file_role(const std::string& path);

}  // namespace gazelight::platform
