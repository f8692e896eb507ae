// `gazelight run` end to end inside the HIL guest: the real CLI (put into the initramfs by hil.py
// --file, with run_guest_scene.json) plays a view-dependent scene on KMS (side-by-side V8,
// frame-sequential 5DT, the V8 on two cards) and on fbdev (side-by-side V8). Once a rendered frame
// is on screen the process is stopped (SIGSTOP, so the scan-out holds still), the screen is dumped,
// and the run is ended with SIGTERM: it must exit 0 and leave the console as it found it (mode,
// framebuffer, VT text mode). The host (tests/hil/host) compares each dump with the PNG that
// `gazelight run --display png:` writes for the same scene: every frame of that scene is the same
// image, so the dump may be of any frame. RunCliKmsSigterm ends 50 runs with SIGTERM at random
// moments, from start-up to the frame loop, and requires the console back after each.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fb.h>
#include <linux/kd.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "guest_display_state.hpp"
#include "guest_process.hpp"
#include "hil_channel.hpp"

namespace gazelight::hil {
namespace {

constexpr const char* kCli = "/hil/bin/gazelight";
constexpr const char* kScene = "/hil/scenes/run_guest_scene.json";
// Generous: TCG on a loaded two-core machine renders a frame in a few hundred milliseconds.
constexpr auto kFirstFrameTimeout = std::chrono::seconds(60);

/// `gazelight run SCENE --out /tmp/NAME ARGS...` in a child process, its output in /tmp/NAME.log.
class CliRun : public ChildProcess {
 public:
  CliRun(const std::string& name, const std::vector<std::string>& args)
      : ChildProcess(command(name, args), "/tmp/" + name + ".log") {}

