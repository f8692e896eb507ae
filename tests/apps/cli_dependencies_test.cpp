// What the `gazelight` CLI links and loads: only what every HMD run needs. Mesa (and LLVM) are only
// in gazelight-bench-mesa, SDL2 (and X11, Wayland, the sound libraries) only in the window module
// gazelight-display-sdl.so; the CLI names both files when they are missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "elf_needed.hpp"

namespace {

namespace fs = std::filesystem;
using gazelight::test::CliRun;

bool starts_with_any(const std::string& name, const std::vector<std::string>& prefixes) {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](const std::string& p) { return name.starts_with(p); });
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : " ") + n;
  return text;
}

/// A copy of the CLI alone in a folder of its own: neither the Mesa program nor the window module next to it.
fs::path lone_cli(const fs::path& dir) {
  const fs::path folder = dir / "alone";
  fs::create_directories(folder);
  fs::path copy = folder / "gazelight";
  fs::copy_file(GAZELIGHT_CLI_FILE, copy, fs::copy_options::overwrite_existing);
  return copy;
}

std::string runnable(const fs::path& program) {
  const std::string runner = GAZELIGHT_RUNNER;
  return runner.empty() ? program.string() : runner + " " + program.string();
}

std::string helicopter() {
  return std::string(GAZELIGHT_SOURCE_DIR) + "/scenes/helicopter.json";
}

std::string small_hmd(const fs::path& dir) {
  std::string path = (dir / "small-hmd.json").string();
  std::ofstream(path) << R"({"name": "small", "eye_width": 64, "eye_height": 48, "fov_diagonal_deg": 40,
                             "stereo": "side-by-side"})";
  return path;
}

TEST(CliDependencies, CliLinksOnlyWhatEveryHmdRunNeeds) {
  auto needed = gazelight::test::elf_needed_libraries(GAZELIGHT_CLI_FILE);
  ASSERT_TRUE(needed.ok()) << needed.error().message;
  EXPECT_FALSE(needed->empty());
  // libc, libstdc++ and its runtime, libm, libdrm (KMS), libusb (USB trackers), the image and mesh
  // libraries; the sanitizer runtimes in the sanitizer builds.
  const std::vector<std::string> allowed{
      "libc.so",   "libstdc++.so",        "libgcc_s.so",         "libm.so",    "libdrm.so",  "libusb-1.0.so",
      "libstb.so", "libtinyobjloader.so", "libmeshoptimizer.so", "libasan.so", "libubsan.so"};
  for (const std::string& library : *needed)
    EXPECT_TRUE(starts_with_any(library, allowed)) << library << " is linked by the CLI: " << joined(*needed);
  const std::vector<std::string> heavy{"libOSMesa", "libGL",      "libLLVM",  "libSDL2",
                                       "libX11",    "libwayland", "libpulse", "libasound"};
  for (const std::string& library : *needed)
    EXPECT_FALSE(starts_with_any(library, heavy)) << library << " must not be linked by the CLI";
}

#if GAZELIGHT_TEST_HAS_MESA_PROGRAM
TEST(CliDependencies, OnlyTheBenchMesaProgramLinksOsmesa) {
  auto needed = gazelight::test::elf_needed_libraries(GAZELIGHT_BENCH_MESA_FILE);
  ASSERT_TRUE(needed.ok()) << needed.error().message;
  EXPECT_TRUE(std::any_of(needed->begin(), needed->end(), [](const std::string& n) {
    return n.starts_with("libOSMesa");
  })) << joined(*needed);
}

