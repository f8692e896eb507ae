// How a foveated eye compares with the full-resolution render of the same frame: the inset's
// interior (its border less the seam) must be the same pixels, the periphery close to them.
#pragma once

#include <cstdint>

#include "gazelight/raster/render_state.hpp"
#include "gazelight/raster/render_target.hpp"

namespace gazelight::engine {

struct FoveationComparison {
  /// Pixels inside the inset less its seam, and how many of them differ in R, G or B.
  uint64_t inset_pixels = 0;
  uint64_t inset_differing = 0;
  /// Pixels outside the inset, and their summed squared R, G, B differences.
  uint64_t periphery_pixels = 0;
  double periphery_squared_error = 0.0;

  /// Peak signal-to-noise ratio of the periphery in dB (99 when it is identical).
  double periphery_psnr_db() const;
  /// Adds another eye's or frame's comparison.
  void add(const FoveationComparison& other);
};

/// Compares `foveated` with `full` (same size and format, RGBA8888 or XRGB8888) given the inset of
/// the foveated render (in their pixels) and its seam width.
FoveationComparison compare_foveated(const raster::ColorView& full, const raster::ColorView& foveated,
                                     const raster::PixelRect& inset, int seam_px);

}  // namespace gazelight::engine
