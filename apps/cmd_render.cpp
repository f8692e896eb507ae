// placeholder until the render command lands
#include "commands.hpp"
namespace gazelight::apps { void add_render_command(CLI::App&) {} }
