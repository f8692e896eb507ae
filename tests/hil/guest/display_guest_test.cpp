// Display tests that run inside the HIL guest (Debian's kernel under QEMU): fbdev on bochs-drm
// and vfb, KMS on bochs, and the presenters end to end. Scan-out content is checked twice: here
// by reading the visible fbdev memory, and on the host by comparing QEMU screendumps
// (tests/hil/host) with the same images.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fb.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <thread>

#include "gazelight/hmd/presenter.hpp"
#include "gazelight/hmd/sync_code.hpp"
#include "gazelight/platform/display_backends.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "guest_display_state.hpp"
#include "hil_channel.hpp"
#include "hil_patterns.hpp"

namespace gazelight::hil {
namespace {

using platform::Buffering;
using platform::DisplayRequest;
using platform::VsyncSource;
using raster::PixelFormat;

DisplayRequest request_for(int width, int height, double refresh = 60.0) {
  DisplayRequest request;
  request.width = width;
  request.height = height;
  request.refresh_hz = refresh;
  return request;
}

bool has_note(const platform::DisplayInfo& info, const std::string& part) {
  for (const std::string& note : info.notes) {
    if (note.find(part) != std::string::npos) return true;
  }
  return false;
}

std::string notes(const platform::DisplayInfo& info) {
  return platform::describe(info);
}

/// The part of an fbdev framebuffer that is on screen now (at the kernel's current yoffset).
class VisibleFramebuffer {
 public:
  explicit VisibleFramebuffer(const std::string& device) {
    fd_ = open(device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) return;
    ioctl(fd_, FBIOGET_FSCREENINFO, &fix_);
    size_ = fix_.smem_len;
    void* memory = mmap(nullptr, size_, PROT_READ, MAP_SHARED, fd_, 0);
    memory_ = memory == MAP_FAILED ? nullptr : static_cast<const uint8_t*>(memory);
  }
  ~VisibleFramebuffer() {
    if (memory_ != nullptr) munmap(const_cast<uint8_t*>(memory_), size_);
    if (fd_ >= 0) close(fd_);
  }
  fb_var_screeninfo var() const {
    fb_var_screeninfo v{};
    ioctl(fd_, FBIOGET_VSCREENINFO, &v);
    ioctl(fd_, FBIOGET_FSCREENINFO, &fix_);  // the line length follows the current mode
    return v;
  }
  /// Number of rows (of `frame`, converted to `format`) that differ from the visible memory.
  int differing_rows(const raster::ColorBuffer& frame, PixelFormat format) const {
    const fb_var_screeninfo v = var();
    raster::ColorBuffer converted(frame.width(), frame.height(), format);
    platform::blit(const_cast<raster::ColorBuffer&>(frame).view(), converted.view(), 0, 0);
    if (v.bits_per_pixel == 16 && v.red.offset == 0) swap_565(converted);  // vfb's BGR565
    const size_t row_bytes = static_cast<size_t>(frame.width()) * raster::bytes_per_pixel(format);
    int differing = 0;
    for (int y = 0; y < frame.height(); ++y) {
      const uint8_t* visible =
          memory_ + static_cast<size_t>(v.yoffset + static_cast<uint32_t>(y)) * fix_.line_length;
      if (std::memcmp(visible, converted.bytes().data() + static_cast<size_t>(y) * row_bytes, row_bytes) !=
          0) {
        ++differing;
      }
    }
    return differing;
  }
  /// The visible rows as a colour view (for reading the sync code).
  raster::ColorView view(int width, int height, PixelFormat format) const {
    raster::ColorView v;
    const uint32_t yoffset = var().yoffset;
    v.pixels = const_cast<uint8_t*>(memory_) + static_cast<size_t>(yoffset) * fix_.line_length;
    v.width = width;
    v.height = height;
    v.stride_bytes = static_cast<int>(fix_.line_length);
    v.format = format;
    return v;
  }
  bool ok() const { return memory_ != nullptr; }

