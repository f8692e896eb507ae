#include "text_input.hpp"

#include <cstdio>

#include "gazelight/platform/file_input.hpp"

namespace gazelight::apps {

Result<std::string> read_text_input(const std::string& file) {
  if (file.empty()) {
    return platform::read_stream(stdin, input_name(file), "input", platform::kMaxJsonInputBytes);
  }
  return platform::read_file(file, "input file", platform::kMaxJsonInputBytes);
}

}  // namespace gazelight::apps
