// Pixel copies between colour views of any two formats (the presenters' and backends' blits).
#pragma once

#include "gazelight/raster/render_target.hpp"

namespace gazelight::platform {

/// Copies `src` into `dst` with its top-left pixel at (dst_x, dst_y), converting the pixel
/// format (same as raster::store_pixel(load_pixel())), clipped to `dst`. Same-format rows are
/// copied with memcpy; RGBA8888 → XRGB8888, XRGB8888 → RGBA8888 and XRGB8888 → RGB565 have direct
/// loops. No allocation.
void blit(const raster::ColorView& src, const raster::ColorView& dst, int dst_x, int dst_y);

/// Fills the rectangle (x, y, width, height) of `dst`, clipped, with `color`.
void fill_rect(const raster::ColorView& dst, int x, int y, int width, int height, raster::Rgba8 color);

}  // namespace gazelight::platform