  static void swap_565(raster::ColorBuffer& buffer) {
    uint8_t* p = buffer.view().pixels;
    for (size_t i = 0; i + 1 < buffer.bytes().size(); i += 2) {
      const auto v = static_cast<uint16_t>(p[i] | p[i + 1] << 8);
      const auto swapped = static_cast<uint16_t>((v & 0x1F) << 11 | (v & 0x07E0) | v >> 11);
      p[i] = static_cast<uint8_t>(swapped & 0xFF);
      p[i + 1] = static_cast<uint8_t>(swapped >> 8);
    }
  }

 private:
  int fd_ = -1;
  mutable fb_fix_screeninfo fix_{};
  size_t size_ = 0;
  const uint8_t* memory_ = nullptr;
};

/// Renders the frame-sequential eyes the presenter asks for and takes a dump after each frame.
void run_frame_sequential(platform::DisplayBackend& display, const std::string& backend,
                          bool wait_for_damage) {
  hmd::HmdProfile profile = hmd::find_profile("5dt-800").value();
  Result<std::unique_ptr<hmd::Presenter>> presenter =
      hmd::make_presenter(profile, display, hmd::PresenterOptions{.sync_code = true});
  ASSERT_TRUE(presenter.ok()) << presenter.error().message;
  raster::ColorBuffer left = eye_image(800, 600, hmd::Eye::kLeft);
  raster::ColorBuffer right = eye_image(800, 600, hmd::Eye::kRight);
  hmd::Eye previous = hmd::Eye::kRight;
  for (int frame = 0; frame < kFrameSequentialDumps; ++frame) {
    const hmd::Eye eye = (*presenter)->next_eyes()[0];
    EXPECT_NE(eye, previous) << "frame " << frame << ": eyes must alternate";
    previous = eye;
    const hmd::EyeImage image{eye, eye == hmd::Eye::kLeft ? left.view() : right.view()};
    Status shown = (*presenter)->present({&image, 1});
    ASSERT_TRUE(shown.ok()) << shown.error().message;
    EXPECT_EQ(hmd::eye_for_refresh((*presenter)->stats().last_refresh_index), eye) << "frame " << frame;
    if (wait_for_damage) std::this_thread::sleep_for(std::chrono::milliseconds(300));
    Status dumped = request_screendump(frame_sequential_dump(backend, frame, eye));
    ASSERT_TRUE(dumped.ok()) << dumped.error().message;
  }
  EXPECT_EQ((*presenter)->stats().parity_slips, 0u);
}

// ------------------------------------------------------------------------------------ fbdev

std::string bochs_fb() {
  return find_framebuffer("bochs");
}
std::string vfb_fb() {
  return find_framebuffer("Virtual FB");
}

TEST(FbdevBochs, ModeFormatPanAndVsyncFallback) {
  ASSERT_FALSE(bochs_fb().empty()) << "no bochs framebuffer";
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = bochs_fb()}, request_for(1280, 480));
  ASSERT_TRUE(display.ok()) << display.error().message;
  const platform::DisplayInfo& info = (*display)->info();
  std::cout << notes(info) << "\n";
  EXPECT_EQ(info.width, 1600);  // the boot mode (video=Virtual-1:1600x600)
  EXPECT_EQ(info.height, 600);
  EXPECT_EQ(info.format, PixelFormat::kXrgb8888);
  EXPECT_EQ(info.buffering, Buffering::kSingleCopy);  // see FbdevOptions::Pan
  EXPECT_TRUE(has_note(info, "no pan double-buffering on DRM's fbdev emulation")) << notes(info);
  EXPECT_EQ(info.vsync, VsyncSource::kTimerPacer);
  EXPECT_TRUE(has_note(info, "FBIO_WAITFORVSYNC returns without waiting")) << notes(info);
  EXPECT_TRUE(has_note(info, "top left")) << notes(info);
}

