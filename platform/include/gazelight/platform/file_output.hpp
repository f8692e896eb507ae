// Writing output files: the one writer of every file the CLI writes (PNGs, reports, latency
// tables, JSON documents, traces). The rules:
//   - a regular file or an absent path is replaced atomically: written to a temporary file in the
//     same directory and renamed over the target, so it appears complete or not at all;
//   - a character device or FIFO (/dev/null, /dev/stdout, a pipe), and a symbolic link to a
//     regular file (/dev/stdout redirected to a file), are written straight through and never
//     replaced; a socket or block device is refused;
//   - a directory, or a path that is the same file (device and inode) as an input this process
//     read (file_input.hpp), is refused before anything is written;
//   - directories an output creates are removed again when the command fails (OutputDirectory).
#pragma once

#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "gazelight/core/result.hpp"

namespace gazelight::platform {

/// What an output path names today.
enum class OutputTarget {
  kAbsent,   // nothing: a new file is created (atomically)
  kRegular,  // a regular file: replaced atomically
  kStream,   // a character device, FIFO or symbolic link to a file: written straight through
};

/// Checks that `path` may be written by the rules above, before any work is done: refuses a
/// directory ("<path> is a directory"), an input being read ("<path> is the scene file being
/// read"), a symbolic link loop, and a path whose directory does not exist.
Result<OutputTarget> check_output_path(const std::string& path);

/// Writes `contents` to `path` by the rules above. Errors name the path.
Status write_output_file(const std::string& path, std::span<const uint8_t> contents);

/// write_output_file() for text: a report, a latency table, a JSON document.
Status write_output_text(const std::string& path, std::string_view text);

/// An output written piece by piece (a trace being recorded). Until commit() a regular target is
/// untouched: the data goes to "<path>.partial" (kept when the writer is dropped, for
/// inspection, when `keep_partial`; else removed); a stream target gets the data as it comes.
class OutputFile {
 public:
  static Result<OutputFile> open(const std::string& path, bool keep_partial = false);

  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  Status write(std::span<const uint8_t> bytes);
  Status write(std::string_view text) {
    return write({reinterpret_cast<const uint8_t*>(text.data()), text.size()});
  }
  /// Flushes and, for a regular target, renames the partial file into place.
  Status commit();

  const std::string& path() const { return path_; }
  /// The file being written: "<path>.partial" or the path itself for a stream.
  const std::string& written_path() const { return written_path_; }
  bool is_stream() const { return stream_; }

 private:
  OutputFile(std::FILE* file, std::string path, std::string written_path, bool stream, bool keep_partial);
  void drop();

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string written_path_;
  bool stream_ = false;
  bool keep_partial_ = false;
};

/// An output directory: create() makes `dir` and any missing parents; unless keep() is called,
/// the destructor removes every directory create() made, with what was written into them.
class OutputDirectory {
 public:
  static Result<OutputDirectory> create(const std::filesystem::path& dir);

  OutputDirectory() = default;
  OutputDirectory(OutputDirectory&& other) noexcept;
  OutputDirectory& operator=(OutputDirectory&& other) noexcept;
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();

  /// The run succeeded: leave the directories in place.
  void keep() { created_.clear(); }

 private:
  /// The outermost directory create() made (the others are inside it), or empty.
  std::filesystem::path created_;
};

/// Creates the missing parent directories of output file `path`; the returned OutputDirectory
/// removes them unless kept.
Result<OutputDirectory> create_parent_directories(const std::string& path);

}  // namespace gazelight::platform
