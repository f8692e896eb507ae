// Files that come with the gazelight programs (the bench's Mesa program, a module loaded at run time),
// found from the folder of the running executable, so that a build tree and an installed tree
// under any prefix both work without a path compiled in.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gazelight::platform {

/// The folder of the running executable (/proc/self/exe), empty when the kernel does not say.
std::filesystem::path executable_folder();

struct CompanionSearch {
  /// The first candidate that exists, empty when none does.
  std::filesystem::path found;
  /// Every path looked at, in order (for the message when none exists).
  std::vector<std::filesystem::path> tried;
};

/// Looks for `file_name` in each of `folders`, relative ones taken from executable_folder().
CompanionSearch find_companion_file(const std::string& file_name,
                                    const std::vector<std::filesystem::path>& folders);

/// "a, b or c": the paths a search tried, for messages.
std::string describe_tried(const CompanionSearch& search);

}  // namespace gazelight::platform
