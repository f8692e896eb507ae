// The shared libraries an ELF file names in its dynamic section (DT_NEEDED), read from the file
// itself, so that a test can check what a program links in any build, native or cross.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::test {

/// The DT_NEEDED entries of the 32- or 64-bit little-endian ELF file at `path`, in file order.
Result<std::vector<std::string>> elf_needed_libraries(const std::filesystem::path& path);

}  // namespace gazelight::test
