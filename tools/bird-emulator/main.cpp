// bird-emulator: a Flock of Birds on a pseudo-terminal, for trying `gazelight track` without a bird.
//   bird-emulator [--birds N] [--ert] [--period-ms P (default 10)] [--silent | --chatter]
//                 [--garbage-every N] [--drop-every N] [--stall-after S]
// Prints the device to open (e.g. fob:/dev/pts/7) and runs until interrupted.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include "bird_emulator.hpp"

namespace {

std::atomic<bool> g_interrupted{false};

void on_signal(int /*signal*/) {
  g_interrupted.store(true);
}

int usage() {
  std::fprintf(stderr,
               "usage: bird-emulator [--birds N] [--ert] [--period-ms P] [--silent | --chatter]\n"
               "                     [--garbage-every N] [--drop-every N] [--stall-after S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using gazelight::tools::BirdEmulator;
  using gazelight::tools::BirdEmulatorOptions;
  using gazelight::tools::EmulatorPersonality;
  BirdEmulatorOptions options;
  options.stream_period = std::chrono::milliseconds(10);  // about the rate of a real bird
  long garbage_every = 0;
  long drop_every = 0;
  double stall_after_s = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--birds" && has_value) {
      options.bird_count = std::atoi(argv[++i]);
    } else if (arg == "--ert") {
      options.extended_range = true;
    } else if (arg == "--period-ms" && has_value) {
      options.stream_period = std::chrono::microseconds(static_cast<long>(std::atof(argv[++i]) * 1000.0));
    } else if (arg == "--silent") {
      options.personality = EmulatorPersonality::silent;
    } else if (arg == "--chatter") {
      options.personality = EmulatorPersonality::chatter;
    } else if (arg == "--garbage-every" && has_value) {
      garbage_every = std::atol(argv[++i]);
    } else if (arg == "--drop-every" && has_value) {
      drop_every = std::atol(argv[++i]);
    } else if (arg == "--stall-after" && has_value) {
      stall_after_s = std::atof(argv[++i]);
    } else {
      return usage();
    }
  }
  if (options.bird_count < 1 || options.bird_count > 14 || options.stream_period.count() <= 0) return usage();

  std::string error;
  auto emulator = BirdEmulator::start(options, &error);
  if (!emulator) {
    std::fprintf(stderr, "bird-emulator: %s\n", error.c_str());
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("fob:%s\n", emulator->device_path().c_str());
  std::fflush(stdout);

  const auto started = std::chrono::steady_clock::now();
  std::size_t seen = 0;
  bool stalled = false;
  while (!g_interrupted.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::size_t sent = emulator->sent_records().size();
    for (; seen < sent; ++seen) {
      if (garbage_every > 0 && seen % static_cast<std::size_t>(garbage_every) == 0) {
        emulator->inject_garbage({0x13, 0x85, 0x22, 0x7F, 0xC0, 0x01});
      }
      if (drop_every > 0 && seen % static_cast<std::size_t>(drop_every) == 0)
        emulator->drop_bytes_from_next_record(3, 1);
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!stalled && stall_after_s > 0.0 && elapsed > stall_after_s) {
      emulator->set_stalled(true);
      stalled = true;
      std::fprintf(stderr, "bird-emulator: stalled\n");
    }
  }
  return 0;
}
