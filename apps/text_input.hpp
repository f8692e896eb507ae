// Reading a subcommand's whole input document: from a file when one is named, else from stdin.
#pragma once

#include <cstddef>
#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/platform/file_input.hpp"

namespace gazelight::apps {

/// The text of `file` (a regular file), or of standard input when `file` is empty, at most
/// `max_bytes`. Errors name the file.
Result<std::string> read_text_input(const std::string& file,
                                    std::size_t max_bytes = platform::kMaxJsonInputBytes);

/// How messages name the input: the file name, or "<stdin>".
inline std::string input_name(const std::string& file) {
  return file.empty() ? "<stdin>" : file;
}

}  // namespace gazelight::apps
