// Reading scene files (JSON, see docs/scene-format.md).
#pragma once

#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::scene {

/// Loads the scene file at `path` with its meshes and textures (paths inside it are relative to
/// its directory). Every problem is an Error whose message names the file, the place and what was
/// wrong, one of:
///   "<file>:<line>:<column>: malformed JSON: <reason>"
///   "<file>: <JSON pointer>: <what>"           (missing, mistyped, out-of-range or unknown keys)
///   "<file>: <JSON pointer>: <asset>: <what>"  (an OBJ or image file it names)
Result<Scene> load_scene(const std::string& path);

/// The same for scene text already in memory. `path` names it in messages and anchors relative
/// asset paths.
Result<Scene> parse_scene(const std::string& text, const std::string& path);

}  // namespace gazelight::scene
