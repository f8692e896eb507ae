#include "gazelight/scene/scene_file.hpp"

#include <exception>

#include "json_reader.hpp"
#include "scene_parsers.hpp"

namespace gazelight::scene {

Result<SceneFile> parse_scene_file(const std::string& text, const std::string& path) {
  try {
    const detail::json root = detail::parse_json_text(text, path);
    SceneFile file{detail::parse_scene_root(root, path), detail::parse_scene_graph_root(root, path)};
    return file;
  } catch (const detail::LoadError& e) {
    return Error{e.what()};
  } catch (const std::exception& e) {
    // Not expected (every check names its problem), but never let it escape.
    return Error{path + ": cannot load scene: " + e.what()};
  }
}

Result<SceneFile> load_scene_file(const std::string& path) {
  Result<std::string> text = detail::read_scene_text(path);
  if (!text.ok()) return text.error();
  return parse_scene_file(text.value(), path);
}

}  // namespace gazelight::scene
