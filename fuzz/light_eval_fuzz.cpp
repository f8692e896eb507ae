// The `gazelight light-eval` command on a request file: its JSON parsing, the request's checks
// (vertices, light model, material, colour material, lights) and the lighting of every vertex,
// through run_light_eval() itself (apps/cmd_light_eval.cpp), which keeps its request parser to
// itself. The command's messages and JSON output are discarded.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "cmd_light_eval.hpp"
#include "fuzz_target.hpp"

namespace {

/// Sends stdout to /dev/null and std::cerr nowhere while it lives (libFuzzer reports on stderr).
class QuietOutput {
 public:
  QuietOutput() : saved_stdout_(dup(STDOUT_FILENO)), saved_cerr_(std::cerr.rdbuf(nullptr)) {
    std::fflush(stdout);
    const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
    dup2(null, STDOUT_FILENO);
    close(null);
  }
  ~QuietOutput() {
    std::fflush(stdout);
    dup2(saved_stdout_, STDOUT_FILENO);
    close(saved_stdout_);
    std::cerr.rdbuf(saved_cerr_);
    std::cerr.clear();
  }
  QuietOutput(const QuietOutput&) = delete;
  QuietOutput& operator=(const QuietOutput&) = delete;

 private:
  int saved_stdout_;
  std::streambuf* saved_cerr_;
};

}  // namespace

GAZELIGHT_FUZZ_TARGET(light_eval) {
  const std::filesystem::path path = gazelight::fuzz::scratch_dir() / "light-eval.json";
  gazelight::fuzz::write_scratch_file(path, gazelight::fuzz::as_text(data, size));
  const QuietOutput quiet;
  gazelight::apps::LightEvalOptions options;
  options.input_file = path.string();
  (void)gazelight::apps::run_light_eval(options);
  return 0;
}
