// Format-converting blits. The direct loops produce exactly raster::store_pixel(load_pixel()).
#include <algorithm>
#include <cstring>

#include "gazelight/platform/display_convert.hpp"

namespace gazelight::platform {

using raster::PixelFormat;

void blit(const raster::ColorView& src, const raster::ColorView& dst, int dst_x, int dst_y) {
  const int x0 = std::max(0, dst_x);
  const int y0 = std::max(0, dst_y);
  const int x1 = std::min(dst.width, dst_x + src.width);
  const int y1 = std::min(dst.height, dst_y + src.height);
  if (x0 >= x1 || y0 >= y1) return;
  const int src_bpp = raster::bytes_per_pixel(src.format);
  const int dst_bpp = raster::bytes_per_pixel(dst.format);
  const int count = x1 - x0;
  for (int y = y0; y < y1; ++y) {
    const uint8_t* in = src.row(y - dst_y) + static_cast<ptrdiff_t>(x0 - dst_x) * src_bpp;
    uint8_t* out = dst.row(y) + static_cast<ptrdiff_t>(x0) * dst_bpp;
    if (src.format == dst.format) {
      std::memcpy(out, in, static_cast<size_t>(count) * src_bpp);
    } else if (src.format == PixelFormat::kRgba8888 && dst.format == PixelFormat::kXrgb8888) {
      for (int i = 0; i < count; ++i, in += 4, out += 4) {
        out[0] = in[2];
        out[1] = in[1];
        out[2] = in[0];
        out[3] = 0xFF;
      }
    } else if (src.format == PixelFormat::kXrgb8888 && dst.format == PixelFormat::kRgba8888) {
      // XRGB8888 eyes into the PNG sink or an RGBA8888 framebuffer: opaque, as load_pixel reads them.
      for (int i = 0; i < count; ++i, in += 4, out += 4) {
        out[0] = in[2];
        out[1] = in[1];
        out[2] = in[0];
        out[3] = 0xFF;
      }
    } else if (src.format == PixelFormat::kXrgb8888 && dst.format == PixelFormat::kRgb565) {
      // XRGB8888 eyes into an RGB565 framebuffer, rounded to nearest as store_pixel does.
      for (int i = 0; i < count; ++i, in += 4, out += 2) {
        const uint32_t r5 = (in[2] * 31u + 127u) / 255u;
        const uint32_t g6 = (in[1] * 63u + 127u) / 255u;
        const uint32_t b5 = (in[0] * 31u + 127u) / 255u;
        const uint32_t packed = (r5 << 11) | (g6 << 5) | b5;
        out[0] = static_cast<uint8_t>(packed & 0xFF);
        out[1] = static_cast<uint8_t>(packed >> 8);
      }
    } else {
      for (int i = 0; i < count; ++i, in += src_bpp, out += dst_bpp) {
        raster::store_pixel(dst.format, out, raster::load_pixel(src.format, in));
      }
    }
  }
}

void fill_rect(const raster::ColorView& dst, int x, int y, int width, int height, raster::Rgba8 color) {
  const int x0 = std::max(0, x);
  const int y0 = std::max(0, y);
  const int x1 = std::min(dst.width, x + width);
  const int y1 = std::min(dst.height, y + height);
  if (x0 >= x1 || y0 >= y1) return;
  const int bpp = raster::bytes_per_pixel(dst.format);
  uint8_t pixel[4];
  raster::store_pixel(dst.format, pixel, color);
  for (int row = y0; row < y1; ++row) {
    uint8_t* out = dst.row(row) + static_cast<ptrdiff_t>(x0) * bpp;
    for (int i = x0; i < x1; ++i, out += bpp) std::memcpy(out, pixel, static_cast<size_t>(bpp));
  }
}

}  // namespace gazelight::platform