 private:
  static std::vector<std::string> command(const std::string& name, const std::vector<std::string>& args) {
    std::vector<std::string> argv{kCli, "run", kScene, "--out", "/tmp/" + name};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  }
};

/// Polls `shown` every 50 ms while the run lives; false when it exits or the time runs out.
bool wait_until(CliRun& run, const std::function<bool()>& shown) {
  const auto deadline = std::chrono::steady_clock::now() + kFirstFrameTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (!run.running()) return false;
    if (shown()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

/// A page flip has happened on `card` once its CRTC has shown two framebuffers other than the
/// console's: the mode set's (black) one and a flipped-to, rendered one, in either order.
std::function<bool()> flipped_on(const std::string& card, uint32_t console_buffer) {
  auto seen = std::make_shared<std::set<uint32_t>>();
  return [card, console_buffer, seen] {
    const uint32_t now = crtc_state(card).buffer_id;
    if (now != 0 && now != console_buffer) seen->insert(now);
    return seen->size() >= 2;
  };
}

/// Stops the run with a frame on screen, dumps each (dump name, QEMU device), then ends it with
/// SIGTERM and expects a clean exit.
void dump_and_terminate(CliRun& run, const std::vector<std::pair<std::string, std::string>>& dumps,
                        std::chrono::milliseconds settle = std::chrono::milliseconds(0)) {
  run.signal(SIGSTOP);
  std::this_thread::sleep_for(settle);
  for (const auto& [name, device] : dumps) {
    Status dumped = request_screendump(name, device);
    EXPECT_TRUE(dumped.ok()) << dumped.error().message;
  }
  run.signal(SIGCONT);
  run.signal(SIGTERM);
  const int status = run.wait_exit(std::chrono::seconds(30));
  const std::string log = run.log();
  ASSERT_NE(status, -1) << "gazelight run did not end within 30 s of SIGTERM:\n" << log;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "wait status " << status << ":\n" << log;
  EXPECT_NE(log.find("frames presented: "), std::string::npos) << log;
}

/// Runs the scene on KMS, dumps once a flip happened on every card, terminates, checks the restore.
void run_on_kms(const std::string& name, const std::vector<std::string>& args,
                const std::vector<std::pair<std::string, std::string>>& dumps,
                const std::vector<std::string>& cards) {
  ASSERT_EQ(console_mode(), KD_TEXT);
  std::vector<CrtcState> console;
  for (const std::string& card : cards) console.push_back(crtc_state(card));
  CliRun run(name, args);
  ASSERT_TRUE(run.started());
  for (size_t i = 0; i < cards.size(); ++i) {
    ASSERT_TRUE(wait_until(run, flipped_on(cards[i], console[i].buffer_id)))
        << "no rendered frame flipped onto " << cards[i] << ":\n"
        << run.log();
  }
  EXPECT_EQ(console_mode(), KD_GRAPHICS) << "the run switched the VT to graphics";
  // The CRTC reports the new framebuffer when the flip is queued; the driver's commit worker
  // programs the scan-out a little later. Every frame of the scene is the same, so waiting is safe.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_NO_FATAL_FAILURE(dump_and_terminate(run, dumps));
  std::cout << run.log();
  // card0 carries the console; a second card's CRTC may come back as its fbdev emulation's own
  // mode (the kernel restores that when the last DRM client closes), but not as the run's.
  const CrtcState after = crtc_state(cards[0]);
  EXPECT_EQ(after.buffer_id, console[0].buffer_id) << cards[0] << ": the console's framebuffer is back";
  EXPECT_EQ(after.width, console[0].width) << cards[0];
  EXPECT_EQ(after.height, console[0].height) << cards[0];
  for (size_t i = 1; i < cards.size(); ++i) {
    EXPECT_NE(crtc_state(cards[i]).width, 640) << cards[i] << " still shows the run's mode";
  }
  EXPECT_EQ(console_mode(), KD_TEXT) << "the VT is back in text mode";
}

TEST(RunCliKms, SideBySideV8) {
  run_on_kms("run-kms-sbs-v8", {"--hmd", "v8", "--display", "kms"}, {{"run-kms-sbs-v8", ""}},
             {"/dev/dri/card0"});
}

TEST(RunCliKms, FrameSequential5dtWithSyncCode) {
  run_on_kms("run-kms-fs-5dt", {"--hmd", "5dt-800", "--display", "kms", "--sync-code"},
             {{"run-kms-fs-5dt", ""}}, {"/dev/dri/card0"});
}

TEST(RunCliKms, SideBySideV8OnTwoCards) {
  run_on_kms("run-kms2-v8", {"--hmd", "v8", "--display", "kms:/dev/dri/card0+/dev/dri/card1"},
             {{"run-kms2-v8-left", ""}, {"run-kms2-v8-right", "eye2"}}, {"/dev/dri/card0", "/dev/dri/card1"});
}

// SIGTERM at 50 random moments: 25 measured from the start of the process (loading, opening the
// card, the mode set), 25 from the first page flip (the frame loop). Each run must end within 30 s
// (exit 0, or killed by the signal if it came before gazelight installed its handler, when nothing
// on screen was touched yet) and leave card0's CRTC and the VT as they were.
TEST(RunCliKmsSigterm, FiftyRandomMomentsEachRestoreTheConsole) {
  constexpr int kRuns = 50;
  const std::string card = "/dev/dri/card0";
  ASSERT_EQ(console_mode(), KD_TEXT);
  const CrtcState console = crtc_state(card);
  std::mt19937 random(20261224);  // fixed: the same moments in every run of the test
  std::uniform_int_distribution<int> from_start_ms(0, 1500);
  std::uniform_int_distribution<int> from_flip_ms(0, 1000);
  int exited_cleanly = 0;
  int killed_before_handler = 0;
  int in_frame_loop = 0;
  for (int i = 0; i < kRuns; ++i) {
    const bool after_flip = i % 2 == 1;
    const int delay_ms = after_flip ? from_flip_ms(random) : from_start_ms(random);
    CliRun run("run-kms-sigterm-" + std::to_string(i), {"--hmd", "v8", "--display", "kms"});
    ASSERT_TRUE(run.started());
    if (after_flip) {
      ASSERT_TRUE(wait_until(run, flipped_on(card, console.buffer_id)))
          << "run " << i << ": no rendered frame flipped onto " << card << ":\n"
          << run.log();
      ++in_frame_loop;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(delay_ms);
    while (run.running() && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(run.running()) << "run " << i << " ended by itself:\n" << run.log();
    run.signal(SIGTERM);
    const int status = run.wait_exit(std::chrono::seconds(30));
    const std::string log = run.log();
    ASSERT_NE(status, -1) << "run " << i << " (SIGTERM " << delay_ms << " ms after "
                          << (after_flip ? "the first flip" : "start") << ") did not end within 30 s:\n"
                          << log;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      ++exited_cleanly;
    } else {
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM && !after_flip)
          << "run " << i << ": wait status " << status << ":\n"
          << log;
      ++killed_before_handler;
    }
    const CrtcState after = crtc_state(card);
    EXPECT_EQ(after.buffer_id, console.buffer_id) << "run " << i << ": the console's framebuffer is not back";
    EXPECT_EQ(after.width, console.width) << "run " << i;
    EXPECT_EQ(after.height, console.height) << "run " << i;
    EXPECT_EQ(console_mode(), KD_TEXT) << "run " << i << ": the VT is not back in text mode";
    if (HasFailure()) {
      std::cout << log;
      return;
    }
  }
  EXPECT_EQ(in_frame_loop, kRuns / 2);
  std::printf(
      "run guest: SIGTERM at %d moments: %d exited 0, %d ended by the signal before the handler; %d in "
      "the frame loop; the console came back every time\n",
      kRuns, exited_cleanly, killed_before_handler, in_frame_loop);
}

/// The share of non-black pixels in the top-left W×H of an XRGB8888 framebuffer's visible rows,
/// sampled every 4th pixel and row (a full scan under TCG would take CPU time from the run).
double lit_fraction(const std::string& device, int width, int height) {
  const int fd = open(device.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0.0;
  fb_fix_screeninfo fix{};
  fb_var_screeninfo var{};
  double fraction = 0.0;
  if (ioctl(fd, FBIOGET_FSCREENINFO, &fix) == 0 && ioctl(fd, FBIOGET_VSCREENINFO, &var) == 0) {
    void* memory = mmap(nullptr, fix.smem_len, PROT_READ, MAP_SHARED, fd, 0);
    if (memory != MAP_FAILED) {
      const auto* bytes = static_cast<const uint8_t*>(memory);
      long lit = 0;
      long sampled = 0;
      for (int y = 0; y < height; y += 4) {
        const auto* row = reinterpret_cast<const uint32_t*>(bytes + (var.yoffset + y) * fix.line_length);
        for (int x = 0; x < width; x += 4, ++sampled) lit += (row[x] & 0x00FFFFFFu) != 0 ? 1 : 0;
      }
      fraction = sampled > 0 ? static_cast<double>(lit) / static_cast<double>(sampled) : 0.0;
      munmap(memory, fix.smem_len);
    }
  }
  close(fd);
  return fraction;
}

TEST(RunCliFbdev, SideBySideV8) {
  const std::string fb = find_framebuffer("bochs");
  ASSERT_FALSE(fb.empty()) << "no bochs framebuffer";
  ASSERT_EQ(console_mode(), KD_TEXT);
  CliRun run("run-fbdev-sbs-v8", {"--hmd", "v8", "--display", "fbdev:" + fb});
  ASSERT_TRUE(run.started());
  // The backend clears the screen and switches the VT to graphics; the scene's background is
  // not black, so a mostly lit 1280x480 means the first frame is being copied in. Every later
  // copy writes the same bytes, so once the first has finished the screen holds still.
  ASSERT_TRUE(
      wait_until(run, [&] { return console_mode() == KD_GRAPHICS && lit_fraction(fb, 1280, 480) > 0.8; }))
      << "no rendered frame on " << fb << ":\n"
      << run.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // DRM's fbdev emulation copies damaged pages to the scan-out from a worker: give it time.
  ASSERT_NO_FATAL_FAILURE(
      dump_and_terminate(run, {{"run-fbdev-sbs-v8", ""}}, std::chrono::milliseconds(300)));
  std::cout << run.log();
  EXPECT_EQ(console_mode(), KD_TEXT) << "the VT is back in text mode";
  const std::string log = run.log();
  EXPECT_NE(log.find("display: fbdev " + fb), std::string::npos) << log;
}

}  // namespace
}  // namespace gazelight::hil
