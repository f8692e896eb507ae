// Every fuzz target (fuzz/*_fuzz.cpp) over its seed corpus and its regression inputs: the inputs
// that once crashed, leaked or hung a parser stay fixed in every build, not only in the fuzz build.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_target.hpp"

namespace {

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const auto& [name, function] : gazelight::fuzz::registered_targets()) names.push_back(name);
  return names;
}

std::vector<std::filesystem::path> inputs_of(const std::string& target) {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"corpus", "regressions"}) {
    const std::filesystem::path dir = std::filesystem::path(GAZELIGHT_SOURCE_DIR) / "fuzz" / folder / target;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzInputs : public testing::TestWithParam<std::string> {};

TEST_P(FuzzInputs, EveryCorpusAndRegressionInputPasses) {
  const gazelight::fuzz::TargetFunction target = gazelight::fuzz::registered_targets().at(GetParam());
  const std::vector<std::filesystem::path> files = inputs_of(GetParam());
  ASSERT_FALSE(files.empty()) << "no seeds in fuzz/corpus/" << GetParam();
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // libFuzzer hands targets a heap copy of exactly the input's size; so does this.
    std::vector<uint8_t> input(bytes.begin(), bytes.end());
    EXPECT_EQ(target(input.data(), input.size()), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs, testing::ValuesIn(target_names()),
                         [](const testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