// drm_fbdev_overalloc=200 gives the double-height buffer; the pan ioctls work. (What reaches the
// scan-out from the lower half is not asserted: see FbdevOptions::Pan.)
TEST(FbdevBochs, ForcedPanDoubleBuffering) {
  Result<std::unique_ptr<platform::DisplayBackend>> display = platform::open_fbdev_display(
      {.device = bochs_fb(), .pan = platform::FbdevOptions::Pan::kForce}, request_for(1280, 480));
  ASSERT_TRUE(display.ok()) << display.error().message;
  EXPECT_EQ((*display)->info().buffering, Buffering::kPanDouble) << notes((*display)->info());
  VisibleFramebuffer visible(bochs_fb());
  EXPECT_EQ(visible.var().yres_virtual, 1200u);
  for (int frame = 0; frame < 2; ++frame) {
    raster::ColorBuffer card = test_card(1600, 600, 40 + frame);
    platform::blit(card.view(), (*display)->back_buffer(), 0, 0);
    ASSERT_TRUE((*display)->present().ok());
    EXPECT_EQ(visible.var().yoffset, frame == 0 ? 600u : 0u);
    EXPECT_EQ(visible.differing_rows(card, PixelFormat::kXrgb8888), 0) << "frame " << frame;
  }
}

TEST(FbdevBochs, SideBySideV8OnScreen) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = bochs_fb()}, request_for(1280, 480));
  ASSERT_TRUE(display.ok()) << display.error().message;
  Result<std::unique_ptr<hmd::Presenter>> presenter =
      hmd::make_presenter(hmd::find_profile("v8").value(), **display);
  ASSERT_TRUE(presenter.ok()) << presenter.error().message;
  raster::ColorBuffer left = eye_image(640, 480, hmd::Eye::kLeft);
  raster::ColorBuffer right = eye_image(640, 480, hmd::Eye::kRight);
  const hmd::EyeImage images[] = {{hmd::Eye::kLeft, left.view()}, {hmd::Eye::kRight, right.view()}};
  VisibleFramebuffer visible(bochs_fb());
  ASSERT_TRUE(visible.ok());
  ASSERT_TRUE((*presenter)->present(images).ok());
  EXPECT_EQ(visible.differing_rows(side_by_side_frame(640, 480), PixelFormat::kXrgb8888), 0);
  // DRM's fbdev emulation copies damaged pages to the scan-out from a worker: give it time.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  Status dumped = request_screendump("fbdev-sbs-v8");
  ASSERT_TRUE(dumped.ok()) << dumped.error().message;
}

TEST(FbdevBochs, FrameSequential5dtOnScreen) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = bochs_fb()}, request_for(800, 600, 120.0));
  ASSERT_TRUE(display.ok()) << display.error().message;
  run_frame_sequential(**display, "fbdev", true);
}

TEST(FbdevVfb, UnsupportedFormatIsReportedWithTheDevicesFormat) {
  ASSERT_FALSE(vfb_fb().empty()) << "no vfb framebuffer";
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = vfb_fb()}, request_for(640, 480));
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.error().message.find("8 bpp"), std::string::npos) << display.error().message;
  EXPECT_NE(display.error().message.find("XRGB8888"), std::string::npos) << display.error().message;
}

TEST(FbdevVfb, TooSmallModeListsWhatTheDeviceOffers) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = bochs_fb()}, request_for(2560, 1024));
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.error().message.find("1600x600"), std::string::npos) << display.error().message;
  EXPECT_NE(display.error().message.find("modes the device lists"), std::string::npos)
      << display.error().message;
}

