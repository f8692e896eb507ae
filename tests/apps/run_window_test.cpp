// The desktop preview window under a virtual X server (Xvfb): a screenshot of the screen (xwd) shows
// exactly the frame `gazelight run` writes to PNG for the same scene and HMD, and SIGTERM ends the run
// cleanly. Xvfb and xwd are required (tools/install-deps.sh installs them): without them the test fails.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gazelight/platform/image_io.hpp"

namespace gazelight::apps::test {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::optional<std::string> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return std::nullopt;
}

/// A child process (argv[0] is a path), stdout and stderr to `log`, killed and reaped when destroyed.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& display, const fs::path& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      if (!display.empty()) ::setenv("DISPLAY", display.c_str(), 1);
      // Sanitizer builds: SDL's X11 backend leaks at exit inside libdbus and a driver it unloads
      // (frames LeakSanitizer cannot name, so no suppression matches). Leak checking of `gazelight
      // run` itself is covered by run_cli_test's PNG runs; here ASan/UBSan still check every access.
      ::setenv("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1", 1);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
      const int null = ::open("/dev/null", O_RDONLY);
      if (null >= 0) ::dup2(null, 0);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Child() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// Sends `signal` and waits up to `timeout` for the exit; the exit status, or none.
  std::optional<int> stop(int signal, std::chrono::seconds timeout) {
    ::kill(pid_, signal);
    return wait_exit(timeout);
  }
  /// Waits up to `timeout` for the exit; the exit status, or none.
  std::optional<int> wait_exit(std::chrono::seconds timeout) {
    if (status_) return status_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = status;
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }
  bool running() {
    if (status_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) status_ = status;
    return !status_;
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// A screen dump in X Window Dump format (what `xwd -root` writes), decoded to RGB.
struct Screenshot {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
};

uint32_t be32(const std::string& bytes, size_t at) {
  return (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at])) << 24) |
         (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 1])) << 16) |
         (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 2])) << 8) |
         static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 3]));
}

int mask_shift(uint32_t mask) {
  int shift = 0;
  while (mask != 0 && (mask & 1u) == 0) mask >>= 1, ++shift;
  return shift;
}

/// Decodes a 24/32-bit TrueColor ZPixmap dump (Xvfb's); empty on anything else.
std::optional<Screenshot> decode_xwd(const std::string& bytes) {
  if (bytes.size() < 100) return std::nullopt;
  const uint32_t header_size = be32(bytes, 0), version = be32(bytes, 4), format = be32(bytes, 8);
  const uint32_t width = be32(bytes, 16), height = be32(bytes, 20), byte_order = be32(bytes, 28);
  const uint32_t bits_per_pixel = be32(bytes, 44), bytes_per_line = be32(bytes, 48);
  const uint32_t red = be32(bytes, 56), green = be32(bytes, 60), blue = be32(bytes, 64);
  const uint32_t colors = be32(bytes, 76);
  if (version != 7 || format != 2 || bits_per_pixel != 32 || width == 0 || height == 0) return std::nullopt;
  const size_t pixels = header_size + static_cast<size_t>(colors) * 12;
  if (bytes.size() < pixels + static_cast<size_t>(bytes_per_line) * height) return std::nullopt;
  Screenshot shot;
  shot.width = static_cast<int>(width);
  shot.height = static_cast<int>(height);
  shot.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const size_t at = pixels + static_cast<size_t>(y) * bytes_per_line + static_cast<size_t>(x) * 4;
      const auto b = [&](size_t i) { return static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + i])); };
      const uint32_t value = byte_order == 0 ? (b(3) << 24 | b(2) << 16 | b(1) << 8 | b(0))
                                             : (b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3));
      uint8_t* out = &shot.rgb[(static_cast<size_t>(y) * width + x) * 3];
      out[0] = static_cast<uint8_t>((value & red) >> mask_shift(red));
      out[1] = static_cast<uint8_t>((value & green) >> mask_shift(green));
      out[2] = static_cast<uint8_t>((value & blue) >> mask_shift(blue));
    }
  }
  return shot;
}

/// Pixels of `shot`'s top-left that differ from `frame` by more than 2 in any channel.
size_t differing_pixels(const Screenshot& shot, const platform::RgbaImage& frame) {
  size_t differing = 0;
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      const uint8_t* s = &shot.rgb[(static_cast<size_t>(y) * shot.width + x) * 3];
      const uint8_t* f = &frame.rgba[(static_cast<size_t>(y) * frame.width + x) * 4];
      for (int c = 0; c < 3; ++c) {
        if (std::abs(static_cast<int>(s[c]) - static_cast<int>(f[c])) > 2) {
          ++differing;
          break;
        }
      }
    }
  }
  return differing;
}

