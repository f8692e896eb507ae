// Scene names and files (apps/scene_lookup.hpp): which arguments are files, the order the folders
// are searched in, GAZELIGHT_SCENE_PATH, the folders near an executable and the not-found message.
#include "scene_lookup.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace gazelight::apps {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

/// A private folder per test, removed afterwards, with the current directory set to it.
class SceneLookup : public ::testing::Test {
 protected:
  SceneLookup()
      : dir_(std::filesystem::temp_directory_path() /
             ("gazelight-scene-lookup-" + std::to_string(::getpid()))),
        previous_(std::filesystem::current_path()) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::filesystem::current_path(dir_);
  }
  ~SceneLookup() override {
    std::error_code ec;
    std::filesystem::current_path(previous_, ec);
    std::filesystem::remove_all(dir_, ec);
  }

  /// Creates `relative` (and its folders) under the test folder; returns its path.
  std::filesystem::path touch(const std::string& relative) const {
    const std::filesystem::path path = dir_ / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << "{}";
    return path;
  }

  SceneFolder folder(const std::string& relative) const { return {dir_ / relative, "test"}; }

  std::filesystem::path dir_;
  std::filesystem::path previous_;
};

TEST_F(SceneLookup, PathsJsonFilesAndExistingFilesAreFiles) {
  EXPECT_TRUE(is_scene_file_argument("scenes/helicopter.json"));
  EXPECT_TRUE(is_scene_file_argument("some/dir/scene"));
  EXPECT_TRUE(is_scene_file_argument("missing.json")) << ".json is a file even if it does not exist";
  EXPECT_FALSE(is_scene_file_argument("helicopter"));
  touch("helicopter");
  EXPECT_TRUE(is_scene_file_argument("helicopter")) << "an existing file in the current directory";
  std::filesystem::create_directories(dir_ / "tv-room");
  EXPECT_FALSE(is_scene_file_argument("tv-room")) << "a directory is not a scene file";
}

TEST_F(SceneLookup, FileArgumentsAreUsedAsGiven) {
  const std::vector<SceneFolder> folders{folder("a")};
  touch("a/x.json");
  Result<std::string> resolved = resolve_scene("x.json", folders);
  ASSERT_TRUE(resolved.ok()) << resolved.error().message;
  EXPECT_EQ(*resolved, "x.json") << "not a/x.json: the loader reports the missing file, naming it";
  Result<std::string> path = resolve_scene("../elsewhere/scene", folders);
  ASSERT_TRUE(path.ok()) << path.error().message;
  EXPECT_EQ(*path, "../elsewhere/scene");
}

TEST_F(SceneLookup, ANameIsTheFirstFolderHoldingNameJson) {
  touch("second/x.json");
  touch("third/x.json");
  const std::vector<SceneFolder> folders{folder("missing"), folder("first"), folder("second"),
                                         folder("third")};
  std::filesystem::create_directories(dir_ / "first/x.json");  // a directory named x.json is skipped
  Result<std::string> resolved = resolve_scene("x", folders);
  ASSERT_TRUE(resolved.ok()) << resolved.error().message;
  EXPECT_EQ(std::filesystem::path(*resolved), dir_ / "second/x.json");
}

TEST_F(SceneLookup, AnUnknownNameListsTheFoldersSearchedAndTheNamesThere) {
  touch("a/tv-room.json");
  touch("a/notes.txt");
  touch("b/demo.json");
  touch("b/helicopter.json");
  const std::vector<SceneFolder> folders{folder("a"), {dir_ / "gone", "installed"}, folder("b")};
  Result<std::string> resolved = resolve_scene("nope", folders);
  ASSERT_FALSE(resolved.ok());
  const std::string& message = resolved.error().message;
  EXPECT_THAT(message, HasSubstr("no scene named \"nope\": looked for nope.json in"));
  EXPECT_THAT(message, HasSubstr((dir_ / "a").string() + " (test)"));
  EXPECT_THAT(message, HasSubstr((dir_ / "gone").string() + " (installed, missing)"));
  EXPECT_THAT(message, HasSubstr((dir_ / "b").string() + " (test)"));
  EXPECT_THAT(message, HasSubstr("scenes there: demo, helicopter, tv-room"));
  EXPECT_THAT(message, Not(HasSubstr("notes")));
}

TEST_F(SceneLookup, NoScenesAnywhereSaysHowToGiveOne) {
  Result<std::string> resolved = resolve_scene("nope", {folder("empty")});
  ASSERT_FALSE(resolved.ok());
  EXPECT_THAT(resolved.error().message, HasSubstr("no scenes there"));
  EXPECT_THAT(resolved.error().message, HasSubstr("GAZELIGHT_SCENE_PATH"));
  Result<std::string> nowhere = resolve_scene("nope", {});
  ASSERT_FALSE(nowhere.ok());
  EXPECT_THAT(nowhere.error().message, HasSubstr("no scene folders"));
}

TEST_F(SceneLookup, AnEmptyNameIsAnError) {
  Result<std::string> resolved = resolve_scene("", {folder("a")});
  ASSERT_FALSE(resolved.ok());
  EXPECT_THAT(resolved.error().message, HasSubstr("empty scene name"));
}

TEST_F(SceneLookup, ScenePathListsSplitAtColonsSkippingEmptyItems) {
  const std::vector<SceneFolder> folders = scene_folders_from_list("/a::b/c:", "GAZELIGHT_SCENE_PATH");
  ASSERT_EQ(folders.size(), 2u);
  EXPECT_EQ(folders[0].path, "/a");
  EXPECT_EQ(folders[1].path, "b/c");
  EXPECT_EQ(folders[1].origin, "GAZELIGHT_SCENE_PATH");
  EXPECT_TRUE(scene_folders_from_list("", "x").empty());
}

TEST_F(SceneLookup, FoldersNearAnExecutableAreTheInstalledOnesThenItsScenesFolder) {
  std::vector<SceneFolder> folders = scene_folders_near(dir_ / "prefix/bin/gazelight");
  ASSERT_EQ(folders.size(), 1u) << "no scenes/ beside the binary: no build-tree folder";
  EXPECT_EQ(folders[0].path, dir_ / "prefix/share/gazelight/scenes");
  EXPECT_EQ(folders[0].origin, "installed");
  std::filesystem::create_directories(dir_ / "prefix/bin/scenes");
  folders = scene_folders_near(dir_ / "prefix/bin/gazelight");
  ASSERT_EQ(folders.size(), 2u);
  EXPECT_EQ(folders[1].path, dir_ / "prefix/bin/scenes");
  EXPECT_EQ(folders[1].origin, "build tree");
}

TEST_F(SceneLookup, TheSearchPathStartsWithGazelightScenePathThenTheExecutablesFolders) {
  ASSERT_EQ(::setenv("GAZELIGHT_SCENE_PATH", "/one:/two", 1), 0);
  const std::vector<SceneFolder> folders = scene_search_path();
  ::unsetenv("GAZELIGHT_SCENE_PATH");
  ASSERT_GE(folders.size(), 3u);
  EXPECT_EQ(folders[0].path, "/one");
  EXPECT_EQ(folders[1].path, "/two");
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  EXPECT_EQ(folders[2].path, self.parent_path().parent_path() / "share/gazelight/scenes");
  EXPECT_EQ(scene_search_path().size(), folders.size() - 2) << "without the variable";
}

}  // namespace
}  // namespace gazelight::apps