TEST(FbdevVfb, ModeSetPanDoubleBufferingAndTimerVsync) {
  VisibleFramebuffer visible(vfb_fb());
  const fb_var_screeninfo before = visible.var();
  {
    Result<std::unique_ptr<platform::DisplayBackend>> display =
        platform::open_fbdev_display({.device = vfb_fb(), .set_mode = true}, request_for(800, 600));
    ASSERT_TRUE(display.ok()) << display.error().message;
    const platform::DisplayInfo& info = (*display)->info();
    std::cout << notes(info) << "\n";
    EXPECT_EQ(info.width, 800);
    EXPECT_EQ(info.format, PixelFormat::kRgba8888);  // vfb's 32 bpp layout is XBGR8888: R, G, B, X bytes
    EXPECT_TRUE(has_note(info, "XBGR8888")) << notes(info);
    EXPECT_EQ(info.buffering, Buffering::kPanDouble);
    EXPECT_EQ(info.vsync, VsyncSource::kTimerPacer);
    EXPECT_TRUE(has_note(info, "FBIO_WAITFORVSYNC is not supported")) << notes(info);
    ASSERT_TRUE(visible.ok());
    uint32_t last_offset = visible.var().yoffset;
    uint64_t last_refresh = 0;
    for (int frame = 0; frame < 4; ++frame) {
      raster::ColorBuffer card = test_card(800, 600, 100 + frame);
      platform::blit(card.view(), (*display)->back_buffer(), 0, 0);
      Result<platform::PresentResult> shown = (*display)->present();
      ASSERT_TRUE(shown.ok()) << shown.error().message;
      EXPECT_NE(visible.var().yoffset, last_offset) << "frame " << frame << " was not panned to";
      last_offset = visible.var().yoffset;
      EXPECT_EQ(visible.differing_rows(card, info.format), 0) << "frame " << frame;
      if (frame > 0) {
        EXPECT_GT(shown->refresh_index, last_refresh);
      }
      last_refresh = shown->refresh_index;
    }
  }
  // Destroying the display put the original mode back.
  const fb_var_screeninfo after = visible.var();
  EXPECT_EQ(after.xres, before.xres);
  EXPECT_EQ(after.yres, before.yres);
  EXPECT_EQ(after.bits_per_pixel, before.bits_per_pixel);
}

TEST(FbdevVfb, Rgb565Conversion) {
  DisplayRequest request = request_for(640, 480);
  request.format = PixelFormat::kRgb565;
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = vfb_fb(), .set_mode = true}, request);
  ASSERT_TRUE(display.ok()) << display.error().message;
  EXPECT_EQ((*display)->info().format, PixelFormat::kRgb565);
  EXPECT_TRUE(has_note((*display)->info(), "BGR565")) << notes((*display)->info());
  EXPECT_EQ((*display)->info().buffering, Buffering::kPanDouble);
  raster::ColorBuffer card = test_card(640, 480, 565);
  platform::blit(card.view(), (*display)->back_buffer(), 0, 0);
  ASSERT_TRUE((*display)->present().ok());
  VisibleFramebuffer visible(vfb_fb());
  EXPECT_EQ(visible.var().bits_per_pixel, 16u);
  EXPECT_EQ(visible.differing_rows(card, PixelFormat::kRgb565), 0);
}

TEST(FbdevVfb, SingleBufferCopy) {
  Result<std::unique_ptr<platform::DisplayBackend>> display = platform::open_fbdev_display(
      {.device = vfb_fb(), .set_mode = true, .pan = platform::FbdevOptions::Pan::kOff},
      request_for(640, 480));
  ASSERT_TRUE(display.ok()) << display.error().message;
  EXPECT_EQ((*display)->info().buffering, Buffering::kSingleCopy);
  const PixelFormat format = (*display)->info().format;
  VisibleFramebuffer visible(vfb_fb());
  for (int frame = 0; frame < 2; ++frame) {
    raster::ColorBuffer card = test_card(640, 480, 7 + frame);
    platform::blit(card.view(), (*display)->back_buffer(), 0, 0);
    EXPECT_GT(visible.differing_rows(card, format), 0) << "drawn off-screen until present";
    ASSERT_TRUE((*display)->present().ok());
    EXPECT_EQ(visible.var().yoffset, 0u);
    EXPECT_EQ(visible.differing_rows(card, format), 0);
  }
}

