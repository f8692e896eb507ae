// The gazelight CLI's subcommands. Each registers itself on the root app; its callback sets the
// process exit code through the shared ExitCode slot (0 ok, 1 runtime failure, 2 bad input).
#pragma once

#include <CLI/CLI.hpp>

namespace gazelight::apps {

/// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Set by a subcommand's callback; main() returns it.
int& exit_code();

void add_render_command(CLI::App& app);
void add_light_eval_command(CLI::App& app);
void add_vdl_eval_command(CLI::App& app);
void add_track_command(CLI::App& app);
void add_hmd_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_figure_command(CLI::App& app);
void add_video_command(CLI::App& app);
void add_bench_command(CLI::App& app);

}  // namespace gazelight::apps
