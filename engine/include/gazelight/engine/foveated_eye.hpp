// Foveated rendering of one eye: the periphery at a fraction of the resolution, a central inset at
// full resolution, upsampled and blended across a seam of a few pixels.
//
// Per eye and frame: (1) the whole eye into a small target (eye size ÷ `periphery_divisor` per
// axis), with levels of detail chosen for the small image's pixels (its own selection and
// hysteresis); (2) the inset — the pixels within `inset_deg` / 2 of the view axis, horizontally and
// vertically — into the eye's own target with the same camera, projection, viewport and levels as a
// full render, scissored to the inset, so its pixels are exactly those of a full render (objects
// wholly outside the inset's cone are skipped; the lamp flare strengths of pass 1 are kept, as the
// inset's depth buffer does not see lamps outside it); (3) every pixel outside the inset from
// the small image (bilinear), and the `seam_px` pixels inside the inset's border blended linearly
// from the small image to the inset. Allocation-free after create().
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gazelight/core/result.hpp"
#include "gazelight/engine/frame_loop.hpp"
#include "gazelight/hmd/camera.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine {

struct FoveationSettings {
  /// Field of the inset, degrees, horizontally and vertically (centred on the view axis).
  float inset_deg = 20.0f;
  /// The periphery's resolution divisor per axis: 2 or 4.
  int periphery_divisor = 2;
  /// Width of the blend inside the inset's border, pixels.
  int seam_px = 4;
};

/// Parses "INSET_DEG[:DIVISOR[:SEAM_PX]]" (e.g. "20", "24:4", "20:2:6"); errors say what is allowed.
Result<FoveationSettings> parse_foveation(const std::string& text);
/// The settings as parse_foveation() reads them, all three numbers given ("20:2:4").
std::string format_foveation(const FoveationSettings& settings);

class FoveatedEye {
 public:
  /// Buffers for an eye of eye_width × eye_height in `format` (RGBA8888 or XRGB8888).
  static Result<std::unique_ptr<FoveatedEye>> create(int eye_width, int eye_height,
                                                     raster::PixelFormat format,
                                                     const FoveationSettings& settings);

  /// Renders `camera`'s view through `loop` into `viewport` of `target`; the viewport is the eye's
  /// size given to create() (a larger one is composited only that far).
  void render(FrameLoop& loop, const hmd::Camera& camera, const raster::RenderTarget& target,
              const raster::PixelRect& viewport, FrameTimings* timings = nullptr,
              raster::DrawStats* stats = nullptr);

  /// The inset of the last render(), in the eye's pixels (within the viewport).
  const raster::PixelRect& inset() const { return inset_; }
  const FoveationSettings& settings() const { return settings_; }

 private:
  FoveatedEye(const FoveationSettings& settings, int eye_width, int eye_height, raster::ColorBuffer color,
              raster::DepthBuffer depth);
  void composite(const raster::ColorView& eye, const raster::PixelRect& viewport);

  FoveationSettings settings_;
  int eye_width_ = 0;
  int eye_height_ = 0;
  // Per output column and row: the small image's first tap and the second's weight (1/256).
  std::vector<uint32_t> column_first_, row_first_;
  std::vector<uint16_t> column_weight_, row_weight_;
  // One output row's small-image row, weighed vertically: a pixel per 64-bit word, a byte per
  // 16-bit lane; one extra entry repeats the last column.
  std::vector<uint64_t> row_mix_;
  raster::ColorBuffer periphery_color_;
  raster::DepthBuffer periphery_depth_;
  raster::PixelRect inset_;
};

}  // namespace gazelight::engine