TEST(FbdevVfb, FrameSequentialSyncCodeOnScreen) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_fbdev_display({.device = vfb_fb(), .set_mode = true}, request_for(800, 600, 120.0));
  ASSERT_TRUE(display.ok()) << display.error().message;
  auto presenter = hmd::make_frame_sequential_presenter(**display, 800, 600, {.sync_code = true});
  const PixelFormat format = (*display)->info().format;
  raster::ColorBuffer left = eye_image(800, 600, hmd::Eye::kLeft);
  raster::ColorBuffer right = eye_image(800, 600, hmd::Eye::kRight);
  VisibleFramebuffer visible(vfb_fb());
  std::vector<hmd::Eye> on_screen;
  for (int frame = 0; frame < 6; ++frame) {
    const hmd::Eye eye = presenter->next_eyes()[0];
    const hmd::EyeImage image{eye, eye == hmd::Eye::kLeft ? left.view() : right.view()};
    ASSERT_TRUE(presenter->present({&image, 1}).ok());
    const std::optional<hmd::Eye> code = hmd::read_sync_code(visible.view(800, 600, format));
    ASSERT_TRUE(code.has_value()) << "frame " << frame << ": no sync code on screen";
    on_screen.push_back(*code);
    EXPECT_EQ(visible.differing_rows(frame_sequential_frame(800, 600, eye), format), 0);
  }
  using hmd::Eye;
  EXPECT_EQ(on_screen,
            (std::vector<Eye>{Eye::kLeft, Eye::kRight, Eye::kLeft, Eye::kRight, Eye::kLeft, Eye::kRight}));
  EXPECT_EQ(presenter->stats().parity_slips, 0u);
}

// -------------------------------------------------------------------------------------- KMS

/// Timings for the modes bochs does not list: 1280x480 is the V8's side-by-side scan-out
/// (640x480@60 DMT doubled), 1600x600 the same for 800x600@60 DMT.
DisplayRequest kms_request(int width, int height) {
  DisplayRequest request = request_for(width, height, 60.0);
  if (width == 1280 && height == 480) {
    request.timing =
        platform::parse_modeline("50.35 1280 1312 1504 1600 480 490 492 525 -hsync -vsync").value();
  } else if (width == 1600 && height == 600) {
    request.timing =
        platform::parse_modeline("80.0 1600 1680 1936 2112 600 601 605 628 +hsync +vsync").value();
  } else if (width == 800 && height == 600) {
    request.timing = platform::parse_modeline("40.0 800 840 968 1056 600 601 605 628 +hsync +vsync").value();
  } else if (width == 640 && height == 480) {
    request.timing = platform::parse_modeline("25.175 640 656 752 800 480 490 492 525 -hsync -vsync").value();
  }
  return request;
}

TEST(KmsBochs, SetsEachModeAndScansOutTheFrame) {
  const CrtcState console = crtc_state();
  for (const ModeCase& mode : kms_mode_cases()) {
    SCOPED_TRACE(kms_mode_dump(mode.width, mode.height));
    Result<std::unique_ptr<platform::DisplayBackend>> display =
        platform::open_kms_display({}, kms_request(mode.width, mode.height));
    ASSERT_TRUE(display.ok()) << display.error().message;
    const platform::DisplayInfo& info = (*display)->info();
    std::cout << notes(info) << "\n";
    EXPECT_EQ(info.width, mode.width);
    EXPECT_EQ(info.height, mode.height);
    EXPECT_EQ(info.buffering, Buffering::kPageFlip);
    raster::ColorBuffer card = test_card(mode.width, mode.height, mode.width + mode.height);
    platform::blit(card.view(), (*display)->back_buffer(), 0, 0);
    Result<platform::PresentResult> shown = (*display)->present();
    ASSERT_TRUE(shown.ok()) << shown.error().message;
    const CrtcState now = crtc_state();
    EXPECT_EQ(now.width, mode.width);
    EXPECT_EQ(now.height, mode.height);
    Status dumped = request_screendump(kms_mode_dump(mode.width, mode.height));
    ASSERT_TRUE(dumped.ok()) << dumped.error().message;
  }
  const CrtcState restored = crtc_state();
  EXPECT_EQ(restored.buffer_id, console.buffer_id) << "the console's framebuffer is back";
  EXPECT_EQ(restored.width, console.width);
  EXPECT_EQ(restored.height, console.height);
}

// bochs completes flips with events but has no vblank counter: the backend says so and paces with
// the timer; each present still waits for its flip event.
TEST(KmsBochs, PageFlipEventsAndTimerPacingWithoutVblank) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_kms_display({}, kms_request(640, 480));
  ASSERT_TRUE(display.ok()) << display.error().message;
  const platform::DisplayInfo& info = (*display)->info();
  EXPECT_EQ(info.vsync, VsyncSource::kTimerPacer) << notes(info);
  EXPECT_TRUE(has_note(info, "no vblank counter on bochs-drm")) << notes(info);
  uint64_t last = 0;
  for (int frame = 0; frame < 8; ++frame) {
    raster::ColorBuffer card = test_card(640, 480, frame);
    platform::blit(card.view(), (*display)->back_buffer(), 0, 0);
    Result<platform::PresentResult> shown = (*display)->present();
    ASSERT_TRUE(shown.ok()) << shown.error().message;
    if (frame > 0) {
      EXPECT_GT(shown->refresh_index, last);
    }
    last = shown->refresh_index;
  }
}

