#include "bench_soak.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "bench_frames.hpp"
#include "gazelight/core/allocation_counter.hpp"
#include "gazelight/engine/eye_workers.hpp"

namespace gazelight::apps {
namespace {

using Clock = std::chrono::steady_clock;

/// The number after `key` on its line of /proc/self/status ("VmRSS:   1234 kB").
int64_t status_field(const std::string& status, const std::string& key) {
  const size_t at = status.find("\n" + key);
  if (at == std::string::npos) return 0;
  std::istringstream line(status.substr(at + key.size() + 1));
  int64_t value = 0;
  line >> value;
  return value;
}

}  // namespace

ProcessUsage current_process_usage() {
  ProcessUsage usage;
  std::ifstream file("/proc/self/status");
  std::ostringstream contents;
  contents << "\n" << file.rdbuf();
  const std::string status = contents.str();
  usage.resident_kb = status_field(status, "VmRSS:");
  usage.threads = static_cast<int>(status_field(status, "Threads:"));
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd", ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    ++usage.open_files;
  }
  // The directory iterator's own descriptor was open while counting.
  if (usage.open_files > 0) --usage.open_files;
  return usage;
}

Result<SoakResult> run_soak(const SoakRequest& request) {
  Result<std::unique_ptr<engine::EyeWorkers>> loaded =
      engine::EyeWorkers::load(request.scene_path, request.profile.eye_width, request.profile.eye_height,
                               request.threads, kBenchEyeFormat);
  if (!loaded.ok()) return loaded.error();
  engine::EyeWorkers& workers = *loaded.value();
  SoakResult result;
  result.allocations_counted = allocation_counting_available();
  const Clock::time_point start = Clock::now();
  // Sampling reads /proc and allocates: its own allocations are kept out of the frames' count.
  uint64_t sampling_allocations = 0;
  auto sample = [&](double elapsed) {
    const uint64_t before = allocations_so_far();
    result.elapsed_s.push_back(elapsed);
    result.usage.push_back(current_process_usage());
    sampling_allocations += allocations_so_far() - before;
  };
  // The first frame allocates what the loops grow into; the soak counts from after it.
  const StereoCameras first =
      bench_eye_cameras(workers.loop(0), bench_frame_time(workers.loop(0), 0), request.profile);
  workers.render(bench_frame_time(workers.loop(0), 0), first.left, first.right);
  result.frames = 1;
  result.elapsed_s.reserve(static_cast<size_t>(request.seconds) + 2);
  result.usage.reserve(static_cast<size_t>(request.seconds) + 2);
  sample(0.0);
  sampling_allocations = 0;
  const uint64_t allocations_before = allocations_so_far();
  double next_sample = 1.0;
  for (;;) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (elapsed >= request.seconds) break;
    const auto index = static_cast<int>(result.frames % 1000000);
    const double t = bench_frame_time(workers.loop(0), index);
    const StereoCameras eyes = bench_eye_cameras(workers.loop(0), t, request.profile);
    workers.render(t, eyes.left, eyes.right);
    ++result.frames;
    if (elapsed >= next_sample) {
      sample(elapsed);
      next_sample += 1.0;
      if (request.progress) {
        const ProcessUsage& now = result.usage.back();
        std::fprintf(stderr, "\rsoak %.0f/%.0f s: %llu frames, RSS %lld kB, %d files, %d threads   ", elapsed,
                     request.seconds, static_cast<unsigned long long>(result.frames),
                     static_cast<long long>(now.resident_kb), now.open_files, now.threads);
      }
    }
  }
  sample(std::chrono::duration<double>(Clock::now() - start).count());
  result.allocations = allocations_so_far() - allocations_before - sampling_allocations;
  if (request.progress) std::fprintf(stderr, "\r%100s\r", "");
  return result;
}

std::string soak_report(const SoakRequest& request, const SoakResult& result) {
  const ProcessUsage& first = result.usage.front();
  const ProcessUsage& last = result.usage.back();
  ProcessUsage most = first;
  for (const ProcessUsage& u : result.usage) {
    most.resident_kb = std::max(most.resident_kb, u.resident_kb);
    most.open_files = std::max(most.open_files, u.open_files);
    most.threads = std::max(most.threads, u.threads);
  }
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line,
                "soak: %s, %dx%d per eye, %d threads, %.0f s, %llu stereo frames (%.1f per s)\n",
                std::filesystem::path(request.scene_path).filename().string().c_str(),
                request.profile.eye_width, request.profile.eye_height, request.threads,
                result.elapsed_s.back(), static_cast<unsigned long long>(result.frames),
                static_cast<double>(result.frames) / std::max(result.elapsed_s.back(), 1e-9));
  out << line;
  std::snprintf(line, sizeof line, "%-22s %12s %12s %12s\n", "", "start", "end", "largest");
  out << line;
  std::snprintf(line, sizeof line, "%-22s %12lld %12lld %12lld\n", "resident memory (kB)",
                static_cast<long long>(first.resident_kb), static_cast<long long>(last.resident_kb),
                static_cast<long long>(most.resident_kb));
  out << line;
  std::snprintf(line, sizeof line, "%-22s %12d %12d %12d\n", "open files", first.open_files, last.open_files,
                most.open_files);
  out << line;
  std::snprintf(line, sizeof line, "%-22s %12d %12d %12d\n", "threads", first.threads, last.threads,
                most.threads);
  out << line;
  if (result.allocations_counted) {
    std::snprintf(line, sizeof line, "heap allocations after the first frame: %llu\n",
                  static_cast<unsigned long long>(result.allocations));
  } else {
    std::snprintf(line, sizeof line, "heap allocations: not counted in this build (sanitizers)\n");
  }
  out << line;
  const bool flat = last.resident_kb <= first.resident_kb + 1024 && last.open_files == first.open_files &&
                    last.threads == first.threads && result.allocations == 0;
  out << (flat ? "flat: nothing grew\n" : "GREW: see the rows above\n");
  return out.str();
}

}  // namespace gazelight::apps
