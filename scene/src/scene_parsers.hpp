// The scene file's parsers over an already parsed JSON document, and the file reading they share
// (internal to the scene module). The parsers throw detail::LoadError with the full message.
#pragma once

#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/scene.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"
#include "json_reader.hpp"

namespace gazelight::scene::detail {

/// The scene (everything but "scene_graph") of the document `root` read from `path`.
Scene parse_scene_root(const json& root, const std::string& path);

/// The "scene_graph" section of the document `root` read from `path`.
SceneGraphDesc parse_scene_graph_root(const json& root, const std::string& path);

/// The text of the scene file `path`, refusing what is missing, not a regular file or too large.
Result<std::string> read_scene_text(const std::string& path);

}  // namespace gazelight::scene::detail
