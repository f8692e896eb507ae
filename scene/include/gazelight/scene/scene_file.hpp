// A scene file read and parsed once: the scene and its "scene_graph" section together, for
// applications that need both (the engine's frame loop, the benchmarks).
#pragma once

#include <string>

#include "gazelight/core/result.hpp"
#include "gazelight/scene/scene.hpp"
#include "gazelight/scene/scene_graph_desc.hpp"

namespace gazelight::scene {

struct SceneFile {
  Scene scene;
  SceneGraphDesc graph;
};

/// Reads `path` once and parses its JSON once into both parts, with the errors of load_scene()
/// and load_scene_graph().
Result<SceneFile> load_scene_file(const std::string& path);

/// The same for scene text already in memory (`path` names it and anchors relative paths).
Result<SceneFile> parse_scene_file(const std::string& text, const std::string& path);

}  // namespace gazelight::scene
