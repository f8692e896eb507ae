// gazelight: software rendering for head-mounted displays. See `gazelight --help`.
#include <cstdio>

#include "commands.hpp"

namespace gazelight::apps {
int& exit_code() {
  static int code = kExitOk;
  return code;
}
}  // namespace gazelight::apps

namespace {

int run(int argc, char** argv) {
  using namespace gazelight::apps;
  CLI::App app{
      "gazelight: a fixed-point software rasterizer for head-mounted displays, with "
      "view-dependent lighting"};
  app.require_subcommand(1);
  add_render_command(app);
  add_light_eval_command(app);
  add_vdl_eval_command(app);
  add_track_command(app);
  add_hmd_command(app);
  add_run_command(app);
  add_figure_command(app);
  add_video_command(app);
  add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return exit_code();
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    // Subcommands report their own errors; anything escaping them is a bug, still not a crash.
    std::fprintf(stderr, "gazelight: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "gazelight: internal error: unknown exception\n");
  }
  return gazelight::apps::kExitFailure;
}