class RunWindow : public ::testing::Test {
 protected:
  RunWindow() {
    dir_ = fs::temp_directory_path() / ("gazelight-run-window-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~RunWindow() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(RunWindow, XvfbScreenshotShowsTheFrameThePngDisplayWrites) {
  const std::optional<std::string> xvfb = find_program("Xvfb");
  const std::optional<std::string> xwd = find_program("xwd");
  ASSERT_TRUE(xvfb) << "Xvfb is not installed: the preview window cannot be tested (install xvfb, e.g. with "
                       "tools/install-deps.sh)";
  ASSERT_TRUE(xwd) << "xwd is not installed: no screenshot can be taken (install x11-apps, e.g. with "
                      "tools/install-deps.sh)";
  const std::string cli = GAZELIGHT_EXECUTABLE;
  const std::string scene = std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/demo.json";

  // The reference: the same scene, HMD and (fixed) head pose through the PNG display.
  {
    Child png({cli, "run", scene, "--hmd", "v8", "--frames", "1", "--out", (dir_ / "png").string()}, "",
              dir_ / "png.log");
    const std::optional<int> status = png.wait_exit(std::chrono::seconds(120));
    ASSERT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << read_text(dir_ / "png.log");
  }
  Result<platform::RgbaImage> frame = platform::load_image((dir_ / "png/frame-000000.png").string());
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  ASSERT_EQ(frame->width, 1280);

  // A private X server with a screen exactly the V8 scan-out, so the window covers it.
  int number = 0;
  for (number = 90 + ::getpid() % 50; number < 200; ++number) {
    if (!fs::exists("/tmp/.X" + std::to_string(number) + "-lock")) break;
  }
  // Built by appending: GCC 12 warns falsely (-Wrestrict) about ":" + std::to_string(...).
  std::string display = ":";
  display += std::to_string(number);
  Child server({*xvfb, display, "-screen", "0", "1280x480x24", "-nolisten", "tcp"}, "", dir_ / "xvfb.log");
  const fs::path socket = "/tmp/.X11-unix/X" + std::to_string(number);
  for (int i = 0; i < 200 && !fs::exists(socket); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(socket)) << "Xvfb " << display << " did not start: " << read_text(dir_ / "xvfb.log");

  Child window({cli, "run", scene, "--hmd", "v8", "--display", "window", "--frames", "100000000", "--out",
                (dir_ / "window").string()},
               display, dir_ / "window.log");
  // Screenshots until the window shows the frame (it takes a moment to map and draw).
  size_t best = SIZE_MAX;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && best != 0) {
    ASSERT_TRUE(window.running()) << "gazelight run --display window ended early: "
                                  << read_text(dir_ / "window.log");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    std::string command = "'";
    command += *xwd;
    command += "' -root -silent -display " + display + " -out '" + (dir_ / "shot.xwd").string() + "' 2>>'" +
               (dir_ / "xwd.log").string() + "'";
    if (std::system(command.c_str()) != 0) continue;
    const std::optional<Screenshot> shot = decode_xwd(read_text(dir_ / "shot.xwd"));
    ASSERT_TRUE(shot) << "xwd wrote a dump this test cannot decode (expected 32-bit TrueColor)";
    ASSERT_GE(shot->width, frame->width);
    ASSERT_GE(shot->height, frame->height);
    best = std::min(best, differing_pixels(*shot, *frame));
  }
  EXPECT_EQ(best, 0u) << "pixels of the screenshot that differ from the PNG frame (of "
                      << frame->width * frame->height
                      << "); gazelight said: " << read_text(dir_ / "window.log");

  // SIGTERM stops the run cleanly: exit 0 and the latency report written.
  const std::optional<int> status = window.stop(SIGTERM, std::chrono::seconds(30));
  ASSERT_TRUE(status) << "gazelight run did not stop on SIGTERM";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << read_text(dir_ / "window.log");
  EXPECT_TRUE(fs::exists(dir_ / "window/latency.txt")) << read_text(dir_ / "window.log");
  EXPECT_NE(read_text(dir_ / "window.log").find("display: window"), std::string::npos);
}

}  // namespace
}  // namespace gazelight::apps::test
