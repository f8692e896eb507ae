// The concrete display backends behind open_display(), for callers that want their options
// directly (tests, tools).
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "gazelight/platform/display.hpp"
#include "gazelight/platform/v4l2_output.hpp"

namespace gazelight::platform {

struct FbdevOptions {
  std::string device = "/dev/fb0";
  /// Ask the driver for the requested size, format and timing with FBIOPUT_VSCREENINFO. Off by
  /// default: DRM's fbdev emulation accepts smaller modes without changing the scan-out.
  bool set_mode = false;
  /// Pan double-buffering: kAuto pans where the driver allows it, except on DRM's fbdev
  /// emulation ("...drmfb"), whose shadow buffer was seen (QEMU screendumps, Debian's 6.1 kernel,
  /// bochs) not to reach the screen when panned to the lower half; kForce pans wherever the
  /// ioctls succeed; kOff always copies into a single buffer.
  enum class Pan : uint8_t { kAuto, kForce, kOff };
  Pan pan = Pan::kAuto;
};
Result<std::unique_ptr<DisplayBackend>> open_fbdev_display(const FbdevOptions& options,
                                                           const DisplayRequest& request);

struct KmsOptions {
  std::string device = "/dev/dri/card0";
  /// Connector name as DRM spells it ("HDMI-A-1", "Virtual-1"); the first connected when empty.
  std::string connector;
};
Result<std::unique_ptr<DisplayBackend>> open_kms_display(const KmsOptions& options,
                                                         const DisplayRequest& request);
/// Two KMS outputs, one per eye (left, right), as one display with two heads (see
/// DisplayBackend::head_count()). `request` is the side-by-side scan-out (2W×H, its timing the
/// per-eye timing doubled horizontally, as hmd::display_request() makes it): each head gets W×H
/// and the per-eye timing. The two may be outputs of one card (the same device) or of two cards.
/// present() queues both page flips before waiting for either, so both show the same frame;
/// a head that fails is named in the error.
Result<std::unique_ptr<DisplayBackend>> open_kms_pair(const KmsOptions& left, const KmsOptions& right,
                                                      const DisplayRequest& request);

struct PngSinkOptions {
  std::string directory;
  /// Write frames 0, N, 2N, ... (1 writes every frame).
  int every = 1;
};
/// Writes presented frames as DIR/frame-NNNNNN.png (RGBA); the directory is created.
Result<std::unique_ptr<DisplayBackend>> open_png_sink(const PngSinkOptions& options,
                                                      const DisplayRequest& request);

/// A `--display` spec (open_display()) checked and split into its backend's options; nothing is
/// opened or created. Errors are open_display()'s for a malformed spec.
struct DisplaySpec {
  enum class Kind : uint8_t { kPng, kFbdev, kKms, kKmsPair, kV4l2Out };
  Kind kind = Kind::kPng;
  PngSinkOptions png;
  FbdevOptions fbdev;
  /// kKms, and the left head of kKmsPair.
  KmsOptions kms;
  /// The right head of kKmsPair.
  KmsOptions kms_right;
  V4l2OutputOptions v4l2out;
};
Result<DisplaySpec> parse_display_spec(std::string_view spec);

}  // namespace gazelight::platform
