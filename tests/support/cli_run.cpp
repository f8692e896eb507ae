#include "cli_run.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace gazelight::test {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string quoted(const std::filesystem::path& path) {
  // Appended piece by piece: GCC 12 reports a false -Wrestrict for "'" + string + "'".
  std::string text;
  text += '\'';
  text += path.string();
  text += '\'';
  return text;
}

}  // namespace

std::filesystem::path per_test_dir(const std::string& group) {
  const std::filesystem::path dir = std::filesystem::path(GAZELIGHT_BINARY_DIR) / "test-output" / group /
                                    testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  return dir;
}

CliRun run_shell(const std::string& command, const std::filesystem::path& dir, const std::string& input) {
  const std::filesystem::path in_path = dir / "stdin.txt";
  const std::filesystem::path out_path = dir / "stdout.txt";
  const std::filesystem::path err_path = dir / "stderr.txt";
  std::string stdin_redirect = "/dev/null";
  if (!input.empty()) {
    std::ofstream(in_path, std::ios::binary) << input;
    stdin_redirect = quoted(in_path);
  }
  // A subshell, so that the redirections apply to the whole command line.
  const std::string line =
      "(" + command + ") < " + stdin_redirect + " > " + quoted(out_path) + " 2> " + quoted(err_path);
  const int status = std::system(line.c_str());
  CliRun run;
  run.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_text(out_path);
  run.err = read_text(err_path);
  return run;
}

}  // namespace gazelight::test
