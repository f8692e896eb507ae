// Reading a subcommand's whole input document: from a file when one is named, else from stdin.
#pragma once

#include <string>

#include "gazelight/core/result.hpp"

namespace gazelight::apps {

/// The text of `file` (a regular file), or of standard input when `file` is empty, at most
/// platform::kMaxJsonInputBytes (64 MB). Errors name the file.
Result<std::string> read_text_input(const std::string& file);

/// How messages name the input: the file name, or "<stdin>".
inline std::string input_name(const std::string& file) {
  return file.empty() ? "<stdin>" : file;
}

}  // namespace gazelight::apps
