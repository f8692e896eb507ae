// A GL ES 1.1 program on the real fbdev driver: gazelight-gears (in the initramfs, linked against
// gazelight's libEGL and libGLESv1_CM) draws the V8's two eyes through eglSwapBuffers onto the
// bochs framebuffer; SIGTERM ends it with the console back in text mode.
#include <fcntl.h>
#include <linux/fb.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <thread>

#include "guest_display_state.hpp"
#include "guest_process.hpp"
#include "hil_channel.hpp"

namespace gazelight::hil {
namespace {

/// Fraction of the visible width × height pixels (XRGB8888) with a channel above 120: the gears'
/// red, green and blue, not the dark background.
double gear_fraction(const std::string& device, int width, int height) {
  const int fd = open(device.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0.0;
  fb_fix_screeninfo fix{};
  fb_var_screeninfo var{};
  double fraction = 0.0;
  if (ioctl(fd, FBIOGET_FSCREENINFO, &fix) == 0 && ioctl(fd, FBIOGET_VSCREENINFO, &var) == 0 &&
      var.bits_per_pixel == 32) {
    void* memory = mmap(nullptr, fix.smem_len, PROT_READ, MAP_SHARED, fd, 0);
    if (memory != MAP_FAILED) {
      const auto* bytes =
          static_cast<const uint8_t*>(memory) + static_cast<size_t>(var.yoffset) * fix.line_length;
      long coloured = 0, sampled = 0;
      for (int y = 0; y < height && y < static_cast<int>(var.yres); y += 2) {
        for (int x = 0; x < width && x < static_cast<int>(var.xres); x += 2) {
          const uint8_t* p = bytes + static_cast<size_t>(y) * fix.line_length + static_cast<size_t>(x) * 4;
          coloured += std::max({p[0], p[1], p[2]}) > 120 ? 1 : 0;
          ++sampled;
        }
      }
      fraction = sampled > 0 ? static_cast<double>(coloured) / static_cast<double>(sampled) : 0.0;
      munmap(memory, fix.smem_len);
    }
  }
  close(fd);
  return fraction;
}

TEST(GearsFbdev, AGlesProgramDrawsBothEyesThroughEglSwapBuffers) {
  const std::string fb = find_framebuffer("bochs");
  ASSERT_FALSE(fb.empty()) << "no bochs framebuffer";
  ASSERT_EQ(console_mode(), KD_TEXT);
  ChildProcess gears(
      {"/hil/bin/gazelight-gears", "--hmd", "v8", "--frames", "1000000", "--display", "fbdev:" + fb},
      "/tmp/gears.log");
  ASSERT_TRUE(gears.started());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  double left = 0.0, right = 0.0;
  while (std::chrono::steady_clock::now() < deadline && gears.running()) {
    // Both halves of the 1280x480 side-by-side frame: one eye each.
    left = gear_fraction(fb, 640, 480);
    right = gear_fraction(fb, 1280, 480) * 2.0 - left;
    if (left > 0.03 && right > 0.03) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_GT(left, 0.03) << gears.log();
  EXPECT_GT(right, 0.03) << gears.log();
  EXPECT_EQ(console_mode(), KD_GRAPHICS);
  gears.signal(SIGTERM);
  const int status = gears.wait_exit(std::chrono::seconds(30));
  ASSERT_NE(status, -1) << "gazelight-gears did not end within 30 s of SIGTERM:\n" << gears.log();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "wait status " << status;
  EXPECT_EQ(console_mode(), KD_TEXT) << "the display backend restored the console";
}

}  // namespace
}  // namespace gazelight::hil
