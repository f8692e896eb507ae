// Helpers for the scene tests: a private temporary directory and small file writers.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace gazelight::scene::test {

/// A fresh directory under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name =
        info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "scene";
    path_ = std::filesystem::temp_directory_path() /
            ("gazelight-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Absolute path of `relative` inside the directory.
  std::string file(const std::string& relative) const { return (path_ / relative).string(); }
  const std::filesystem::path& path() const { return path_; }

  /// Writes `contents` to `relative` (creating subdirectories) and returns its path.
  std::string write(const std::string& relative, const std::string& contents) const {
    const std::filesystem::path target = path_ / relative;
    std::filesystem::create_directories(target.parent_path());
    std::ofstream out(target, std::ios::binary);
    out << contents;
    return target.string();
  }

 private:
  std::filesystem::path path_;
};

/// A valid camera block for scene texts.
inline const char* kTestCamera = R"("camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov_y_deg": 60})";

/// A complete scene text with the test camera and the given objects array body.
inline std::string scene_with_objects(const std::string& objects) {
  return std::string("{\n  ") + kTestCamera + ",\n  \"objects\": [" + objects + "]\n}\n";
}

}  // namespace gazelight::scene::test
