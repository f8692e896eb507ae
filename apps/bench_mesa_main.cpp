// gazelight-bench-mesa: the Mesa rows of `gazelight bench`, a program of its own so that only it
// links OSMesa (and through it LLVM). The bench starts it once per row and round, with
// GALLIUM_DRIVER and LP_NUM_THREADS set for the row, and reads one frame time in milliseconds per
// line from its standard output (bench_mesa_process.hpp).
#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "bench_mesa.hpp"
#include "exit_codes.hpp"
#include "gazelight/hmd/profile.hpp"
#include "gazelight/scene/scene_loader.hpp"

namespace {

using gazelight::apps::kExitBadInput;
using gazelight::apps::kExitFailure;
using gazelight::apps::kExitOk;

int measure(const std::string& driver, const std::string& hmd_name, gazelight::apps::MesaRunRequest request) {
  gazelight::Result<gazelight::hmd::HmdProfile> profile = gazelight::hmd::find_profile(hmd_name);
  if (!profile.ok()) {
    std::fprintf(stderr, "gazelight-bench-mesa: --hmd: %s\n", profile.error().message.c_str());
    return kExitBadInput;
  }
  request.profile = profile.value();
  gazelight::Result<std::vector<double>> times = gazelight::apps::run_mesa_frames(request);
  if (!times.ok()) {
    std::fprintf(stderr, "gazelight bench (Mesa %s): %s\n", driver.c_str(), times.error().message.c_str());
    return kExitFailure;
  }
  for (const double ms : times.value()) std::printf("%.6f\n", ms);
  return kExitOk;
}

int run(int argc, char** argv) {
  CLI::App app{
      "gazelight-bench-mesa: the frames of `gazelight bench` drawn by Mesa's fixed-function GL "
      "(OSMesa), one frame time in ms per line. Started by `gazelight bench`; GALLIUM_DRIVER and "
      "LP_NUM_THREADS choose Mesa's driver."};
  gazelight::apps::MesaRunRequest request;
  std::string hmd_name = "v8";
  std::string driver = "llvmpipe";
  long long max_scene_mb = static_cast<long long>(gazelight::scene::kDefaultSceneMemoryBytes >> 20);
  app.add_option("--scene", request.scene_path, "Scene file")->required();
  app.add_option("--hmd", hmd_name, "HMD profile: name or JSON file")->capture_default_str();
  app.add_option("--warmup", request.warmup_frames, "Frames drawn before the measured ones")
      ->check(CLI::Range(0, 100000));
  app.add_option("--frames", request.frames, "Measured frames")->required()->check(CLI::Range(1, 100000));
  app.add_option("--first-frame", request.first_frame, "Head path frame of the first measured frame")
      ->check(CLI::Range(0, 100000000));
  app.add_option("--driver", driver, "The row's Mesa driver, for messages")->capture_default_str();
  app.add_option("--image", request.png_path, "Write the last frame (both eyes) to this PNG");
  app.add_option("--max-scene-mb", max_scene_mb, "Scene memory budget in MB")
      ->check(CLI::Range(1LL, 1LL << 20));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  gazelight::scene::set_scene_memory_limit(static_cast<std::uintmax_t>(max_scene_mb) << 20);
  return measure(driver, hmd_name, request);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelight-bench-mesa: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "gazelight-bench-mesa: internal error: unknown exception\n");
  }
  return kExitFailure;
}