TEST(KmsBochs, UnlistedModeWithoutTimingListsTheConnectorsModes) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_kms_display({}, request_for(1234, 567));
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.error().message.find("1234x567"), std::string::npos) << display.error().message;
  EXPECT_NE(display.error().message.find("640x480@60"), std::string::npos) << display.error().message;
}

TEST(KmsBochs, UnknownConnectorListsConnectors) {
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_kms_display({.connector = "HDMI-A-7"}, kms_request(640, 480));
  ASSERT_FALSE(display.ok());
  EXPECT_NE(display.error().message.find("Virtual-1"), std::string::npos) << display.error().message;
}

// The kernel restores the fbdev console's CRTC by itself when the last DRM client goes away, but
// it leaves the VT in graphics mode: only gazelight's signal handler puts KD_TEXT back.
TEST(KmsBochs, SigtermRestoresTheConsoleMode) {
  ASSERT_EQ(console_mode(), KD_TEXT);
  const CrtcState console = crtc_state();
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    Result<std::unique_ptr<platform::DisplayBackend>> display =
        platform::open_kms_display({}, kms_request(800, 600));
    if (!display.ok() || !(*display)->present().ok()) _exit(3);
    const char byte = 1;
    if (write(ready[1], &byte, 1) != 1) _exit(4);
    for (;;) pause();
  }
  close(ready[1]);
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1) << "the child did not set its mode";
  close(ready[0]);
  EXPECT_EQ(crtc_state().width, 800) << "the child's mode is on screen";
  EXPECT_EQ(console_mode(), KD_GRAPHICS) << "the child switched the VT to graphics";
  kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
  const CrtcState after = crtc_state();
  EXPECT_EQ(after.width, console.width);
  EXPECT_EQ(after.height, console.height);
  EXPECT_EQ(after.buffer_id, console.buffer_id);
  EXPECT_EQ(console_mode(), KD_TEXT) << "the signal handler restored the VT's text mode";
}

// ------------------------------------------------------------------------- presenters on KMS

TEST(PresentersKms, SideBySideV8) {
  const hmd::HmdProfile v8 = hmd::find_profile("v8").value();
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_display("kms", hmd::display_request(v8));
  ASSERT_TRUE(display.ok()) << display.error().message;
  EXPECT_TRUE(has_note((*display)->info(), "custom mode")) << notes((*display)->info());
  Result<std::unique_ptr<hmd::Presenter>> presenter = hmd::make_presenter(v8, **display);
  ASSERT_TRUE(presenter.ok()) << presenter.error().message;
  raster::ColorBuffer left = eye_image(640, 480, hmd::Eye::kLeft);
  raster::ColorBuffer right = eye_image(640, 480, hmd::Eye::kRight);
  const hmd::EyeImage images[] = {{hmd::Eye::kLeft, left.view()}, {hmd::Eye::kRight, right.view()}};
  ASSERT_TRUE((*presenter)->present(images).ok());
  Status dumped = request_screendump("kms-sbs-v8");
  ASSERT_TRUE(dumped.ok()) << dumped.error().message;
}

TEST(PresentersKms, FrameSequential5dtWithSyncCode) {
  const hmd::HmdProfile profile = hmd::find_profile("5dt-800").value();
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_display("kms", hmd::display_request(profile));
  ASSERT_TRUE(display.ok()) << display.error().message;
  std::cout << notes((*display)->info()) << "\n";
  run_frame_sequential(**display, "kms", false);
}

// -------------------------------------------------------------- two heads: one card per eye

