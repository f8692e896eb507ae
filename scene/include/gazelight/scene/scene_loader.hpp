// Reading scene files (JSON, see docs/scene-format.md).
#pragma once

#include <cstdint>
#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/scene.hpp"

namespace gazelight::scene {

/// The memory a scene's meshes, primitives and textures may need unless raised (1 GB).
inline constexpr std::uintmax_t kDefaultSceneMemoryBytes = std::uintmax_t{1} << 30;

/// The limit every scene load of this process checks before building meshes and textures (the
/// CLI's --max-scene-mb): the need is added up from primitive segment counts, OBJ file sizes and
/// image headers, and a scene above it fails with "<file>: the scene needs 4.1 GB for meshes and
/// textures, the limit is 1 GB; --max-scene-mb raises it".
void set_scene_memory_limit(std::uintmax_t bytes);
std::uintmax_t scene_memory_limit();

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
