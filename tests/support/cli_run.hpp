// Runs a command line through the shell as a user would (the built `gazelight` in the CLI tests)
// and captures its exit code, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>

namespace gazelight::test {

struct CliRun {
  int exit_code = -1;  // -1 when the command did not exit normally (killed by a signal)
  std::string out;
  std::string err;
};

/// GAZELIGHT_BINARY_DIR/test-output/<group>/<current test's name>, created. One directory per
/// test, because ctest runs the tests of one binary in parallel processes.
std::filesystem::path per_test_dir(const std::string& group);

/// Runs `command` with `input` on stdin (through a file in `dir`; /dev/null when empty), its
/// stdout and stderr going to files in `dir` that are read back.
CliRun run_shell(const std::string& command, const std::filesystem::path& dir, const std::string& input = "");

}  // namespace gazelight::test
