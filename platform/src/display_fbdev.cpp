// fbdev backend: /dev/fbN with pan double-buffering where the driver allows it.
#include <fcntl.h>
#include <linux/fb.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "errno_message.hpp"
#include "gazelight/platform/display_backends.hpp"
#include "gazelight/platform/display_console.hpp"
#include "gazelight/platform/display_convert.hpp"
#include "gazelight/platform/display_pacer.hpp"
#include "gazelight/platform/display_restore.hpp"

namespace gazelight::platform {
namespace {

std::string read_first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

/// "/dev/fb0 (bochs-drmfb), /dev/fb1 (Virtual FB)" from sysfs, for errors about a missing device.
std::string list_framebuffers() {
  std::string list;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/sys/class/graphics", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fb", 0) != 0) continue;
    if (!list.empty()) list += ", ";
    list += "/dev/" + name + " (" + read_first_line(entry.path().string() + "/name") + ")";
  }
  return list.empty() ? "none (no fbdev driver loaded)" : list;
}

/// The modes /sys/class/graphics/fbN/modes lists ("U:1280x800p-0, ...").
std::string list_modes(const std::string& device) {
  const std::string name = std::filesystem::path(device).filename().string();
  std::ifstream in("/sys/class/graphics/" + name + "/modes");
  std::string line;
  std::string list;
  while (std::getline(in, line)) {
    if (!list.empty()) list += ", ";
    list += line;
  }
  return list.empty() ? "none listed" : list;
}

/// A device pixel layout gazelight can write: a raster format, and whether red and blue sit in
/// each other's place (vfb's BGR565), which present() then swaps while copying.
struct DeviceFormat {
  raster::PixelFormat format;
  bool swap_red_blue = false;
};

std::optional<DeviceFormat> format_of(const fb_var_screeninfo& var) {
  const auto is = [&](uint32_t bpp, uint32_t r, uint32_t rl, uint32_t g, uint32_t gl, uint32_t b,
                      uint32_t bl) {
    return var.bits_per_pixel == bpp && var.red.offset == r && var.red.length == rl &&
           var.green.offset == g && var.green.length == gl && var.blue.offset == b && var.blue.length == bl;
  };
  if (is(32, 16, 8, 8, 8, 0, 8)) return DeviceFormat{raster::PixelFormat::kXrgb8888};
  // XBGR8888 is R, G, B, X in memory: RGBA8888's byte order with the alpha byte unused.
  if (is(32, 0, 8, 8, 8, 16, 8)) return DeviceFormat{raster::PixelFormat::kRgba8888};
  if (is(16, 11, 5, 5, 6, 0, 5)) return DeviceFormat{raster::PixelFormat::kRgb565};
  if (is(16, 0, 5, 5, 6, 11, 5)) return DeviceFormat{raster::PixelFormat::kRgb565, true};
  return std::nullopt;
}

/// Copies RGB565 rows into BGR565 memory.
void copy_swapping_565(const raster::ColorView& src, const raster::ColorView& dst) {
  for (int y = 0; y < src.height && y < dst.height; ++y) {
    const uint8_t* in = src.row(y);
    uint8_t* out = dst.row(y);
    for (int x = 0; x < src.width && x < dst.width; ++x, in += 2, out += 2) {
      const auto v = static_cast<uint16_t>(in[0] | in[1] << 8);
      const auto swapped = static_cast<uint16_t>((v & 0x1F) << 11 | (v & 0x07E0) | v >> 11);
      out[0] = static_cast<uint8_t>(swapped & 0xFF);
      out[1] = static_cast<uint8_t>(swapped >> 8);
    }
  }
}

std::string format_text(const fb_var_screeninfo& var) {
  char text[128];
  std::snprintf(text, sizeof text, "%u bpp, red %u/%u green %u/%u blue %u/%u (offset/length)",
                var.bits_per_pixel, var.red.offset, var.red.length, var.green.offset, var.green.length,
                var.blue.offset, var.blue.length);
  return text;
}

