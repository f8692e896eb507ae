// gazelight: software rendering for head-mounted displays. See `gazelight --help`.
#include <cstdio>

#include "commands.hpp"

namespace gazelight::apps {
int& exit_code() {
  static int code = kExitOk;
  return code;
}
}  // namespace gazelight::apps

int main(int argc, char** argv) {
  using namespace gazelight::apps;
  CLI::App app{
      "gazelight: a fixed-point software rasterizer for head-mounted displays, with "
      "view-dependent lighting"};
  app.require_subcommand(1);
  add_render_command(app);
  add_light_eval_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  return exit_code();
}
