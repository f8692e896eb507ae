#include "text_input.hpp"

#include <cstdio>

#include "gazelight/platform/file_input.hpp"

namespace gazelight::apps {

Result<std::string> read_text_input(const std::string& file, std::size_t max_bytes) {
  if (file.empty()) return platform::read_stream(stdin, input_name(file), "input", max_bytes);
  return platform::read_file(file, "input file", max_bytes);
}

}  // namespace gazelight::apps
