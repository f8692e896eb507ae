// The scene file parser (docs/scene-format.md): JSON text to a scene and its scene graph, as
// `gazelight render` and `gazelight run` read it. Relative mesh and texture paths resolve against
// the shipped scenes/ folder, so the seeds' references load real OBJ and PNG files.
#include "fuzz_target.hpp"
#include "gazelight/scene/scene_file.hpp"

GAZELIGHT_FUZZ_TARGET(scene_json) {
  const std::string text(gazelight::fuzz::as_text(data, size));
  (void)gazelight::scene::parse_scene_file(text, GAZELIGHT_SCENES_DIR "/fuzz-input.json");
  return 0;
}
