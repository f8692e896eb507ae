// Scene names and files: the one resolver of every subcommand's scene argument (scene_lookup.hpp).
#include "scene_lookup.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <system_error>

namespace gazelight::apps {
namespace {

bool file_exists(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

bool folder_exists(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec);
}

/// The scene names a folder holds: its *.json files' stems (none if it cannot be read).
std::set<std::string> names_in(const std::filesystem::path& folder) {
  std::set<std::string> names;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".json" && file_exists(it->path()))
      names.insert(it->path().stem().string());
  }
  return names;
}

Error not_found(const std::string& name, const std::vector<SceneFolder>& folders) {
  if (folders.empty()) {
    return Error{"no scene named \"" + name + "\": no scene folders to look in (" + kScenePathVariable +
                 " is unset and the executable's folder is unknown); give a scene file's path"};
  }
  std::string message = "no scene named \"" + name + "\": looked for " + name + ".json in";
  std::set<std::string> available;
  for (const SceneFolder& folder : folders) {
    const bool exists = folder_exists(folder.path);
    message += "\n  " + folder.path.string() + " (" + folder.origin + (exists ? "" : ", missing") + ")";
    if (exists) available.merge(names_in(folder.path));
  }
  if (available.empty()) {
    message +=
        "\nno scenes there; give a scene file's path, or add a folder to " + std::string(kScenePathVariable);
  } else {
    std::string list;
    for (const std::string& n : available) list += (list.empty() ? "" : ", ") + n;
    message += "\nscenes there: " + list + " (or give a scene file's path)";
  }
  return Error{message};
}

}  // namespace

bool is_scene_file_argument(const std::string& argument) {
  return argument.find('/') != std::string::npos || argument.ends_with(".json") || file_exists(argument);
}

std::vector<SceneFolder> scene_folders_from_list(std::string_view list, const std::string& origin) {
  std::vector<SceneFolder> folders;
  while (!list.empty()) {
    const size_t colon = list.find(':');
    const std::string_view item = list.substr(0, colon);
    if (!item.empty()) folders.push_back({std::filesystem::path(item), origin});
    if (colon == std::string_view::npos) break;
    list.remove_prefix(colon + 1);
  }
  return folders;
}

std::vector<SceneFolder> scene_folders_near(const std::filesystem::path& executable) {
  const std::filesystem::path dir = executable.parent_path();
  std::vector<SceneFolder> folders{
      {(dir / GAZELIGHT_INSTALLED_SCENES_FROM_BINDIR).lexically_normal(), "installed"}};
  if (folder_exists(dir / "scenes")) folders.push_back({dir / "scenes", "build tree"});
  return folders;
}

std::vector<SceneFolder> scene_search_path() {
  std::vector<SceneFolder> folders;
  if (const char* list = std::getenv(kScenePathVariable); list != nullptr) {
    folders = scene_folders_from_list(list, kScenePathVariable);
  }
  std::error_code ec;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && executable.is_absolute()) {
    std::vector<SceneFolder> near = scene_folders_near(executable);
    folders.insert(folders.end(), near.begin(), near.end());
  }
  return folders;
}

Result<std::string> resolve_scene(const std::string& argument, const std::vector<SceneFolder>& folders) {
  if (is_scene_file_argument(argument)) return argument;
  if (argument.empty())
    return Error{"empty scene name: give a scene name such as helicopter, or a scene file"};
  const std::string file = argument + ".json";
  const auto holder = std::find_if(folders.begin(), folders.end(),
                                   [&](const SceneFolder& f) { return file_exists(f.path / file); });
  if (holder == folders.end()) return not_found(argument, folders);
  return (holder->path / file).string();
}

Result<std::string> resolve_scene(const std::string& argument) {
  return resolve_scene(argument, scene_search_path());
}

}  // namespace gazelight::apps
