#include "source_options.hpp"

#include <charconv>

namespace gazelight::hmd::tracking {

SourceSpec split_source_spec(std::string_view spec) {
  const std::size_t comma = spec.find(',');
  return {spec.substr(0, comma),
          comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1)};
}

bool take_source_option(std::string_view& options, SourceOption& option) {
  if (options.empty()) return false;
  const std::size_t next = options.find(',');
  option.text = options.substr(0, next);
  options = next == std::string_view::npos ? std::string_view{} : options.substr(next + 1);
  const std::size_t eq = option.text.find('=');
  option.key = option.text.substr(0, eq);
  option.value = eq == std::string_view::npos ? std::string_view{} : option.text.substr(eq + 1);
  return true;
}

Error invalid_source_option(const std::string& where, const SourceOption& option, const char* allowed) {
  return Error{where + ": " + std::string(option.key) + "=" + std::string(option.value) + " is not valid (" +
               allowed + ")"};
}

bool parse_source_int(std::string_view text, int& out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc{} && ptr == text.data() + text.size();
}

}  // namespace gazelight::hmd::tracking
