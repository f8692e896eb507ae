#include "text_input.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>

namespace gazelight::apps {

Result<std::string> read_text_input(const std::string& file) {
  if (file.empty()) {
    return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  }
  std::ifstream stream(file, std::ios::binary);
  if (!stream) return Error{file + ": cannot open: " + std::strerror(errno)};
  std::string text((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
  if (stream.bad()) return Error{file + ": read error"};
  return text;
}

}  // namespace gazelight::apps