// hil.py adds a second bochs card (QEMU -device bochs-display,id=eye2): card1, dumped by its id.
// Each eye goes to its own card, both flipped per frame; swapping the eyes in the next frame
// changes both scan-outs.
TEST(KmsTwoHeads, SideBySideV8OneCardPerEye) {
  const CrtcState console0 = crtc_state("/dev/dri/card0");
  const CrtcState console1 = crtc_state("/dev/dri/card1");
  const hmd::HmdProfile v8 = hmd::find_profile("v8").value();
  {
    Result<std::unique_ptr<platform::DisplayBackend>> display =
        platform::open_display("kms:/dev/dri/card0+/dev/dri/card1", hmd::display_request(v8));
    ASSERT_TRUE(display.ok()) << display.error().message;
    const platform::DisplayInfo& info = (*display)->info();
    std::cout << notes(info) << "\n";
    EXPECT_EQ((*display)->head_count(), 2);
    EXPECT_EQ(info.width, 1280);
    EXPECT_EQ(info.height, 480);
    EXPECT_TRUE(has_note(info, "two heads")) << notes(info);
    Result<std::unique_ptr<hmd::Presenter>> presenter = hmd::make_presenter(v8, **display);
    ASSERT_TRUE(presenter.ok()) << presenter.error().message;
    raster::ColorBuffer left = eye_image(640, 480, hmd::Eye::kLeft);
    raster::ColorBuffer right = eye_image(640, 480, hmd::Eye::kRight);
    for (int frame = 0; frame < 2; ++frame) {
      const bool swapped = frame == 1;
      const hmd::EyeImage images[] = {{hmd::Eye::kLeft, swapped ? right.view() : left.view()},
                                      {hmd::Eye::kRight, swapped ? left.view() : right.view()}};
      Status shown = (*presenter)->present(images);
      ASSERT_TRUE(shown.ok()) << shown.error().message;
      for (const char* card : {"/dev/dri/card0", "/dev/dri/card1"}) {
        const CrtcState now = crtc_state(card);
        EXPECT_EQ(now.width, 640) << card;
        EXPECT_EQ(now.height, 480) << card;
      }
      const std::string prefix = "kms-2head-" + std::to_string(frame);
      Status dumped = request_screendump(prefix + "-left");
      ASSERT_TRUE(dumped.ok()) << dumped.error().message;
      dumped = request_screendump(prefix + "-right", "eye2");
      ASSERT_TRUE(dumped.ok()) << dumped.error().message;
    }
    EXPECT_EQ((*presenter)->stats().frames_presented, 2u);
  }
  const CrtcState after0 = crtc_state("/dev/dri/card0");
  const CrtcState after1 = crtc_state("/dev/dri/card1");
  EXPECT_EQ(after0.buffer_id, console0.buffer_id);
  EXPECT_EQ(after0.width, console0.width);
  // card1 has no console: the kernel puts its fbdev emulation's mode back when the last client
  // closes (seen: 1280x800 after the pair restored the CRTC as it found it, off).
  EXPECT_TRUE(after1.buffer_id == console1.buffer_id || after1.width != 640)
      << "card1 still shows " << after1.width << "x" << after1.height;
}

TEST(KmsTwoHeads, FailingRightHeadIsNamedAndLeavesTheLeftRestored) {
  const CrtcState console0 = crtc_state("/dev/dri/card0");
  Result<std::unique_ptr<platform::DisplayBackend>> display =
      platform::open_display("kms:/dev/dri/card0+/dev/dri/card1,connector=Virtual-1+HDMI-A-9",
                             hmd::display_request(hmd::find_profile("v8").value()));
  ASSERT_FALSE(display.ok());
  EXPECT_EQ(display.error().message.rfind("right eye: ", 0), 0u) << display.error().message;
  // DRM numbers connectors of a type across cards: card1's is Virtual-2.
  EXPECT_NE(display.error().message.find("no connector HDMI-A-9"), std::string::npos)
      << display.error().message;
  EXPECT_NE(display.error().message.find("Virtual-2"), std::string::npos) << display.error().message;
  EXPECT_EQ(crtc_state("/dev/dri/card0").buffer_id, console0.buffer_id);
}

}  // namespace
}  // namespace gazelight::hil
