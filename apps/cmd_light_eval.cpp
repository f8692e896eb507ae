// placeholder until the light-eval command lands
#include "commands.hpp"
namespace gazelight::apps { void add_light_eval_command(CLI::App&) {} }