double refresh_of(const fb_var_screeninfo& var) {
  const double htotal = var.xres + var.left_margin + var.right_margin + var.hsync_len;
  const double vtotal = var.yres + var.upper_margin + var.lower_margin + var.vsync_len;
  if (var.pixclock == 0 || htotal <= 0 || vtotal <= 0) return 0.0;
  return 1e12 / var.pixclock / (htotal * vtotal);
}

class FbdevDisplay final : public DisplayBackend {
 public:
  ~FbdevDisplay() override {
    unregister_restore(restore_slot_);
    if (mapped_ != nullptr) munmap(mapped_, mapped_size_);
    if (fd_ >= 0) {
      // The original mode, with yoffset 0: the console's view comes back.
      ioctl(fd_, FBIOPUT_VSCREENINFO, &original_);
      close(fd_);
    }
  }

  Status open_device(const FbdevOptions& options, const DisplayRequest& request) {
    device_ = options.device;
    info_.backend = "fbdev";
    info_.device = device_;
    fd_ = open(device_.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) {
      const int error = errno;
      if (error == EACCES || error == EPERM) {
        return Error{"cannot open " + device_ + ": " + std::strerror(error) +
                     " (add the user to group 'video', see docs/hmd-setup.md)"};
      }
      return Error{"cannot open " + device_ + ": " + std::strerror(error) +
                   "; framebuffers present: " + list_framebuffers()};
    }
    fb_fix_screeninfo fix{};
    if (ioctl(fd_, FBIOGET_FSCREENINFO, &fix) != 0 || ioctl(fd_, FBIOGET_VSCREENINFO, &original_) != 0) {
      const std::string why = errno_message();
      close(fd_);
      fd_ = -1;
      return Error{device_ + " is not a framebuffer device (FBIOGET_*SCREENINFO: " + why + ")"};
    }
    info_.driver = std::string(fix.id, strnlen(fix.id, sizeof fix.id));
    original_.xoffset = 0;
    original_.yoffset = 0;
    original_.activate = FB_ACTIVATE_NOW;
    restore_slot_ = register_restore(RestoreKind::kFbdevMode, fd_, &original_);
    install_display_signal_handlers();

    fb_var_screeninfo var = original_;
    if (options.set_mode) {
      if (Status s = set_mode(var, request); !s) return s;
      ioctl(fd_, FBIOGET_FSCREENINFO, &fix);  // the line length follows the mode
    }
    const std::optional<DeviceFormat> format = format_of(var);
    if (!format) {
      return Error{device_ + " (" + info_.driver + ") has pixel format " + format_text(var) +
                   "; gazelight drives XRGB8888, XBGR8888 (32 bpp), RGB565 and BGR565 (16 bpp)"};
    }
    if (static_cast<int>(var.xres) < request.width || static_cast<int>(var.yres) < request.height) {
      return Error{
          mode_text(var) + " on " + device_ + " (" + info_.driver + ") is smaller than the " +
          std::to_string(request.width) + "x" + std::to_string(request.height) +
          " the HMD needs; modes the device lists: " + list_modes(device_) +
          ". Set the mode at boot (video=CONNECTOR:WxH@R), try fbdev:DEV,set-mode, or use --display kms"};
    }
    if (static_cast<int>(var.xres) != request.width || static_cast<int>(var.yres) != request.height) {
      info_.notes.push_back(mode_text(var) + " is larger than the " + std::to_string(request.width) + "x" +
                            std::to_string(request.height) + " requested: the frame sits at the top left");
    }
    info_.width = static_cast<int>(var.xres);
    info_.height = static_cast<int>(var.yres);
    info_.format = format->format;
    swap_red_blue_ = format->swap_red_blue;
    if (swap_red_blue_)
      info_.notes.push_back("device order is BGR565: frames are drawn as rgb565 and swapped at present");
    if (format->format == raster::PixelFormat::kRgba8888) {
      info_.notes.push_back("device order is XBGR8888 (bytes R, G, B, X): frames are drawn as rgba8888");
    }
    info_.refresh_hz = refresh_of(var) > 0.0 ? refresh_of(var) : request.refresh_hz;
    line_length_ = static_cast<int>(fix.line_length);

    const bool drm_emulation =
        info_.driver.size() >= 5 && info_.driver.compare(info_.driver.size() - 5, 5, "drmfb") == 0;
    if (options.pan == FbdevOptions::Pan::kForce ||
        (options.pan == FbdevOptions::Pan::kAuto && !drm_emulation)) {
      try_double_buffer(var, fix);
    } else if (options.pan == FbdevOptions::Pan::kAuto) {
      info_.notes.push_back(
          "no pan double-buffering on DRM's fbdev emulation: its shadow buffer is not flushed to the screen "
          "below the first frame (fbdev:DEV,pan forces it; --display kms page-flips)");
    }
    if (!double_buffered_) var.yoffset = 0;
    smem_len_ = fix.smem_len;
    const size_t needed = static_cast<size_t>(line_length_) * var.yres * (double_buffered_ ? 2 : 1);
    if (needed > smem_len_)
      return Error{device_ + ": video memory (" + std::to_string(smem_len_) +
                   " bytes) is smaller than one frame"};
    mapped_size_ = smem_len_;
    void* memory = mmap(nullptr, mapped_size_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
    if (memory == MAP_FAILED) {
      mapped_ = nullptr;
      return Error{"mmap of " + device_ + " failed: " + errno_message()};
    }
    mapped_ = static_cast<uint8_t*>(memory);
    info_.buffering = double_buffered_ ? Buffering::kPanDouble : Buffering::kSingleCopy;
    if (!double_buffered_ || swap_red_blue_)
      shadow_ = raster::ColorBuffer(info_.width, info_.height, info_.format);
    std::memset(mapped_, 0, needed);
    console_.emplace();
    info_.notes.push_back(console_->note());
    probe_vsync(request.refresh_hz);
    return {};
  }

  const DisplayInfo& info() const override { return info_; }

  raster::ColorView back_buffer() override {
    if (!double_buffered_ || swap_red_blue_) return shadow_.view();
    return half(back_half_);
  }

  Result<PresentResult> present() override { return present_at_parity(-1); }

  Result<PresentResult> present_at_parity(int parity) override {
    PresentResult result;
    if (pacer_) {
      const PacerTick tick = pacer_->wait(parity);
      result = {tick.index, tick.deadline_ns};
    } else {
      uint32_t screen = 0;
      if (ioctl(fd_, FBIO_WAITFORVSYNC, &screen) != 0)
        return Error{device_ + ": FBIO_WAITFORVSYNC: " + errno_message()};
      result = {presents_, monotonic_ns()};
    }
    if (swap_red_blue_) copy_swapping_565(shadow_.view(), half(double_buffered_ ? back_half_ : 0));
    if (double_buffered_) {
      fb_var_screeninfo var = current_;
      var.yoffset = static_cast<uint32_t>(back_half_ * info_.height);
      if (ioctl(fd_, FBIOPAN_DISPLAY, &var) != 0)
        return Error{device_ + ": FBIOPAN_DISPLAY: " + errno_message()};
      back_half_ ^= 1;
    } else if (!swap_red_blue_) {
      blit(shadow_.view(), half(0), 0, 0);
    }
    ++presents_;
    return result;
  }

 private:
  static std::string mode_text(const fb_var_screeninfo& var) {
    return "mode " + std::to_string(var.xres) + "x" + std::to_string(var.yres);
  }

  raster::ColorView half(int index) const {
    raster::ColorView view;
    view.pixels = mapped_ + static_cast<ptrdiff_t>(index) * info_.height * line_length_;
    view.width = info_.width;
    view.height = info_.height;
    view.stride_bytes = line_length_;
    view.format = info_.format;
    return view;
  }

  Status set_mode(fb_var_screeninfo& var, const DisplayRequest& request) {
    fb_var_screeninfo wanted = var;
    wanted.xres = wanted.xres_virtual = static_cast<uint32_t>(request.width);
    wanted.yres = wanted.yres_virtual = static_cast<uint32_t>(request.height);
    wanted.xoffset = wanted.yoffset = 0;
    const std::optional<DeviceFormat> current = format_of(var);
    const raster::PixelFormat format =
        request.format.value_or(current ? current->format : raster::PixelFormat::kXrgb8888);
    wanted.bits_per_pixel = format == raster::PixelFormat::kRgb565 ? 16 : 32;
    if (format == raster::PixelFormat::kRgb565) {
      wanted.red = {11, 5, 0};
      wanted.green = {5, 6, 0};
      wanted.blue = {0, 5, 0};
      wanted.transp = {0, 0, 0};
    } else {
      wanted.red = {16, 8, 0};
      wanted.green = {8, 8, 0};
      wanted.blue = {0, 8, 0};
      wanted.transp = {0, 0, 0};
    }
    if (request.timing && request.timing->hdisplay == request.width &&
        request.timing->vdisplay == request.height) {
      const DisplayTiming& t = *request.timing;
      wanted.pixclock = static_cast<uint32_t>(1e9 / t.pixel_clock_khz);  // picoseconds
      wanted.left_margin = static_cast<uint32_t>(t.htotal - t.hsync_end);
      wanted.right_margin = static_cast<uint32_t>(t.hsync_start - t.hdisplay);
      wanted.hsync_len = static_cast<uint32_t>(t.hsync_end - t.hsync_start);
      wanted.upper_margin = static_cast<uint32_t>(t.vtotal - t.vsync_end);
      wanted.lower_margin = static_cast<uint32_t>(t.vsync_start - t.vdisplay);
      wanted.vsync_len = static_cast<uint32_t>(t.vsync_end - t.vsync_start);
      wanted.sync =
          (t.hsync_positive ? FB_SYNC_HOR_HIGH_ACT : 0u) | (t.vsync_positive ? FB_SYNC_VERT_HIGH_ACT : 0u);
    }
    wanted.activate = FB_ACTIVATE_NOW;
    if (ioctl(fd_, FBIOPUT_VSCREENINFO, &wanted) != 0 || ioctl(fd_, FBIOGET_VSCREENINFO, &var) != 0) {
      return Error{device_ + " (" + info_.driver + ") refused mode " + std::to_string(request.width) + "x" +
                   std::to_string(request.height) + " " + std::to_string(wanted.bits_per_pixel) +
                   " bpp: " + errno_message() + "; current mode " + std::to_string(original_.xres) + "x" +
                   std::to_string(original_.yres) + ", modes listed: " + list_modes(device_)};
    }
    if (var.xres != wanted.xres || var.yres != wanted.yres || var.bits_per_pixel != wanted.bits_per_pixel) {
      return Error{device_ + " (" + info_.driver + ") gave " + mode_text(var) + " " +
                   std::to_string(var.bits_per_pixel) + " bpp for the " + std::to_string(request.width) +
                   "x" + std::to_string(request.height) + " requested; modes listed: " + list_modes(device_)};
    }
    info_.notes.push_back("mode set with FBIOPUT_VSCREENINFO");
    return {};
  }

  /// Asks for a double-height virtual buffer and checks that panning to its lower half works.
  void try_double_buffer(fb_var_screeninfo& var, fb_fix_screeninfo& fix) {
    const uint32_t rows = var.yres * 2;
    if (static_cast<size_t>(fix.line_length) * rows > fix.smem_len) {
      info_.notes.push_back("no pan double-buffering: video memory holds one frame (" +
                            std::to_string(fix.smem_len) + " bytes)");
      return;
    }
    if (var.yres_virtual < rows) {
      fb_var_screeninfo wanted = var;
      wanted.yres_virtual = rows;
      wanted.xoffset = wanted.yoffset = 0;
      wanted.activate = FB_ACTIVATE_NOW;
      if (ioctl(fd_, FBIOPUT_VSCREENINFO, &wanted) != 0 || ioctl(fd_, FBIOGET_VSCREENINFO, &var) != 0 ||
          var.yres_virtual < rows) {
        info_.notes.push_back("no pan double-buffering: the driver keeps yres_virtual at " +
                              std::to_string(var.yres_virtual) + " (" + errno_message() + ")");
        ioctl(fd_, FBIOGET_VSCREENINFO, &var);
        return;
      }
      ioctl(fd_, FBIOGET_FSCREENINFO, &fix);
    }
    fb_var_screeninfo pan = var;
    pan.yoffset = var.yres;
    if (ioctl(fd_, FBIOPAN_DISPLAY, &pan) != 0) {
      info_.notes.push_back("no pan double-buffering: FBIOPAN_DISPLAY failed (" + errno_message() + ")");
      return;
    }
    pan.yoffset = 0;
    ioctl(fd_, FBIOPAN_DISPLAY, &pan);
    current_ = var;
    current_.yoffset = 0;
    double_buffered_ = true;
    back_half_ = 1;
  }

  /// FBIO_WAITFORVSYNC is trusted only when three successive calls each block for a refresh-like
  /// time (>= 2 ms, i.e. below 500 Hz); drivers that return at once get the timer pacer.
  void probe_vsync(double refresh_hz) {
    uint32_t screen = 0;
    if (ioctl(fd_, FBIO_WAITFORVSYNC, &screen) != 0) {
      use_pacer(refresh_hz, "FBIO_WAITFORVSYNC is not supported (" + errno_message() + ")");
      return;
    }
    uint64_t shortest = UINT64_MAX;
    for (int i = 0; i < 3; ++i) {
      const uint64_t before = monotonic_ns();
      ioctl(fd_, FBIO_WAITFORVSYNC, &screen);
      shortest = std::min(shortest, monotonic_ns() - before);
    }
    if (shortest < 2000000) {
      char text[64];
      std::snprintf(text, sizeof text, "%.3f ms", static_cast<double>(shortest) / 1e6);
      use_pacer(refresh_hz, std::string("FBIO_WAITFORVSYNC returns without waiting (") + text + ")");
      return;
    }
    info_.vsync = VsyncSource::kWaitForVsync;
  }

  void use_pacer(double refresh_hz, const std::string& reason) {
    pacer_.emplace(refresh_hz);
    info_.vsync = VsyncSource::kTimerPacer;
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.2f Hz", refresh_hz);
    info_.notes.push_back(reason + ": pacing with CLOCK_MONOTONIC at " + rate);
  }

  std::string device_;
  DisplayInfo info_;
  int fd_ = -1;
  fb_var_screeninfo original_{};
  fb_var_screeninfo current_{};
  int restore_slot_ = -1;
  uint8_t* mapped_ = nullptr;
  size_t mapped_size_ = 0;
  uint32_t smem_len_ = 0;
  int line_length_ = 0;
  bool double_buffered_ = false;
  bool swap_red_blue_ = false;
  int back_half_ = 0;
  raster::ColorBuffer shadow_;
  std::optional<RefreshPacer> pacer_;
  std::optional<ConsoleGraphicsMode> console_;
  uint64_t presents_ = 0;
};

}  // namespace

Result<std::unique_ptr<DisplayBackend>> open_fbdev_display(const FbdevOptions& options,
                                                           const DisplayRequest& request) {
  auto display = std::make_unique<FbdevDisplay>();
  if (Status s = display->open_device(options, request); !s) return s.error();
  return std::unique_ptr<DisplayBackend>(std::move(display));
}

}  // namespace gazelight::platform
