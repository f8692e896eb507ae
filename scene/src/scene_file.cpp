#include "gazelight/scene/scene_file.hpp"

#include "json_reader.hpp"
#include "scene_parsers.hpp"

namespace gazelight::scene {

Result<SceneFile> parse_scene_file(const std::string& text, const std::string& path) {
  return detail::catch_load_errors(path, "load scene", [&] {
    const detail::json root = detail::parse_json_text(text, path);
    return SceneFile{detail::parse_scene_root(root, path), detail::parse_scene_graph_root(root, path)};
  });
}

Result<SceneFile> load_scene_file(const std::string& path) {
  Result<std::string> text = detail::read_scene_text(path);
  if (!text.ok()) return text.error();
  return parse_scene_file(text.value(), path);
}

}  // namespace gazelight::scene
