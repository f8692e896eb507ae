#include "gazelight/platform/companion_file.hpp"

#include <system_error>

namespace gazelight::platform {

std::filesystem::path executable_folder() {
  std::error_code ec;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || !executable.is_absolute()) return {};
  return executable.parent_path();
}

CompanionSearch find_companion_file(const std::string& file_name,
                                    const std::vector<std::filesystem::path>& folders) {
  CompanionSearch search;
  const std::filesystem::path base = executable_folder();
  for (const std::filesystem::path& folder : folders) {
    if (folder.is_relative() && base.empty()) continue;  // nothing to be relative to
    const std::filesystem::path candidate = (folder.is_relative() ? base / folder : folder) / file_name;
    const std::filesystem::path shown = candidate.lexically_normal();
    search.tried.push_back(shown);
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) {
      search.found = shown;
      return search;
    }
  }
  return search;
}

std::string describe_tried(const CompanionSearch& search) {
  if (search.tried.empty()) return "nowhere (the executable's folder is unknown)";
  std::string text;
  for (size_t i = 0; i < search.tried.size(); ++i) {
    if (i > 0) text += i + 1 == search.tried.size() ? " or " : ", ";
    text += search.tried[i].string();
  }
  return text;
}

}  // namespace gazelight::platform