// Without gazelight-bench-mesa next to it the bench still measures gazelight and succeeds; each Mesa
// row is reported not measured, naming the file it looked for and how to get it.
TEST(CliDependencies, BenchWithoutTheMesaProgramNamesIt) {
  const fs::path dir = gazelight::test::per_test_dir("cli-dependencies");
  const fs::path cli = lone_cli(dir);
  const std::string json = (dir / "bench.json").string();
  const CliRun run =
      gazelight::test::run_shell(runnable(cli) + " bench --scene " + helicopter() + " --hmd " +
                                     small_hmd(dir) + " --frames 1 --warmup 0 --rounds 1 --json " + json,
                                 dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream file(json);
  const nlohmann::json report = nlohmann::json::parse(file, nullptr, false);
  ASSERT_TRUE(report.is_object()) << json;
  const nlohmann::json& renderers = report["renderers"];
  ASSERT_EQ(renderers.size(), 4u) << "one gazelight row and three Mesa rows";
  const std::string looked_for = (cli.parent_path() / "gazelight-bench-mesa").string();
  for (size_t i = 1; i < renderers.size(); ++i) {
    ASSERT_TRUE(renderers[i].contains("failure"))
        << renderers[i]["name"] << " was measured without the program";
    const std::string failure = renderers[i]["failure"].get<std::string>();
    EXPECT_NE(failure.find("gazelight-bench-mesa not found"), std::string::npos) << failure;
    EXPECT_NE(failure.find(looked_for), std::string::npos) << failure;
    EXPECT_NE(failure.find("cmake --install"), std::string::npos) << failure;
  }
  EXPECT_NE(run.out.find("not measured: gazelight-bench-mesa not found"), std::string::npos) << run.out;
}
#endif

#if GAZELIGHT_TEST_HAS_WINDOW_MODULE
TEST(CliDependencies, OnlyTheWindowModuleLinksSdl2) {
  auto needed = gazelight::test::elf_needed_libraries(GAZELIGHT_WINDOW_MODULE_FILE);
  ASSERT_TRUE(needed.ok()) << needed.error().message;
  EXPECT_TRUE(std::any_of(needed->begin(), needed->end(), [](const std::string& n) {
    return n.starts_with("libSDL2");
  })) << joined(*needed);
}

// `--display window` without the module next to the CLI (or installed): bad input, naming the module
// and every place it was looked for.
TEST(CliDependencies, WindowWithoutTheModuleNamesIt) {
  const fs::path dir = gazelight::test::per_test_dir("cli-dependencies");
  const fs::path cli = lone_cli(dir);
  const CliRun run = gazelight::test::run_shell(
      runnable(cli) + " run " + helicopter() + " --frames 1 --display window --out " + (dir / "out").string(),
      dir);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("gazelight-display-sdl.so not found"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find((cli.parent_path() / "gazelight-display-sdl.so").string()), std::string::npos)
      << run.err;
}

// A module file that does not load (here not an ELF file; the same when libSDL2 is missing): bad
// input, naming the file, why and what to install.
TEST(CliDependencies, WindowModuleThatDoesNotLoadSaysWhy) {
  const fs::path dir = gazelight::test::per_test_dir("cli-dependencies");
  const fs::path cli = lone_cli(dir);
  const fs::path module = cli.parent_path() / "gazelight-display-sdl.so";
  std::ofstream(module) << "not a shared library\n";
  const CliRun run = gazelight::test::run_shell(
      runnable(cli) + " run " + helicopter() + " --frames 1 --display window --out " + (dir / "out").string(),
      dir);
  fs::remove(module);
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("cannot load " + module.string()), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("libsdl2-2.0-0"), std::string::npos) << run.err;
}

// The module next to the CLI is loaded and opens its window; SDL's dummy video driver needs no
// desktop (the picture itself is checked under Xvfb by run_window_test).
TEST(CliDependencies, WindowLoadsTheModule) {
  const fs::path dir = gazelight::test::per_test_dir("cli-dependencies");
  const CliRun run = gazelight::test::run_shell(
      "SDL_VIDEODRIVER=dummy ASAN_OPTIONS=detect_leaks=0 " + std::string(GAZELIGHT_CLI) + " run " +
          helicopter() + " --frames 2 --display window --out " + (dir / "out").string(),
      dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("SDL2 dummy window"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("presented 2 frames"), std::string::npos) << run.out;
}
#endif

}  // namespace
