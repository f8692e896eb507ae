// Scene arguments: every subcommand that takes a scene (`run`, `render`, `bench --scene`, `figure`)
// takes a scene file or a scene name, and resolves it here, the same way.
//
// An argument that names an existing file, contains a '/' or ends in ".json" is a scene file, used as
// given. Anything else is a scene name, looked up as NAME.json in these folders, in order:
//   1. each folder of GAZELIGHT_SCENE_PATH (colon-separated; empty items are skipped);
//   2. <dir>/../share/gazelight/scenes, where <dir> holds the running executable (/proc/self/exe):
//      the scenes `cmake --install` puts under <prefix>/share/gazelight/scenes (the relative path
//      follows CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_DATADIR);
//   3. <dir>/scenes, if it exists: the build tree's link to the source tree's scenes/ next to the
//      built binary, so a binary run from its build tree finds the shipped scenes too.
// No absolute path is compiled in: an installed or relocated tree finds its scenes wherever it is.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gazelight/core/result.hpp"

namespace gazelight::apps {

/// The environment variable naming extra scene folders, searched before the installed ones.
inline constexpr const char* kScenePathVariable = "GAZELIGHT_SCENE_PATH";

/// One folder scene names are looked up in, and where it comes from ("GAZELIGHT_SCENE_PATH",
/// "installed" or "build tree"), for the not-found message.
struct SceneFolder {
  std::filesystem::path path;
  std::string origin;
};

/// True when `argument` stands for a scene file rather than a scene name: it names an existing
/// file, contains a '/' or ends in ".json".
bool is_scene_file_argument(const std::string& argument);

/// The folders of a colon-separated list (GAZELIGHT_SCENE_PATH's format), in order, empty items
/// skipped; each with `origin`.
std::vector<SceneFolder> scene_folders_from_list(std::string_view list, const std::string& origin);

/// The folders found relative to the executable file `executable`: its ../share/gazelight/scenes,
/// then its scenes/ if that exists.
std::vector<SceneFolder> scene_folders_near(const std::filesystem::path& executable);

/// This process's search path: GAZELIGHT_SCENE_PATH's folders, then those near /proc/self/exe.
std::vector<SceneFolder> scene_search_path();

/// The scene file `argument` stands for: the argument itself when it is a file argument, else
/// NAME.json in the first of `folders` that holds it. A name found nowhere is an Error that lists
/// the folders searched and the scene names they hold.
Result<std::string> resolve_scene(const std::string& argument, const std::vector<SceneFolder>& folders);

/// resolve_scene(argument, scene_search_path()).
Result<std::string> resolve_scene(const std::string& argument);

}  // namespace gazelight::apps
