// Display backends: where finished frames go (fbdev, DRM/KMS, a PNG directory).
//
// A backend owns the scan-out memory. The caller draws (or converts) into back_buffer(), then
// present() puts it on screen at a refresh and reports which refresh that was. Every backend
// restores what it changed (video mode, console mode) when destroyed, and — through
// display_restore.hpp — when the process is stopped by SIGINT or SIGTERM.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::platform {

/// A video mode's timings, as a modeline (DRM's drm_mode_modeinfo fields; the DMT values are in
/// Linux's drivers/gpu/drm/drm_edid.c).
struct DisplayTiming {
  int pixel_clock_khz = 0;
  int hdisplay = 0;
  int hsync_start = 0;
  int hsync_end = 0;
  int htotal = 0;
  int vdisplay = 0;
  int vsync_start = 0;
  int vsync_end = 0;
  int vtotal = 0;
  bool hsync_positive = false;
  bool vsync_positive = false;

  /// Refresh rate the timing produces: pixel clock / (htotal × vtotal).
  double refresh_hz() const;
  /// True when the values are ordered (display ≤ sync start < sync end ≤ total) and non-zero.
  bool valid() const;
  /// "25.175 640 656 752 800 480 490 492 525 -hsync -vsync" (xrandr's modeline order, MHz first).
  std::string modeline() const;
  friend bool operator==(const DisplayTiming&, const DisplayTiming&) = default;
};

/// Parses a modeline "MHz hdisp hsyncstart hsyncend htotal vdisp vsyncstart vsyncend vtotal
/// [+-]hsync [+-]vsync" (the sync flags are optional and default to negative).
Result<DisplayTiming> parse_modeline(std::string_view text);

/// What the caller needs from a display.
struct DisplayRequest {
  /// Scan-out size in pixels (both eyes for side-by-side).
  int width = 0;
  int height = 0;
  /// Refresh rate wanted (also the timer pacer's rate when the device cannot report vsync).
  double refresh_hz = 60.0;
  /// Used as a custom mode when the device does not list one of this size.
  std::optional<DisplayTiming> timing;
  /// Pixel format wanted; the device's own format when unset.
  std::optional<raster::PixelFormat> format;
};

/// How frames reach the screen.
enum class Buffering : uint8_t {
  /// Two DRM framebuffers exchanged by page flips.
  kPageFlip,
  /// A double-height fbdev virtual buffer, panned between its halves.
  kPanDouble,
  /// One visible buffer; frames are drawn off-screen and copied in.
  kSingleCopy,
  /// No screen (PNG sink).
  kOffscreen,
};

/// What paces present().
enum class VsyncSource : uint8_t {
  /// DRM page-flip completion events that follow the real refresh.
  kFlipEvent,
  /// FBIO_WAITFORVSYNC, measured to really wait.
  kWaitForVsync,
  /// A CLOCK_MONOTONIC pacer at the requested refresh (the device has no usable vsync).
  kTimerPacer,
  /// Nothing: frames go out as fast as they are made (PNG sink).
  kNone,
};

std::string_view buffering_name(Buffering buffering);
std::string_view vsync_source_name(VsyncSource source);

/// What a backend opened, for logs and `--display` diagnostics.
struct DisplayInfo {
  /// "kms", "fbdev" or "png".
  std::string backend;
  /// Device node or output directory.
  std::string device;
  /// Driver name (fbdev fix.id, DRM driver name), connector for KMS.
  std::string driver;
  /// The mode on screen (may be larger than the request; the frame then sits at the top left).
  int width = 0;
  int height = 0;
  double refresh_hz = 0.0;
  raster::PixelFormat format = raster::PixelFormat::kXrgb8888;
  Buffering buffering = Buffering::kOffscreen;
  VsyncSource vsync = VsyncSource::kNone;
  /// Decisions worth telling the user ("FBIO_WAITFORVSYNC returned at once: timer pacer at 60 Hz").
  std::vector<std::string> notes;
};

/// One line per fact: backend, device, mode, format, buffering, vsync source, then the notes.
std::string describe(const DisplayInfo& info);

/// What one present() did.
struct PresentResult {
  /// Refresh at which the frame went on screen, counted from 0 at the first present(). It advances
  /// by exactly 1 per frame unless a refresh was missed: the hardware counter (flip event
  /// sequence) where it runs, otherwise the pacer's tick or the count of presents.
  uint64_t refresh_index = 0;
  /// CLOCK_MONOTONIC time of the refresh (flip event time or pacer tick), nanoseconds.
  uint64_t time_ns = 0;
};

class DisplayBackend {
 public:
  virtual ~DisplayBackend() = default;
  DisplayBackend() = default;
  DisplayBackend(const DisplayBackend&) = delete;
  DisplayBackend& operator=(const DisplayBackend&) = delete;

  virtual const DisplayInfo& info() const = 0;
  /// The buffer the next frame goes into: mode size, device format. It may alias scan-out
  /// memory that is not on screen; valid until the next present().
  virtual raster::ColorView back_buffer() = 0;
  /// Shows the back buffer at the next refresh and returns once it is on screen (or, for the
  /// pacer, at the tick). No heap allocation on success.
  virtual Result<PresentResult> present() = 0;
  /// As present(), for frame-sequential stereo: where the backend paces with its own timer it
  /// shows the frame at the next refresh whose index has `parity` (0 or 1), holding the previous
  /// frame one refresh longer when late. Backends paced by the hardware ignore it (a late frame
  /// then shows on the other parity, which the caller sees in refresh_index).
  virtual Result<PresentResult> present_at_parity(int parity) {
    (void)parity;
    return present();
  }
  /// A display with one scan-out per eye (two KMS outputs) has two heads: head 0 shows the left
  /// eye, head 1 the right, and present() puts both on screen for the same refresh. info() then
  /// describes the pair (width: both heads side by side) and back_buffer() is head 0's.
  virtual int head_count() const { return 1; }
  /// The back buffer of head 0 or 1, each of its own output's mode size; head 0 is back_buffer().
  virtual raster::ColorView head_back_buffer(int head) {
    (void)head;
    return back_buffer();
  }
};

/// Opens a display from a `--display` spec:
///   "kms[:/dev/dri/cardN][,connector=NAME]"
///   "kms:/dev/dri/cardN+/dev/dri/cardM" or "kms[:/dev/dri/cardN],connector=NAME+NAME"  (two heads,
///       one output per eye, left first: two cards, or two connectors of one card)
///   "fbdev[:/dev/fbN][,set-mode][,pan|,single-buffer]"  (set-mode: ask the driver for the
///       requested mode with FBIOPUT_VSCREENINFO, otherwise the current mode is used; pan and
///       single-buffer override the buffering choice, see FbdevOptions)
///   "png:DIR[,every=N]"
///   "v4l2out[:/dev/videoN][,output=N][,format=FOURCC]"  (V4L2 output, see v4l2_output.hpp)
/// Errors name the device and list what it offers.
Result<std::unique_ptr<DisplayBackend>> open_display(std::string_view spec, const DisplayRequest& request);

}  // namespace gazelight::platform
