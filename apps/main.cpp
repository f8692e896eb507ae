// gazelight: software rendering for head-mounted displays. See `gazelight --help`.
#include <cstdio>
#include <exception>

#include "cli_app.hpp"
#include "exit_codes.hpp"

int main(int argc, char** argv) {
  try {
    return gazelight::apps::run_cli(argc, argv);
  } catch (const std::exception& e) {
    // Subcommands report their own errors; anything escaping them is a bug, still not a crash.
    std::fprintf(stderr, "gazelight: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "gazelight: internal error: unknown exception\n");
  }
  return gazelight::apps::kExitFailure;
}
