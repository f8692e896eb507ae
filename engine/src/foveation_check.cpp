#include "gazelight/engine/foveation_check.hpp"

#include <algorithm>
#include <cmath>

namespace gazelight::engine {

double FoveationComparison::periphery_psnr_db() const {
  if (periphery_pixels == 0 || periphery_squared_error <= 0.0) return 99.0;
  const double mse = periphery_squared_error / (3.0 * static_cast<double>(periphery_pixels));
  return std::min(99.0, 10.0 * std::log10(255.0 * 255.0 / mse));
}

void FoveationComparison::add(const FoveationComparison& other) {
  inset_pixels += other.inset_pixels;
  inset_differing += other.inset_differing;
  periphery_pixels += other.periphery_pixels;
  periphery_squared_error += other.periphery_squared_error;
}

FoveationComparison compare_foveated(const raster::ColorView& full, const raster::ColorView& foveated,
                                     const raster::PixelRect& inset, int seam_px) {
  FoveationComparison result;
  const int width = std::min(full.width, foveated.width);
  const int height = std::min(full.height, foveated.height);
  for (int y = 0; y < height; ++y) {
    const uint8_t* a = full.row(y);
    const uint8_t* b = foveated.row(y);
    const bool row_inside = y >= inset.y && y < inset.y + inset.height;
    const bool row_interior = y >= inset.y + seam_px && y < inset.y + inset.height - seam_px;
    for (int x = 0; x < width; ++x, a += 4, b += 4) {
      const bool inside = row_inside && x >= inset.x && x < inset.x + inset.width;
      const bool interior = row_interior && x >= inset.x + seam_px && x < inset.x + inset.width - seam_px;
      // R, G, B are bytes 0..2 of RGBA8888 and 0..2 (B, G, R) of XRGB8888 alike; alpha/X is byte 3.
      if (interior) {
        ++result.inset_pixels;
        result.inset_differing += (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) ? 1 : 0;
      } else if (!inside) {
        ++result.periphery_pixels;
        for (int c = 0; c < 3; ++c) {
          const double d = static_cast<double>(a[c]) - static_cast<double>(b[c]);
          result.periphery_squared_error += d * d;
        }
      }
    }
  }
  return result;
}

}  // namespace gazelight::engine
