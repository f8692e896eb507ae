// The gazelight command line: the only code that knows CLI11. It declares every subcommand's options
// into the plain option structs of cmd_*.hpp, parses argv and runs the chosen subcommand, so that
// the subcommands' own translation units compile without CLI11's headers.
#pragma once

namespace gazelight::apps {

/// Parses argv, runs the chosen subcommand and returns the process exit code (exit_codes.hpp; a
/// command-line error prints CLI11's message and gives kExitBadInput, --help gives kExitOk).
int run_cli(int argc, char** argv);

}  // namespace gazelight::apps
